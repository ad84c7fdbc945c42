// The detector's view of one instant, built the way the dataset generator builds a recorded
// frame (dataset/generate.cc): the simulator's scan as the SLAM reads it (beam angles from
// the scan's fan, the laser's mount offset), the raw scan as the network reads it
// (LaserScan: float ranges, max range = the sensor's), and the robot-centred,
// robot-aligned local map of the SLAM map around the SLAM pose (slam/local_map.h uses
// dataset/frame.h's image layout already, so the cells are copied as they are).
//
// Frames: robot frame x forward, y left; poses in the SLAM map frame (slam/slam.h).
#ifndef NAVFEAT_DATASET_FRAME_INPUT_H_
#define NAVFEAT_DATASET_FRAME_INPUT_H_

#include <Eigen/Core>

#include "common/map/grid.h"
#include "dataset/frame.h"
#include "sim/run/simulator.h"
#include "slam/pose2.h"
#include "slam/slam.h"

namespace navfeat::dataset {

// The SLAM's scan of simulator frame `f`, the laser mounted at `mount` (x, y, yaw) on the robot.
slam::Scan SlamScanOf(const sim::run::Frame& f, const Eigen::Vector3d& mount);

// The network's scan of a SLAM scan whose sensor reports `max_range_m` for no return.
LaserScan LaserScanOf(const slam::Scan& scan, double max_range_m);

// The size_m x size_m local map of `map` around `robot` (SLAM map frame), 0.05 m cells by
// default (the dataset's GMap).
LocalMap LocalMapOf(const common::map::OccupancyGrid& map, const slam::Pose2& robot, double size_m,
                    double resolution_m = 0.05);

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_FRAME_INPUT_H_
