#include "infer/eval/classical.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/error.h"

namespace navfeat::infer::eval {
namespace {

// The number settings: key, the option it sets, and the factor from the key's unit.
struct NumberSetting {
  const char* key;
  double* (*field)(ClassicalOptions&);
  double to_option_unit;
};

const NumberSetting kNumberSettings[] = {
    {"scan.split_tolerance_m", [](ClassicalOptions& o) { return &o.doors.split_tolerance_m; }, 1},
    {"scan.max_point_gap_m", [](ClassicalOptions& o) { return &o.doors.max_point_gap_m; }, 1},
    {"door.min_m", [](ClassicalOptions& o) { return &o.doors.min_door_m; }, 1},
    {"door.max_m", [](ClassicalOptions& o) { return &o.doors.max_door_m; }, 1},
    {"closed.min_depth_m", [](ClassicalOptions& o) { return &o.doors.closed_min_depth_m; }, 1},
    {"closed.max_depth_m", [](ClassicalOptions& o) { return &o.doors.closed_max_depth_m; }, 1},
    {"open.min_depth_m", [](ClassicalOptions& o) { return &o.doors.open_min_depth_m; }, 1},
    {"wall_half_m", [](ClassicalOptions& o) { return &o.doors.wall_half_thickness_m; }, 1},
    {"door.max_range_m", [](ClassicalOptions& o) { return &o.doors.max_range_m; }, 1},
    {"corridor.min_half_width_m", [](ClassicalOptions& o) { return &o.corridors.min_half_width_m; },
     1},
    {"corridor.footprint_m", [](ClassicalOptions& o) { return &o.corridors.footprint_radius_m; },
     1},
    {"corridor.min_bend_deg", [](ClassicalOptions& o) { return &o.corridors.min_bend_rad; },
     M_PI / 180.0},
};

double ParseNumber(const std::string& setting, const std::string& v) {
  try {
    size_t used = 0;
    const double x = std::stod(v, &used);
    if (used == v.size() && std::isfinite(x)) return x;
  } catch (const std::exception&) {
  }
  throw common::Error("--set " + setting + ": expected a number after '='");
}

}  // namespace

std::vector<std::string> ClassicalSettingKeys() {
  std::vector<std::string> keys;
  for (const NumberSetting& s : kNumberSettings) keys.push_back(s.key);
  keys.push_back("sources");
  return keys;
}

std::string ClassicalSettingsHelp() {
  std::string text;
  for (const NumberSetting& s : kNumberSettings) text += std::string(s.key) + " ";
  return text + "sources=laser|map|both";
}

ClassicalOptions ApplyClassicalSettings(ClassicalOptions o,
                                        const std::vector<std::string>& settings) {
  for (const std::string& kv : settings) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos) throw common::Error("--set " + kv + ": expected KEY=VALUE");
    const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
    if (k == "sources") {
      if (v != "laser" && v != "map" && v != "both") {
        throw common::Error("--set sources=" + v + ": expected laser, map or both");
      }
      o.use_laser = v != "map";
      o.use_map = v != "laser";
      continue;
    }
    const NumberSetting* s = std::find_if(std::begin(kNumberSettings), std::end(kNumberSettings),
                                          [&](const NumberSetting& n) { return k == n.key; });
    if (s == std::end(kNumberSettings)) {
      throw common::Error("--set " + kv + ": unknown key '" + k + "' (see --help)");
    }
    *s->field(o) = ParseNumber(kv, v) * s->to_option_unit;
  }
  return o;
}

std::vector<Detection> ClassicalDetector::Detect(const DetectorInput& input) {
  std::vector<ClassicalHit> hits = DetectDoorsInScan(input.scan, options_.doors);
  if (input.gmap.width_px > 0) {
    const std::vector<ClassicalHit> c = DetectCorridorMouths(
        FuseInputs(input, options_.use_laser, options_.use_map), options_.corridors);
    hits.insert(hits.end(), c.begin(), c.end());
  }
  // Best first, so a merge keeps the best-scored candidate (stable: ties keep their order).
  std::stable_sort(hits.begin(), hits.end(),
                   [](const ClassicalHit& a, const ClassicalHit& b) { return a.score > b.score; });
  std::vector<ClassicalHit> kept;
  const double r2 = options_.merge_radius_m * options_.merge_radius_m;
  for (const ClassicalHit& h : hits) {
    if (h.score < options_.threshold) continue;
    int row, col;
    double x, y;
    if (!dataset::LocateInGrid(h.position_m, options_.grid, row, col, x, y)) continue;
    const bool dup = std::any_of(kept.begin(), kept.end(), [&](const ClassicalHit& k) {
      return k.cls == h.cls && (k.position_m - h.position_m).squaredNorm() < r2;
    });
    if (!dup) kept.push_back(h);
  }
  std::vector<dataset::Detection> robot;
  for (const ClassicalHit& h : kept) {
    dataset::Detection d;
    d.cls = h.cls;
    d.probability = h.score;
    d.class_probability[static_cast<int>(h.cls)] = h.score;
    d.position_m = h.position_m;
    double x, y;
    dataset::LocateInGrid(h.position_m, options_.grid, d.row, d.col, x, y);
    robot.push_back(d);
  }
  return PlaceDetections(robot, input.robot_pose);
}

}  // namespace navfeat::infer::eval
