// Label files: YAML version 1 (docs/labels.md). Loading is strict — unknown keys, wrong
// types and duplicate keys are errors naming the file, the feature (index and id) and the
// key — because the files are hand-edited and a silently ignored typo would mislabel.
#include "common/map/labels.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::common::map {
namespace {

using common::FileError;

constexpr int kVersion = 1;

std::string LinePrefix(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? "line " + std::to_string(m.line + 1) + ", " : "";
}

std::string Describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  return "a mapping";
}

// Parsing context: the file and the place ("features[3] (id 'd4')") for messages.
struct Ctx {
  const std::string& file;
  std::string place;
  common::Error Fail(const YAML::Node& n, const std::string& key, const std::string& what) const {
    std::string where = LinePrefix(n) + place;
    if (!key.empty()) where += (place.empty() ? "" : ", ") + std::string("key '") + key + "'";
    return FileError(file, where, what);
  }
};

// Checks that `map` is a mapping whose keys are all in `allowed` and unique.
void CheckKeys(const Ctx& c, const YAML::Node& map, const std::vector<std::string>& allowed) {
  if (!map.IsMap()) throw c.Fail(map, "", "expected a mapping, got " + Describe(map));
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw c.Fail(kv.first, key, "unknown key (expected one of " + list + ")");
    }
    if (!seen.insert(key).second) throw c.Fail(kv.first, key, "duplicate key");
  }
}

YAML::Node Required(const Ctx& c, const YAML::Node& map, const std::string& key) {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) throw c.Fail(map, key, "missing");
  return n;
}

double Number(const Ctx& c, const YAML::Node& n, const std::string& key) {
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    throw c.Fail(n, key, "expected a finite number, got " + Describe(n));
  }
  return v;
}

bool Bool(const Ctx& c, const YAML::Node& n, const std::string& key) {
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    throw c.Fail(n, key, "expected true or false, got " + Describe(n));
  }
  return v;
}

std::string Text(const Ctx& c, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar() || n.Scalar().empty()) {
    throw c.Fail(n, key, "expected a non-empty string, got " + Describe(n));
  }
  return n.Scalar();
}

Eigen::Vector2d Point(const Ctx& c, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 2) {
    throw c.Fail(n, key, "expected a point [x_m, y_m], got " + Describe(n));
  }
  return Eigen::Vector2d(Number(c, n[0], key), Number(c, n[1], key));
}

Side ParseSide(const Ctx& c, const YAML::Node& n, const std::string& key) {
  const std::string s = Text(c, n, key);
  if (s == "left") return Side::kLeft;
  if (s == "right") return Side::kRight;
  throw c.Fail(n, key, "expected left or right, got '" + s + "'");
}

bool IsPlainId(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
  });
}

Doorway ParseDoor(const Ctx& c, const YAML::Node& n) {
  CheckKeys(c, n,
            {"jamb_a", "jamb_b", "hinge", "swing", "room", "room_mapped", "panel_in_map",
             "panel_angle_deg"});
  Doorway d;
  d.jamb_a_m = Point(c, Required(c, n, "jamb_a"), "door.jamb_a");
  d.jamb_b_m = Point(c, Required(c, n, "jamb_b"), "door.jamb_b");
  if (n["hinge"]) {
    const std::string h = Text(c, n["hinge"], "door.hinge");
    if (h != "a" && h != "b") throw c.Fail(n["hinge"], "door.hinge", "expected a or b");
    d.hinge = h == "a" ? Jamb::kA : Jamb::kB;
  }
  if (n["swing"]) d.swing = ParseSide(c, n["swing"], "door.swing");
  if (n["room"]) d.room = ParseSide(c, n["room"], "door.room");
  if (n["room_mapped"]) d.room_mapped = Bool(c, n["room_mapped"], "door.room_mapped");
  if (n["panel_in_map"]) d.panel_in_map = Bool(c, n["panel_in_map"], "door.panel_in_map");
  if (n["panel_angle_deg"]) {
    d.panel_angle_deg = Number(c, n["panel_angle_deg"], "door.panel_angle_deg");
    if (d.panel_angle_deg < 0 || d.panel_angle_deg > 180) {
      throw c.Fail(n["panel_angle_deg"], "door.panel_angle_deg", "expected 0..180 degrees");
    }
  }
  return d;
}

Feature ParseFeature(const std::string& file, const YAML::Node& n, size_t index) {
  Ctx c{file, "features[" + std::to_string(index) + "]"};
  if (n.IsMap() && n["id"] && n["id"].IsScalar()) c.place += " (id '" + n["id"].Scalar() + "')";
  CheckKeys(c, n, {"id", "class", "position", "door", "intersection"});
  Feature f;
  f.id = Text(c, Required(c, n, "id"), "id");
  if (!IsPlainId(f.id)) {
    throw c.Fail(n["id"], "id", "expected letters, digits, '_', '-' or '.' only");
  }
  const YAML::Node cls = Required(c, n, "class");
  const std::optional<FeatureClass> fc = FeatureClassFromString(Text(c, cls, "class"));
  if (!fc) throw c.Fail(cls, "class", "expected closed_room, open_room or corridor");
  f.cls = *fc;
  if (n["door"]) {
    if (f.cls == FeatureClass::kCorridor) {
      throw c.Fail(n["door"], "door", "a corridor label has no door");
    }
    f.door = ParseDoor(c, n["door"]);
  }
  if (n["intersection"]) {
    if (f.cls != FeatureClass::kCorridor) {
      throw c.Fail(n["intersection"], "intersection", "only corridor labels name an intersection");
    }
    f.intersection = Text(c, n["intersection"], "intersection");
  }
  if (n["position"]) {
    f.position_m = Point(c, n["position"], "position");
  } else if (f.door) {
    f.position_m = 0.5 * (f.door->jamb_a_m + f.door->jamb_b_m);  // the defined door position
  } else {
    throw c.Fail(n, "position", "missing (required unless a door gives the jambs)");
  }
  return f;
}

SplitRegion ParseRegion(const std::string& file, const YAML::Node& n, size_t index) {
  Ctx c{file, "regions[" + std::to_string(index) + "]"};
  CheckKeys(c, n, {"split", "polygon"});
  SplitRegion r;
  const YAML::Node s = Required(c, n, "split");
  const std::optional<Split> sp = SplitFromString(Text(c, s, "split"));
  if (!sp) throw c.Fail(s, "split", "expected train, val or test");
  r.split = *sp;
  const YAML::Node poly = Required(c, n, "polygon");
  if (!poly.IsSequence()) throw c.Fail(poly, "polygon", "expected a list of [x_m, y_m] points");
  for (size_t i = 0; i < poly.size(); ++i) {
    r.polygon_m.push_back(Point(c, poly[i], "polygon[" + std::to_string(i) + "]"));
  }
  if (r.polygon_m.size() < 3) throw c.Fail(poly, "polygon", "expected at least 3 vertices");
  return r;
}

std::string Num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

std::string Pt(const Eigen::Vector2d& p) {
  // Appends rather than operator+ chains (GCC 12 warns falsely on those, -Wrestrict).
  std::string out("[");
  out.append(Num(p.x())).append(", ").append(Num(p.y())).append("]");
  return out;
}

// A string as a YAML scalar: plain when it cannot be misread (so `map:` stays readable
// by scripts/demo's sed), else double-quoted.
std::string Scalar(const std::string& s) {
  const bool plain = !s.empty() && s != "null" && s != "Null" && s != "NULL" && s != "~" &&
                     std::all_of(s.begin(), s.end(), [](char ch) {
                       return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' ||
                              ch == '-' || ch == '.' || ch == '/';
                     });
  if (plain) return s;
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

}  // namespace

const char* ToString(FeatureClass c) {
  switch (c) {
    case FeatureClass::kClosedRoom:
      return "closed_room";
    case FeatureClass::kOpenRoom:
      return "open_room";
    case FeatureClass::kCorridor:
      return "corridor";
  }
  return "?";
}

std::optional<FeatureClass> FeatureClassFromString(const std::string& s) {
  for (FeatureClass c :
       {FeatureClass::kClosedRoom, FeatureClass::kOpenRoom, FeatureClass::kCorridor}) {
    if (s == ToString(c)) return c;
  }
  return std::nullopt;
}

const char* ToString(Split s) {
  switch (s) {
    case Split::kTrain:
      return "train";
    case Split::kVal:
      return "val";
    case Split::kTest:
      return "test";
  }
  return "?";
}

std::optional<Split> SplitFromString(const std::string& s) {
  for (Split sp : {Split::kTrain, Split::kVal, Split::kTest}) {
    if (s == ToString(sp)) return sp;
  }
  return std::nullopt;
}

bool PointInPolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  // Crossing number with the half-open rule (a vertex on the ray counts once), so a point
  // is in exactly one of two polygons sharing an edge.
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

std::optional<Split> MapLabels::SplitAt(const Eigen::Vector2d& p_m) const {
  for (const SplitRegion& r : regions) {
    if (r.polygon_m.size() >= 3 && PointInPolygon(r.polygon_m, p_m)) return r.split;
  }
  return whole_map;
}

MapLabels LoadLabels(const std::string& path) {
  const std::string text = common::ReadFile(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw FileError(path, "line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
  const Ctx c{path, ""};
  CheckKeys(c, root, {"version", "map", "split", "features", "regions"});
  const YAML::Node version = Required(c, root, "version");
  int v = 0;
  if (!version.IsScalar() || !YAML::convert<int>::decode(version, v) || v != kVersion) {
    throw c.Fail(version, "version",
                 "expected " + std::to_string(kVersion) + ", got " + Describe(version));
  }
  MapLabels labels;
  labels.map = Text(c, Required(c, root, "map"), "map");
  if (root["split"]) {
    const std::optional<Split> s = SplitFromString(Text(c, root["split"], "split"));
    if (!s) throw c.Fail(root["split"], "split", "expected train, val or test");
    labels.whole_map = s;
  }
  if (const YAML::Node fs = root["features"]; fs && !fs.IsNull()) {
    if (!fs.IsSequence()) throw c.Fail(fs, "features", "expected a list");
    for (size_t i = 0; i < fs.size(); ++i) labels.features.push_back(ParseFeature(path, fs[i], i));
  }
  if (const YAML::Node rs = root["regions"]; rs && !rs.IsNull()) {
    if (!rs.IsSequence()) throw c.Fail(rs, "regions", "expected a list");
    for (size_t i = 0; i < rs.size(); ++i) labels.regions.push_back(ParseRegion(path, rs[i], i));
  }
  return labels;
}

void SaveLabels(const MapLabels& labels, const std::string& path) {
  common::WriteFileAtomically(path, LabelsText(labels, path));
}

std::string LabelsText(const MapLabels& labels, const std::string& path) {
  std::ostringstream o;
  o << "# navfeat labels (format: docs/labels.md). Positions in metres, map frame.\n"
    << "version: " << kVersion << "\n"
    << "map: " << Scalar(labels.map) << "\n";
  if (labels.whole_map) o << "split: " << ToString(*labels.whole_map) << "\n";
  o << "features:" << (labels.features.empty() ? " []" : "") << "\n";
  for (size_t i = 0; i < labels.features.size(); ++i) {
    const Feature& f = labels.features[i];
    if (!IsPlainId(f.id)) {
      throw FileError(path, "features[" + std::to_string(i) + "]",
                      "id '" + f.id + "' must be letters, digits, '_', '-' or '.'");
    }
    o << "  - id: \"" << f.id << "\"\n"
      << "    class: " << ToString(f.cls) << "\n"
      << "    position: " << Pt(f.position_m) << "\n";
    if (f.cls == FeatureClass::kCorridor) {
      if (!f.intersection.empty()) o << "    intersection: " << Scalar(f.intersection) << "\n";
    } else if (f.door) {
      const Doorway& d = *f.door;
      auto side = [](Side s) { return s == Side::kLeft ? "left" : "right"; };
      o << "    door:\n"
        << "      jamb_a: " << Pt(d.jamb_a_m) << "\n"
        << "      jamb_b: " << Pt(d.jamb_b_m) << "\n"
        << "      hinge: " << (d.hinge == Jamb::kA ? "a" : "b") << "\n"
        << "      swing: " << side(d.swing) << "\n"
        << "      room: " << side(d.room) << "\n"
        << "      room_mapped: " << (d.room_mapped ? "true" : "false") << "\n"
        << "      panel_in_map: " << (d.panel_in_map ? "true" : "false") << "\n"
        << "      panel_angle_deg: " << Num(d.panel_angle_deg) << "\n";
    }
  }
  if (!labels.regions.empty()) {
    o << "regions:\n";
    for (const SplitRegion& r : labels.regions) {
      o << "  - split: " << ToString(r.split) << "\n    polygon: [";
      for (size_t i = 0; i < r.polygon_m.size(); ++i) {
        o << (i ? ", " : "") << Pt(r.polygon_m[i]);
      }
      o << "]\n";
    }
  }
  return o.str();
}

}  // namespace navfeat::common::map
