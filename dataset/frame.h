// Frame: one recorded instant of a run — the raw laser scan, the SLAM ("GMap") local map,
// the true and estimated poses and the labelled features around the robot — and the image
// convention every local image of navfeat follows.
//
// Coordinate conventions (docs/dataset.md; the network and the runtime rely on them):
//   - Robot frame: x forward, y left (REP 103), metres; yaw counter-clockwise, radians.
//   - Poses (x_m, y_m, yaw_rad) are in the map frame of common/map/grid.h.
//   - Every local image (laser or GMap, any size) is centred on the robot and aligned with
//     it: robot forward = image up (row 0 side), robot left = image left (column 0 side).
//     Pixel (r, c) of an H x W image at res m/px has its centre at robot coordinates
//       x = (H/2 - r - 0.5) * res,   y = (W/2 - c - 0.5) * res.
//     In continuous image coordinates (u along columns, v along rows, pixel (r, c) covering
//     [c, c+1) x [r, r+1)): u = W/2 - y/res, v = H/2 - x/res.
#ifndef NAVFEAT_DATASET_FRAME_H_
#define NAVFEAT_DATASET_FRAME_H_

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/map/labels.h"

namespace navfeat::dataset {

// The side of the robot-centred square every network sees, metres (the paper's 8 x 8 m):
// the one definition behind the input crop, the target grid, the detector and the tracker.
inline constexpr double kNetworkViewM = 8.0;

using common::map::FeatureClass;
using common::map::Split;

// Robot-frame point -> continuous image coordinates (u = column, v = row), see above.
inline Eigen::Vector2d RobotToImage(const Eigen::Vector2d& p_m, int height_px, int width_px,
                                    double res_m) {
  return {width_px / 2.0 - p_m.y() / res_m, height_px / 2.0 - p_m.x() / res_m};
}
// Continuous image coordinates (u, v) -> robot-frame point.
inline Eigen::Vector2d ImageToRobot(const Eigen::Vector2d& uv, int height_px, int width_px,
                                    double res_m) {
  return {(height_px / 2.0 - uv.y()) * res_m, (width_px / 2.0 - uv.x()) * res_m};
}

// A 2D laser scan as recorded. A beam is a hit iff its range is finite and in
// [range_min_m, range_max_m); a range >= range_max_m or non-finite (max range, dropout) is
// free space up to range_max_m without a hit; a finite range < range_min_m is invalid and
// ignored.
struct LaserScan {
  std::vector<float> ranges_m;
  std::vector<float> angles_rad;  // beam directions in the sensor frame (x forward, y left)
  float range_min_m = 0.0f;
  float range_max_m = 20.0f;
  Eigen::Vector3d sensor_pose{0, 0, 0};  // x_m, y_m, yaw_rad of the sensor in the robot frame
  bool operator==(const LaserScan&) const = default;
};

// A robot-centred, robot-aligned local occupancy image (convention above) holding
// nav_msgs values: -1 unknown, 0..100 occupancy in percent. Row-major from row 0 (the
// robot's forward side).
struct LocalMap {
  int height_px = 0;
  int width_px = 0;
  double resolution_m = 0.05;
  std::vector<int8_t> cells;
  int8_t at(int r, int c) const { return cells[static_cast<size_t>(r) * width_px + c]; }
  int8_t& at(int r, int c) { return cells[static_cast<size_t>(r) * width_px + c]; }
  bool operator==(const LocalMap&) const = default;
};

// Door geometry of a closed_room / open_room feature, in the robot frame.
struct FrameDoor {
  Eigen::Vector2d jamb_a_m{0, 0};
  Eigen::Vector2d jamb_b_m{0, 0};
  float panel_angle_deg = 0.0f;  // opening angle of the panel in this run (0 = closed)
  bool operator==(const FrameDoor&) const = default;
};

// A labelled feature seen from the robot.
struct FrameFeature {
  FeatureClass cls = FeatureClass::kClosedRoom;
  Eigen::Vector2d position_m{0, 0};  // robot frame
  int32_t label_index = -1;          // index into the map's MapLabels::features, -1 if none
  std::optional<FrameDoor> door;
  bool operator==(const FrameFeature&) const = default;
};

struct Frame {
  std::string map;      // map name (its YAML stem)
  uint32_t run_id = 0;  // run within the dataset
  uint32_t step = 0;    // frame number within the run
  double time_s = 0.0;  // simulated time of the frame
  std::optional<Split> split;
  Eigen::Vector3d true_pose{0, 0, 0};       // x_m, y_m, yaw_rad, map frame
  Eigen::Vector3d estimated_pose{0, 0, 0};  // SLAM's estimate, map frame
  LaserScan scan;
  LocalMap gmap;                       // 16 x 16 m, 0.05 m/px by default
  std::vector<FrameFeature> features;  // every labelled feature within the local map
  bool operator==(const Frame&) const = default;
};

// The split of a frame: the split region of the map containing the robot's true position
// (MapLabels::SplitAt).
std::optional<Split> FrameSplit(const common::map::MapLabels& labels,
                                const Eigen::Vector3d& true_pose);

// World (map-frame) point -> robot frame of a robot at `pose`.
Eigen::Vector2d WorldToRobot(const Eigen::Vector3d& pose, const Eigen::Vector2d& p_world_m);

// The features of `labels` inside the robot-centred square of side `extent_m` (the local
// map's extent), in the robot frame, in the labels' order. `panel_angle_deg` per feature
// (may be empty: 0) records the door state of the run.
std::vector<FrameFeature> FeaturesAround(const common::map::MapLabels& labels,
                                         const Eigen::Vector3d& pose, double extent_m,
                                         const std::vector<float>& panel_angle_deg = {});

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_FRAME_H_
