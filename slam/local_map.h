// The robot-centred local map the paper's Map / Combined models read: a square crop of
// the SLAM map (16 x 16 m at 0.05 m by default) centred on the robot and rotated with its
// heading, sampled nearest-cell.
//
// Image convention: row 0 is the top of the image. The robot's forward (+x of the robot
// frame) points UP (towards row 0), the robot's left (+y) points LEFT (towards column 0),
// i.e. the map seen from above with the robot driving up the image. The robot sits at
// the image centre: pixel (row j, col i) has its centre at robot-frame
// x = (n/2 - j - 0.5) * res, y = (n/2 - i - 0.5) * res for an n x n image.
#ifndef NAVFEAT_SLAM_LOCAL_MAP_H_
#define NAVFEAT_SLAM_LOCAL_MAP_H_

#include <opencv2/core.hpp>

#include "common/map/grid.h"
#include "slam/pose2.h"

namespace navfeat::slam {

struct LocalMapOptions {
  double size_m = 16.0;        // the paper's 16 x 16 m local map
  double resolution_m = 0.05;  // metres per pixel
};

// CV_8SC1 of nav_msgs values (-1 unknown, 0..100); outside the map reads unknown.
// `robot` is the robot pose in the map's frame.
cv::Mat LocalMap(const common::map::OccupancyGrid& map, const Pose2& robot,
                 const LocalMapOptions& options = LocalMapOptions());

// map_saver grey levels for display / PNG: 0 occupied, 254 free, 205 unknown (CV_8UC1).
cv::Mat RenderValues(const cv::Mat& values);
// The whole map as an image (top row = highest grid row), CV_8UC1, same grey levels.
cv::Mat RenderMap(const common::map::OccupancyGrid& map);

}  // namespace navfeat::slam

#endif  // NAVFEAT_SLAM_LOCAL_MAP_H_
