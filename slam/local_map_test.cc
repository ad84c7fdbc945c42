#include "slam/local_map.h"

#include <gtest/gtest.h>

namespace navfeat::slam {
namespace {

// 20 x 20 m free map with a wall along x = 15 (world), resolution 0.1.
common::map::OccupancyGrid WallMap() {
  common::map::MapInfo info;
  info.resolution_m = 0.1;
  common::map::OccupancyGrid g(200, 200, info, common::map::kFree);
  for (int iy = 0; iy < 200; ++iy) g.at(150, iy) = common::map::kOccupied;
  return g;
}

// Rows (from the top) holding an occupied pixel in the centre column and left of centre.
TEST(LocalMapTest, WallAheadAppearsAtTheTop) {
  const common::map::OccupancyGrid g = WallMap();
  LocalMapOptions o;
  o.size_m = 16.0;
  o.resolution_m = 0.1;
  // Robot at (13, 10) facing +x: the wall is 2 m ahead.
  const cv::Mat m = LocalMap(g, Pose2(13.0, 10.0, 0.0), o);
  ASSERT_EQ(m.rows, 160);
  ASSERT_EQ(m.cols, 160);
  // Pixel row j centre is (80 - j - 0.5) * 0.1 m ahead: 2.0..2.1 m is row 59.
  for (int i = 0; i < 160; ++i) EXPECT_EQ(m.at<int8_t>(59, i), common::map::kOccupied) << i;
  EXPECT_EQ(m.at<int8_t>(60, 80), common::map::kFree);
  EXPECT_EQ(m.at<int8_t>(58, 80), common::map::kFree);
  // Beyond the map's right edge (world x > 20, 7 m ahead): unknown at the very top.
  EXPECT_EQ(m.at<int8_t>(0, 80), common::map::kUnknown);
}

TEST(LocalMapTest, RotatesWithTheHeading) {
  const common::map::OccupancyGrid g = WallMap();
  LocalMapOptions o;
  o.resolution_m = 0.1;
  // Facing +y, the wall at x = 15 is 5 m to the robot's right: column 80 + 50 = 130
  // (pixel column i centre is (80 - i - 0.5) * 0.1 m to the left).
  const cv::Mat m = LocalMap(g, Pose2(10.0, 10.0, M_PI / 2), o);
  for (int j = 0; j < 160; ++j) EXPECT_EQ(m.at<int8_t>(j, 130), common::map::kOccupied) << j;
  EXPECT_EQ(m.at<int8_t>(80, 129), common::map::kFree);
  const cv::Mat img = RenderValues(m);
  EXPECT_EQ(img.at<uint8_t>(80, 130), 0);
  EXPECT_EQ(img.at<uint8_t>(80, 129), 254);
}

TEST(LocalMapTest, RenderMapPutsTheTopRowFirst) {
  common::map::MapInfo info;
  common::map::OccupancyGrid g(2, 2, info, common::map::kUnknown);
  g.at(0, 1) = common::map::kOccupied;  // top-left in the image
  g.at(1, 0) = common::map::kFree;      // bottom-right
  const cv::Mat img = RenderMap(g);
  EXPECT_EQ(img.at<uint8_t>(0, 0), 0);
  EXPECT_EQ(img.at<uint8_t>(1, 1), 254);
  EXPECT_EQ(img.at<uint8_t>(0, 1), 205);
}

}  // namespace
}  // namespace navfeat::slam
