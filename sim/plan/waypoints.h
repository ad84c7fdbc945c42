// Waypoint files: a route given by hand, in world metres in the map frame
// (common/map/grid.h). YAML, documented in docs/sim.md:
//
//   version: 1
//   frame: map              # the only frame: the map's world coordinates
//   start_yaw_rad: 1.5708   # optional; default: facing the second waypoint
//   waypoints:              # at least one; the robot starts on the first
//     - [1.5, 2.0]
//     - [10.0, 2.0]
#ifndef NAVFEAT_SIM_PLAN_WAYPOINTS_H_
#define NAVFEAT_SIM_PLAN_WAYPOINTS_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace navfeat::sim::plan {

struct Waypoints {
  std::vector<Eigen::Vector2d> points_m;
  std::optional<double> start_yaw_rad;
};

// Throws common::FileError naming the file, the key / waypoint index and what was expected.
Waypoints LoadWaypoints(const std::string& path);
Waypoints ParseWaypoints(const std::string& yaml_text, const std::string& source);
std::string WaypointsToYaml(const Waypoints& waypoints);
void SaveWaypoints(const Waypoints& waypoints, const std::string& path);

}  // namespace navfeat::sim::plan

#endif  // NAVFEAT_SIM_PLAN_WAYPOINTS_H_
