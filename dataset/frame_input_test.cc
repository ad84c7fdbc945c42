#include "dataset/frame_input.h"

#include <gtest/gtest.h>

namespace navfeat::dataset {
namespace {

TEST(FrameInput, SlamScanAndLaserScanOfASimulatedFrame) {
  sim::run::Frame f;
  f.time_s = 1.5;
  f.odom_pose = {1.0, 2.0, 0.5};
  f.scan.angle_min_rad = -1.0;
  f.scan.angle_increment_rad = 0.5;
  f.scan.max_range_m = 20.0;
  f.scan.ranges_m = {1.0, 2.5, 20.0};
  const slam::Scan s = SlamScanOf(f, {0.2, 0.0, 0.0});
  EXPECT_EQ(s.time_s, 1.5);
  EXPECT_EQ(s.odometry.vector(), Eigen::Vector3d(1.0, 2.0, 0.5));
  EXPECT_EQ(s.angles_rad, (std::vector<double>{-1.0, -0.5, 0.0}));
  EXPECT_EQ(s.ranges_m, f.scan.ranges_m);
  EXPECT_EQ(s.sensor_offset.x_m, 0.2);
  const LaserScan l = LaserScanOf(s, 20.0);
  EXPECT_EQ(l.ranges_m, (std::vector<float>{1.0f, 2.5f, 20.0f}));
  EXPECT_EQ(l.angles_rad, (std::vector<float>{-1.0f, -0.5f, 0.0f}));
  EXPECT_EQ(l.range_max_m, 20.0f);
  EXPECT_EQ(l.range_min_m, 0.0f);
  EXPECT_EQ(l.sensor_pose, Eigen::Vector3d(0.2, 0.0, 0.0));
}

// A 4 x 4 map of 1 m cells with one occupied cell (ix 3, iy 2): the robot at (2, 2) facing
// +x sees its centre (3.5, 2.5) 1.5 m ahead, 0.5 m left -> local 4 x 4 image at 1 m: row 0
// (x in [1, 2]), column 1 (y in [0, 1]).
TEST(FrameInput, LocalMapIsRobotAligned) {
  common::map::MapInfo info;
  info.resolution_m = 1.0;
  common::map::OccupancyGrid grid(4, 4, info, common::map::kFree);
  grid.at(3, 2) = common::map::kOccupied;
  const LocalMap m = LocalMapOf(grid, slam::Pose2(2.0, 2.0, 0.0), 4.0, 1.0);
  ASSERT_EQ(m.height_px, 4);
  ASSERT_EQ(m.width_px, 4);
  EXPECT_EQ(m.resolution_m, 1.0);
  EXPECT_EQ(m.at(0, 1), 100);
  int occupied = 0;
  for (int8_t v : m.cells) occupied += v == 100;
  EXPECT_EQ(occupied, 1);
  // Facing +y: the centre is at robot x = 0.5, y = -1.5 (right) -> row 1, column 3.
  const LocalMap r = LocalMapOf(grid, slam::Pose2(2.0, 2.0, M_PI / 2), 4.0, 1.0);
  EXPECT_EQ(r.at(1, 3), 100);
}

}  // namespace
}  // namespace navfeat::dataset
