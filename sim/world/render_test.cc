#include "sim/world/render.h"

#include <gtest/gtest.h>

namespace navfeat::sim::world {
namespace {

TEST(Render, GridColoursAndOrientation) {
  common::map::MapInfo info;
  info.resolution_m = 1.0;
  common::map::OccupancyGrid g(3, 2, info, common::map::kFree);
  g.at(0, 0) = common::map::kOccupied;  // bottom-left cell
  g.at(2, 1) = common::map::kUnknown;   // top-right cell
  const cv::Mat img = RenderGrid(g, 2);
  ASSERT_EQ(img.rows, 4);
  ASSERT_EQ(img.cols, 6);
  EXPECT_EQ(img.at<cv::Vec3b>(3, 0), cv::Vec3b(0, 0, 0));  // bottom-left: occupied
  EXPECT_EQ(img.at<cv::Vec3b>(2, 1), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(img.at<cv::Vec3b>(0, 5), cv::Vec3b(180, 180, 180));  // top-right: unknown
  EXPECT_EQ(img.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 255, 255));  // top-left: free
  EXPECT_EQ(ToPixel(g, {0.5, 0.5}, 2), cv::Point2d(1, 3));
}

TEST(Render, DrawsPanelsAndScans) {
  common::map::MapInfo info;
  info.resolution_m = 0.1;
  common::map::OccupancyGrid g(40, 40, info, common::map::kFree);
  common::map::MapLabels labels;
  common::map::Feature f;
  f.id = "d";
  f.door = common::map::Doorway{};
  f.door->jamb_a_m = {1.0, 3.0};
  f.door->jamb_b_m = {3.0, 3.0};
  labels.features.push_back(f);
  WorldConfig cfg;
  cfg.doors.p_open = 0.0;
  cfg.doors.thickness_m = 0.2;
  const World w(g, labels, cfg, 1);
  LidarConfig lc;
  lc.num_beams = 3;
  lc.max_range_m = 1.0;
  const Scan s = Lidar(lc, 1).MeasureExact(w, {2.0, 1.0, M_PI / 2});
  const cv::Mat img = RenderWorld(w, {s}, 2);
  // The closed panel spans x 1..3 m at y = 3 m: image row (40 - 30) * 2 = 20.
  EXPECT_EQ(img.at<cv::Vec3b>(20, 40), cv::Vec3b(0, 0, 140));  // BGR dark red
  // The sensor at (2, 1) m = pixel (40, 60) is green.
  EXPECT_EQ(img.at<cv::Vec3b>(60, 40), cv::Vec3b(0, 170, 0));
  // Beam 1 points up (+y): the free cell at (2, 1.5) m lies on it and is not white.
  EXPECT_NE(img.at<cv::Vec3b>(50, 40), cv::Vec3b(255, 255, 255));
  // Far from everything stays white.
  EXPECT_EQ(img.at<cv::Vec3b>(5, 5), cv::Vec3b(255, 255, 255));
}

}  // namespace
}  // namespace navfeat::sim::world
