// Synthetic frames without the simulator: a corridor lined with rectangular rooms and one
// crossing corridor, built from wall segments; the laser is ray-cast exactly against the
// segments and the "GMap" local map is rasterised from them (walls occupied, the corridors
// and open rooms free, closed rooms and outside unknown). For tests, the loader benchmark
// and `navfeat dataset synth` before real generation exists. World coordinates are the map
// frame of common/map/grid.h; frames follow dataset/frame.h.
#ifndef NAVFEAT_DATASET_SYNTHETIC_H_
#define NAVFEAT_DATASET_SYNTHETIC_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/map/labels.h"
#include "common/random.h"
#include "dataset/frame.h"

namespace navfeat::dataset {

struct Segment {
  Eigen::Vector2d a_m, b_m;
};
struct Box {
  Eigen::Vector2d min_m, max_m;
  bool Contains(const Eigen::Vector2d& p) const {
    return p.x() >= min_m.x() && p.x() <= max_m.x() && p.y() >= min_m.y() && p.y() <= max_m.y();
  }
};

struct SyntheticWorld {
  std::string name = "synthetic";
  std::vector<Segment> walls;
  std::vector<Box> free;  // free space in the GMap
  common::map::MapLabels labels;
  std::vector<Eigen::Vector3d> trajectory;  // robot poses, world frame
};

// A corridor along +x (y in [-1, 1] m) of `length_m`, rooms of 4 x 4 m on both sides with
// 0.9 m doorways (each open or closed at random), a crossing corridor at x = length_m / 2,
// and split regions: x < 60 % train, < 80 % validation, else test. Trajectory: along the
// corridor and back, then along the crossing corridor, every `step_m`.
SyntheticWorld MakeCorridorWorld(common::Rng& rng, double length_m = 30.0, double step_m = 0.5);

struct SyntheticOptions {
  int beams = 541;  // 270 degrees at 0.5 degrees, as a SICK LMS-111
  double fov_rad = 1.5 * M_PI;
  double range_max_m = 20.0;
  Eigen::Vector3d sensor_pose{0.2, 0.0, 0.0};  // robot frame
  int local_map_px = 320;                      // 16 m at 0.05 m/px
  double resolution_m = 0.05;
  double wall_half_thickness_m = 0.05;
};

// Ray-casts the scan (nearest wall hit, else range_max_m) from the sensor of a robot at
// `pose`.
LaserScan CastScan(const std::vector<Segment>& walls, const Eigen::Vector3d& pose,
                   const SyntheticOptions& options = {});

// The frame of a robot at `pose` (true = estimated pose), with its split from the labels.
Frame MakeSyntheticFrame(const SyntheticWorld& world, const Eigen::Vector3d& pose,
                         const SyntheticOptions& options = {});

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_SYNTHETIC_H_
