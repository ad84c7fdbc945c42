#include "sim/plan/waypoints.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::sim::plan {
namespace {

double Number(const YAML::Node& node, const std::string& source, const std::string& where) {
  try {
    const double v = node.as<double>();
    if (std::isfinite(v)) return v;
  } catch (const YAML::Exception&) {
  }
  throw common::FileError(source, where, "expected a finite number");
}

// Shortest text that reads back to the same double.
std::string Format(double v) {
  char buf[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace

Waypoints ParseWaypoints(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw common::FileError(source, "line " + std::to_string(e.mark.line + 1),
                            "not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw common::FileError(source, "", "expected a YAML mapping");
  if (!root["version"] || root["version"].as<std::string>() != "1") {
    throw common::FileError(source, "key 'version'", "expected version: 1");
  }
  if (root["frame"] && root["frame"].as<std::string>() != "map") {
    throw common::FileError(source, "key 'frame'", "expected 'map' (world metres, map frame)");
  }
  Waypoints out;
  if (root["start_yaw_rad"])
    out.start_yaw_rad = Number(root["start_yaw_rad"], source, "key 'start_yaw_rad'");
  const YAML::Node list = root["waypoints"];
  if (!list || !list.IsSequence() || list.size() == 0) {
    throw common::FileError(source, "key 'waypoints'", "expected a non-empty list of [x_m, y_m]");
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = "waypoints[" + std::to_string(i) + "]";
    if (!list[i].IsSequence() || list[i].size() != 2) {
      throw common::FileError(source, where, "expected [x_m, y_m]");
    }
    out.points_m.emplace_back(Number(list[i][0], source, where + "[0]"),
                              Number(list[i][1], source, where + "[1]"));
  }
  return out;
}

Waypoints LoadWaypoints(const std::string& path) {
  return ParseWaypoints(common::ReadFile(path), path);
}

std::string WaypointsToYaml(const Waypoints& w) {
  std::ostringstream out;
  out << "# navfeat waypoints (docs/sim.md): world metres in the map frame\n"
      << "version: 1\nframe: map\n";
  if (w.start_yaw_rad) out << "start_yaw_rad: " << Format(*w.start_yaw_rad) << "\n";
  out << "waypoints:\n";
  for (const Eigen::Vector2d& p : w.points_m) {
    out << "  - [" << Format(p.x()) << ", " << Format(p.y()) << "]\n";
  }
  return out.str();
}

void SaveWaypoints(const Waypoints& w, const std::string& path) {
  common::WriteFileAtomically(path, WaypointsToYaml(w));
}

}  // namespace navfeat::sim::plan
