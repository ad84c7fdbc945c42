#include "dataset/frame.h"

#include <gtest/gtest.h>

#include <cmath>

namespace navfeat::dataset {
namespace {

using common::map::MapLabels;

TEST(FrameTest, ImageConventionPixelCentres) {
  // A 4 x 6 image at 0.5 m/px: pixel (0, 0) is ahead-left, (3, 5) behind-right.
  const double res = 0.5;
  const Eigen::Vector2d p00 = ImageToRobot({0.5, 0.5}, 4, 6, res);
  EXPECT_DOUBLE_EQ(p00.x(), 0.75);  // (H/2 - 0 - 0.5) * res
  EXPECT_DOUBLE_EQ(p00.y(), 1.25);  // (W/2 - 0 - 0.5) * res
  const Eigen::Vector2d p35 = ImageToRobot({5.5, 3.5}, 4, 6, res);
  EXPECT_DOUBLE_EQ(p35.x(), -0.75);
  EXPECT_DOUBLE_EQ(p35.y(), -1.25);
  // The robot sits on the image centre; forward is up (smaller row).
  EXPECT_EQ(RobotToImage({0, 0}, 4, 6, res), Eigen::Vector2d(3, 2));
  EXPECT_EQ(RobotToImage({1, 0}, 4, 6, res), Eigen::Vector2d(3, 0));
  EXPECT_EQ(RobotToImage({0, 1}, 4, 6, res), Eigen::Vector2d(1, 2));
  const Eigen::Vector2d q(0.3, -0.7);
  EXPECT_TRUE(ImageToRobot(RobotToImage(q, 4, 6, res), 4, 6, res).isApprox(q));
}

TEST(FrameTest, WorldToRobot) {
  // Robot at (2, 1) facing +y: a point 1 m further along +y is straight ahead.
  const Eigen::Vector3d pose(2, 1, M_PI / 2);
  const Eigen::Vector2d ahead = WorldToRobot(pose, {2, 2});
  EXPECT_NEAR(ahead.x(), 1.0, 1e-12);
  EXPECT_NEAR(ahead.y(), 0.0, 1e-12);
  const Eigen::Vector2d left = WorldToRobot(pose, {1, 1});  // -x in the world is its left
  EXPECT_NEAR(left.x(), 0.0, 1e-12);
  EXPECT_NEAR(left.y(), 1.0, 1e-12);
}

MapLabels TwoFeatureLabels() {
  MapLabels labels;
  common::map::Feature door;
  door.cls = FeatureClass::kOpenRoom;
  door.position_m = {3, 0};
  common::map::Doorway d;
  d.jamb_a_m = {2.5, 0};
  d.jamb_b_m = {3.5, 0};
  door.door = d;
  common::map::Feature corridor;
  corridor.cls = FeatureClass::kCorridor;
  corridor.position_m = {0, 9};
  labels.features = {door, corridor};
  return labels;
}

TEST(FrameTest, FeaturesAroundKeepsThoseInsideTheLocalMap) {
  const MapLabels labels = TwoFeatureLabels();
  const std::vector<FrameFeature> f = FeaturesAround(labels, {1, 0, 0}, 16.0, {45.0f});
  ASSERT_EQ(f.size(), 1u);  // the corridor is 9 m to the left: outside the 16 m square
  EXPECT_EQ(f[0].cls, FeatureClass::kOpenRoom);
  EXPECT_EQ(f[0].label_index, 0);
  EXPECT_EQ(f[0].position_m, Eigen::Vector2d(2, 0));
  ASSERT_TRUE(f[0].door.has_value());
  EXPECT_EQ(f[0].door->jamb_a_m, Eigen::Vector2d(1.5, 0));
  EXPECT_EQ(f[0].door->jamb_b_m, Eigen::Vector2d(2.5, 0));
  EXPECT_EQ(f[0].door->panel_angle_deg, 45.0f);
  // Facing +y from the origin, the corridor is 9 m ahead: still outside, the door (3 m to
  // the right) inside.
  const std::vector<FrameFeature> g = FeaturesAround(labels, {0, 0, M_PI / 2}, 20.0);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_NEAR(g[1].position_m.x(), 9.0, 1e-12);
  EXPECT_NEAR(g[0].position_m.y(), -3.0, 1e-12);
}

TEST(FrameTest, SplitFollowsTheMapRegions) {
  MapLabels labels;
  labels.regions.push_back({Split::kTest, {{0, 0}, {4, 0}, {4, 4}, {0, 4}}});
  labels.regions.push_back({Split::kVal, {{4, 0}, {8, 0}, {8, 4}, {4, 4}}});
  EXPECT_EQ(FrameSplit(labels, {1, 1, 2.0}), Split::kTest);
  EXPECT_EQ(FrameSplit(labels, {5, 3, -1.0}), Split::kVal);
  EXPECT_EQ(FrameSplit(labels, {9, 1, 0.0}), std::nullopt);
  labels.whole_map = Split::kTrain;
  EXPECT_EQ(FrameSplit(labels, {9, 1, 0.0}), Split::kTrain);
  EXPECT_EQ(FrameSplit(labels, {7, 2, 0.0}), Split::kVal);  // a region wins over whole_map
}

}  // namespace
}  // namespace navfeat::dataset
