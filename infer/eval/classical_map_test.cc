#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "infer/eval/classical.h"

namespace navfeat::infer::eval {
namespace {

// A 16 x 16 m robot-centred image at 0.05 m: free where `free(x, y)` (robot frame, pixel
// centres), occupied elsewhere.
OccupancyImage Image(const std::function<bool(double, double)>& free) {
  OccupancyImage im;
  im.height_px = im.width_px = 320;
  im.resolution_m = 0.05;
  im.cells.resize(320 * 320);
  for (int r = 0; r < 320; ++r) {
    for (int c = 0; c < 320; ++c) {
      const double x = (160 - r - 0.5) * 0.05, y = (160 - c - 0.5) * 0.05;
      im.cells[r * 320 + c] = free(x, y) ? Cell::kFree : Cell::kOccupied;
    }
  }
  return im;
}

// The distance from `p` to the nearest hit of class `cls` (infinity if none).
double Nearest(const std::vector<ClassicalHit>& hits, const Eigen::Vector2d& p) {
  double best = INFINITY;
  for (const ClassicalHit& h : hits) best = std::min(best, (h.position_m - p).norm());
  return best;
}

// A 2 m main corridor across the view 1 m ahead (x in [0, 2]) and a 1.6 m branch leaving
// it forward: the generator's labels are the branch mouth 1.0 m up the branch from the
// centreline crossing (2, 0) and the arm mouths 0.8 m along the arms (1, +-0.8).
OccupancyImage TJunction() {
  return Image(
      [](double x, double y) { return (x > 0 && x < 2) || (x >= 2 && std::abs(y) < 0.8); });
}

TEST(ClassicalMapTest, TJunctionGivesThreeMouths) {
  const std::vector<ClassicalHit> hits = DetectCorridorMouths(TJunction(), {});
  ASSERT_EQ(hits.size(), 3u);
  for (const ClassicalHit& h : hits) EXPECT_EQ(h.cls, FeatureClass::kCorridor);
  // Within 0.25 m (the skeleton junction sits where the back wall and the branch corners are
  // equidistant, 0.16 m up the branch from the crossing of the centrelines).
  EXPECT_LT(Nearest(hits, {2.0, 0.0}), 0.25);
  EXPECT_LT(Nearest(hits, {1.0, 0.8}), 0.25);
  EXPECT_LT(Nearest(hits, {1.0, -0.8}), 0.25);
}

TEST(ClassicalMapTest, StraightCorridorAndCorridorWithDoorHaveNoMouths) {
  EXPECT_TRUE(
      DetectCorridorMouths(Image([](double x, double) { return x > 0 && x < 2; }), {}).empty());
  // A 0.9 m doorway off the corridor into a room: the room branch is too narrow.
  const OccupancyImage door = Image([](double x, double y) {
    return (x > 0 && x < 2) || (x >= 2 && x < 2.25 && std::abs(y) < 0.45) ||
           (x >= 2.25 && x < 6 && std::abs(y) < 2.5);
  });
  EXPECT_TRUE(DetectCorridorMouths(door, {}).empty());
}

// An L: a 1.6 m corridor from behind the robot that turns left at the origin; the mouths
// are 0.8 m from the corner square's centre along each arm.
TEST(ClassicalMapTest, LBendGivesTwoMouths) {
  const OccupancyImage l = Image([](double x, double y) {
    return (x < 0.8 && std::abs(y) < 0.8) || (y > -0.8 && std::abs(x) < 0.8);
  });
  const std::vector<ClassicalHit> hits = DetectCorridorMouths(l, {});
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_LT(Nearest(hits, {-0.8, 0.0}), 0.3);
  EXPECT_LT(Nearest(hits, {0.0, 0.8}), 0.3);
}

TEST(ClassicalMapTest, FuseInputsOccupiedWins) {
  DetectorInput in;
  in.gmap.height_px = in.gmap.width_px = 2;
  in.gmap.resolution_m = 4.0;
  in.gmap.cells = {-1, 0, 100, 50};
  const OccupancyImage map_only = FuseInputs(in, false, true);
  EXPECT_EQ(map_only.cells,
            (std::vector<Cell>{Cell::kUnknown, Cell::kFree, Cell::kOccupied, Cell::kUnknown}));
  // One beam straight ahead hitting at 2 m: the pixels of the forward half it crosses.
  in.scan.angles_rad = {0.0f};
  in.scan.ranges_m = {2.0f};
  const OccupancyImage fused = FuseInputs(in, true, true);
  // Pixel (0, 0) covers x in [0, 4], y in [0, 4]: the hit at (2, 0) lies on its edge with
  // pixel (0, 1); the laser raster marks the hit pixel occupied.
  EXPECT_TRUE(fused.cells[0] == Cell::kOccupied || fused.cells[1] == Cell::kOccupied);
  EXPECT_EQ(fused.cells[2], Cell::kOccupied);  // the map's wall stays
}

TEST(ClassicalDetectorTest, TJunctionInTheGMapGivesCorridorDetections) {
  const OccupancyImage t = TJunction();
  DetectorInput in;
  in.robot_pose = Pose2(10.0, 5.0, M_PI / 2);
  in.gmap.height_px = in.gmap.width_px = 320;
  in.gmap.resolution_m = 0.05;
  for (Cell c : t.cells) in.gmap.cells.push_back(c == Cell::kFree ? 0 : 100);
  ClassicalDetector det;
  const std::vector<Detection> d = det.Detect(in);
  ASSERT_EQ(d.size(), 3u);
  for (const Detection& x : d) {
    EXPECT_EQ(x.cls, FeatureClass::kCorridor);
    // Map frame: the robot at (10, 5) facing +y, so robot (x, y) -> map (10 - y, 5 + x).
    EXPECT_NEAR(x.position_map_m.x(), 10.0 - x.position_robot_m.y(), 1e-9);
    EXPECT_NEAR(x.position_map_m.y(), 5.0 + x.position_robot_m.x(), 1e-9);
  }
  det.options().threshold = 1.01f;  // above every score
  EXPECT_TRUE(det.Detect(in).empty());
}

}  // namespace
}  // namespace navfeat::infer::eval
