#include <gtest/gtest.h>

#include <cmath>

#include "infer/eval/classical.h"

namespace navfeat::infer::eval {
namespace {

struct Seg {
  Eigen::Vector2d a, b;
};

// An exact 541-beam, 270° scan from the origin against line segments (no noise).
dataset::LaserScan CastScan(const std::vector<Seg>& world, double max_range_m = 20.0) {
  dataset::LaserScan scan;
  scan.range_max_m = static_cast<float>(max_range_m);
  for (int k = 0; k < 541; ++k) {
    const double th = -0.75 * M_PI + k * (1.5 * M_PI / 540);
    const Eigen::Vector2d d(std::cos(th), std::sin(th));
    double best = max_range_m;
    for (const Seg& s : world) {
      const Eigen::Vector2d e = s.b - s.a;
      const double den = d.x() * (-e.y()) - d.y() * (-e.x());
      if (std::abs(den) < 1e-12) continue;
      // origin + t d = a + u e
      const double t = (s.a.x() * (-e.y()) - s.a.y() * (-e.x())) / den;
      const double u = (d.x() * s.a.y() - d.y() * s.a.x()) / den;
      if (t > 1e-9 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    scan.angles_rad.push_back(static_cast<float>(th));
    scan.ranges_m.push_back(static_cast<float>(best));
  }
  return scan;
}

// A corridor wall on the robot's left: face at y = 1.5, 0.25 m thick, a doorway between
// x = 1 and x = 2 (jambs), the room behind it with its back wall at y = 4.5.
std::vector<Seg> WallWithDoorway() {
  return {{{-6, 1.5}, {1, 1.5}}, {{1, 1.5}, {1, 1.75}}, {{2, 1.5}, {2, 1.75}},
          {{2, 1.5}, {8, 1.5}},  {{-6, 4.5}, {8, 4.5}}, {{-6, -1.5}, {8, -1.5}}};
}

TEST(ClassicalScanTest, StraightWallIsOneSegmentAndNoDoor) {
  const dataset::LaserScan scan = CastScan({{{-6, 1.5}, {8, 1.5}}, {{-6, -1.5}, {8, -1.5}}});
  ScanDoorOptions o;
  const auto hits = ScanHits(scan, o.max_range_m);
  const std::vector<WallSegment> segs = FitWallSegments(hits, o);
  ASSERT_EQ(segs.size(), 2u);  // the right wall, then the left wall (beam order)
  EXPECT_NEAR(segs[1].a.y(), 1.5, 1e-5);
  EXPECT_NEAR(segs[1].b.y(), 1.5, 1e-5);
  EXPECT_TRUE(DetectDoorsInScan(scan, o).empty());
}

TEST(ClassicalScanTest, OpenDoorwayAtTheGapCentreBehindTheFace) {
  const std::vector<ClassicalHit> d = DetectDoorsInScan(CastScan(WallWithDoorway()), {});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].cls, FeatureClass::kOpenRoom);
  // Gap centre x = 1.5 (up to the beam spacing at the jambs), set back 0.12 m.
  EXPECT_NEAR(d[0].position_m.x(), 1.5, 0.05);
  EXPECT_NEAR(d[0].position_m.y(), 1.62, 0.01);
  EXPECT_GE(d[0].score, 0.5f);
}

TEST(ClassicalScanTest, ClosedPanelOnTheCentrelineIsAClosedRoom) {
  std::vector<Seg> w = WallWithDoorway();
  w.push_back({{1, 1.605}, {2, 1.605}});  // the panel's corridor-side face (centre 1.625)
  const std::vector<ClassicalHit> d = DetectDoorsInScan(CastScan(w), {});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].cls, FeatureClass::kClosedRoom);
  EXPECT_NEAR(d[0].position_m.x(), 1.5, 0.05);
  EXPECT_NEAR(d[0].position_m.y(), 1.605, 0.005);
}

TEST(ClassicalScanTest, DeepRecessAndWideOpeningAreNotDoors) {
  std::vector<Seg> recess = WallWithDoorway();
  recess.push_back({{1, 1.9}, {2, 1.9}});  // 0.4 m deep: deeper than a door frame
  EXPECT_TRUE(DetectDoorsInScan(CastScan(recess), {}).empty());
  // A 1.8 m gap is a corridor, not a door.
  const std::vector<Seg> wide = {
      {{-6, 1.5}, {1, 1.5}}, {{2.8, 1.5}, {8, 1.5}}, {{-6, -1.5}, {8, -1.5}}};
  EXPECT_TRUE(DetectDoorsInScan(CastScan(wide), {}).empty());
}

TEST(ClassicalScanTest, SensorPoseMovesTheHits) {
  dataset::LaserScan scan = CastScan({{{-6, 1.5}, {8, 1.5}}});
  scan.sensor_pose = {0.3, 0.0, 0.0};
  const auto hits = ScanHits(scan, 6.0);
  ASSERT_FALSE(hits.empty());
  EXPECT_NEAR(hits[0].second.y(), 1.5, 1e-5);
  // Beam 270 looks straight left: the hit is 0.3 m ahead of the robot centre.
  for (const auto& [beam, p] : hits) {
    if (beam == 270) {
      EXPECT_NEAR(p.x(), 0.3, 1e-5);
    }
  }
}

}  // namespace
}  // namespace navfeat::infer::eval
