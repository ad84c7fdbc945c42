#include "dataset/synthetic.h"

#include <gtest/gtest.h>

#include "common/map/grid.h"

namespace navfeat::dataset {
namespace {

TEST(SyntheticTest, CastScanInASquareRoom) {
  const std::vector<Segment> room = {
      {{-2, -2}, {2, -2}}, {{2, -2}, {2, 2}}, {{2, 2}, {-2, 2}}, {{-2, 2}, {-2, -2}}};
  SyntheticOptions o;
  o.beams = 3;
  o.fov_rad = M_PI;  // -90, 0, +90 degrees
  o.sensor_pose = {0.2, 0.0, 0.0};
  const LaserScan s = CastScan(room, {0, 0, 0}, o);
  ASSERT_EQ(s.ranges_m.size(), 3u);
  EXPECT_FLOAT_EQ(s.angles_rad[0], static_cast<float>(-M_PI / 2));
  EXPECT_FLOAT_EQ(s.ranges_m[0], 2.0f);
  EXPECT_FLOAT_EQ(s.ranges_m[1], 1.8f);
  EXPECT_FLOAT_EQ(s.ranges_m[2], 2.0f);
  // Turned to face +y from (1, 0): the sensor is at (1, 0.2); ahead 1.8 m, left (-x) 3 m.
  const LaserScan t = CastScan(room, {1, 0, M_PI / 2}, o);
  EXPECT_NEAR(t.ranges_m[1], 1.8f, 1e-5);
  EXPECT_NEAR(t.ranges_m[2], 3.0f, 1e-5);
  EXPECT_NEAR(t.ranges_m[0], 1.0f, 1e-5);
  // Nothing to hit: max range.
  EXPECT_EQ(CastScan({}, {0, 0, 0}, o).ranges_m[1], 20.0f);
}

TEST(SyntheticTest, CorridorWorldFrames) {
  common::Rng rng(5);
  const SyntheticWorld w = MakeCorridorWorld(rng, 20.0, 1.0);
  // Rooms every 4 m on both sides except where the crossing corridor (x in [9, 11]) is
  // (the room at [8, 12]): 4 rooms per side, plus 4 corridor mouths.
  ASSERT_EQ(w.labels.features.size(), 12u);
  EXPECT_EQ(w.labels.features[11].cls, FeatureClass::kCorridor);
  EXPECT_EQ(w.labels.features[11].position_m, Eigen::Vector2d(10, -1));
  EXPECT_EQ(w.trajectory.front(), Eigen::Vector3d(1, 0, 0));
  const Frame f = MakeSyntheticFrame(w, {5, 0, 0});
  EXPECT_EQ(f.split, Split::kTrain);  // x < 60 % of 20 m
  EXPECT_EQ(MakeSyntheticFrame(w, {13, 0, 0}).split, Split::kVal);
  EXPECT_EQ(MakeSyntheticFrame(w, {17, 0, 0}).split, Split::kTest);
  EXPECT_EQ(f.gmap.height_px, 320);
  EXPECT_EQ(f.scan.ranges_m.size(), 541u);
  // The corridor's left wall is 1 m to the left: columns 139 and 140 (centres at y = 1.025,
  // 0.975 m); the robot's own pixel is free.
  EXPECT_EQ(f.gmap.at(150, 139), common::map::kOccupied);
  EXPECT_EQ(f.gmap.at(150, 140), common::map::kOccupied);
  EXPECT_EQ(f.gmap.at(160, 160), common::map::kFree);
  // Beams every 0.5 degrees from -135: index 450 points left, 270 ahead; the forward beam
  // runs along the corridor to the end wall, 20 - 5 - 0.2 m ahead.
  EXPECT_NEAR(f.scan.angles_rad[450], M_PI / 2, 1e-6);
  EXPECT_NEAR(f.scan.angles_rad[270], 0.0, 1e-6);
  EXPECT_NEAR(f.scan.ranges_m[270], 14.8f, 1e-4);
  for (const FrameFeature& ff : f.features) {
    EXPECT_LE(std::abs(ff.position_m.x()), 8.0);
    EXPECT_LE(std::abs(ff.position_m.y()), 8.0);
  }
}

}  // namespace
}  // namespace navfeat::dataset
