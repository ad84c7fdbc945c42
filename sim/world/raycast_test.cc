#include "sim/world/raycast.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/random.h"

namespace navfeat::sim::world {
namespace {

using common::map::OccupancyGrid;

// A free w x h grid at 1 m per cell, origin (0, 0), with the listed cells occupied.
OccupancyGrid Grid(int w, int h, std::initializer_list<std::pair<int, int>> occupied,
                   double res = 1.0) {
  common::map::MapInfo info;
  info.resolution_m = res;
  OccupancyGrid g(w, h, info, common::map::kFree);
  for (auto [x, y] : occupied) g.at(x, y) = common::map::kOccupied;
  return g;
}

const double kS = std::sqrt(0.5);

TEST(RayCaster, AxisParallelBothDirections) {
  RayCaster rc(Grid(6, 3, {{0, 1}, {5, 1}}));
  EXPECT_DOUBLE_EQ(rc.CastGrid(2.5, 1.5, 1, 0, 100), 2.5);   // enters x = 5
  EXPECT_DOUBLE_EQ(rc.CastGrid(2.5, 1.5, -1, 0, 100), 1.5);  // enters x = 1 (cell 0's face)
  EXPECT_DOUBLE_EQ(rc.CastGrid(2.25, 1.5, 1, 0, 100), 2.75);
  // Up and down: no walls in column 2, so the grid edge (unknown beyond = hit).
  EXPECT_DOUBLE_EQ(rc.CastGrid(2.5, 1.25, 0, 1, 100), 1.75);
  EXPECT_DOUBLE_EQ(rc.CastGrid(2.5, 1.25, 0, -1, 100), 1.25);
}

TEST(RayCaster, SubCellHitDistance) {
  // Column x = 3 is a wall; ray from (0.25, 0.75) along (0.6, 0.8) enters it at x = 3.
  RayCaster rc(Grid(4, 6, {{3, 0}, {3, 1}, {3, 2}, {3, 3}, {3, 4}, {3, 5}}));
  EXPECT_DOUBLE_EQ(rc.CastGrid(0.25, 0.75, 0.6, 0.8, 100), 2.75 / 0.6);
  EXPECT_DOUBLE_EQ(rc.CastGridPlain(0.25, 0.75, 0.6, 0.8, 100), 2.75 / 0.6);
  // Down-left onto a floor wall (row y = 0): enters at its top face y = 1.
  RayCaster row(Grid(6, 4, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}}));
  EXPECT_DOUBLE_EQ(row.CastGrid(4.5, 3.5, -0.6, -0.8, 100), 2.5 / 0.8);  // enters y = 1
}

TEST(RayCaster, DiagonalThroughCornersDoesNotLeak) {
  // A diagonal wall of cells touching only at corners: (1,0), (0,1). A 45° ray from
  // (0.5, 0.5) in free cell (0,0) passes lattice point (1,1), which the closed squares
  // of (1,0) and (0,1) both contain: it must stop there, not slip through.
  RayCaster rc(Grid(4, 4, {{1, 0}, {0, 1}}));
  EXPECT_DOUBLE_EQ(rc.CastGrid(0.5, 0.5, kS, kS, 100), 0.5 / kS);
  EXPECT_DOUBLE_EQ(rc.CastGridPlain(0.5, 0.5, kS, kS, 100), 0.5 / kS);
  // Only the diagonal cell (2,2) occupied: hit at its corner (2,2).
  RayCaster d(Grid(4, 4, {{2, 2}}));
  EXPECT_DOUBLE_EQ(d.CastGrid(0.5, 0.5, kS, kS, 100), 1.5 / kS);
  // Down-left from (3.5, 3.5) through (3,3) and (2,2): (1,2) touches (2,2) from the side.
  RayCaster s(Grid(4, 4, {{1, 2}}));
  EXPECT_DOUBLE_EQ(s.CastGrid(3.5, 3.5, -kS, -kS, 100), 1.5 / kS);  // corner (2,2)
}

TEST(RayCaster, StartInsideOrOnAWall) {
  RayCaster rc(Grid(4, 4, {{1, 1}}));
  EXPECT_EQ(rc.CastGrid(1.5, 1.5, 1, 0, 100), 0.0);
  EXPECT_EQ(rc.CastGrid(2.0, 1.5, 1, 0, 100), 0.0);    // on its right face
  EXPECT_EQ(rc.CastGrid(2.0, 2.0, kS, kS, 100), 0.0);  // on its corner
  EXPECT_EQ(rc.CastGrid(1.5, 1.5, 0, -1, 100), 0.0);
}

TEST(RayCaster, MaxRangeAndOutside) {
  const OccupancyGrid g = Grid(10, 3, {});
  RayCaster hit(g, UnknownPolicy::kHit), free(g, UnknownPolicy::kFree);
  EXPECT_DOUBLE_EQ(hit.CastGrid(0.5, 1.5, 1, 0, 4.0), 4.0);
  EXPECT_DOUBLE_EQ(hit.CastGrid(0.5, 1.5, 1, 0, 100.0), 9.5);   // grid edge = hit
  EXPECT_DOUBLE_EQ(free.CastGrid(0.5, 1.5, 1, 0, 100.0), 100);  // leaves the grid
  EXPECT_DOUBLE_EQ(free.CastGrid(0.5, 1.5, 1, 0, 9.0), 9.0);
  // Origin outside: a hit under kHit, the ray enters the grid under kFree.
  EXPECT_EQ(hit.CastGrid(-1.0, 1.5, 1, 0, 100), 0.0);
  RayCaster wall(Grid(10, 3, {{4, 1}}), UnknownPolicy::kFree);
  EXPECT_DOUBLE_EQ(wall.CastGrid(-1.5, 1.5, 1, 0, 100), 5.5);
  EXPECT_DOUBLE_EQ(wall.CastGrid(-1.5, 1.5, 1, 0, 5.0), 5.0);
  EXPECT_DOUBLE_EQ(wall.CastGrid(-1.5, 5.5, 1, 0, 100), 100);  // misses the grid
}

TEST(RayCaster, UnknownPolicy) {
  OccupancyGrid g = Grid(6, 1, {});
  g.at(3, 0) = common::map::kUnknown;
  EXPECT_DOUBLE_EQ(RayCaster(g, UnknownPolicy::kHit).CastGrid(0.5, 0.5, 1, 0, 100), 2.5);
  EXPECT_DOUBLE_EQ(RayCaster(g, UnknownPolicy::kFree).CastGrid(0.5, 0.5, 1, 0, 100), 100);
}

TEST(RayCaster, RayAlongAGridLineTouchesBothSides) {
  // Ray on the line x = 2 going up: cells (1, 3) and (2, 5) lie on either side.
  RayCaster left(Grid(4, 8, {{1, 3}}));
  EXPECT_DOUBLE_EQ(left.CastGrid(2.0, 0.5, 0, 1, 100), 2.5);
  RayCaster right(Grid(4, 8, {{2, 5}}));
  EXPECT_DOUBLE_EQ(right.CastGrid(2.0, 0.5, 0, 1, 100), 4.5);
  EXPECT_DOUBLE_EQ(right.CastGrid(2.0, 7.5, 0, -1, 100), 1.5);  // from above: enters y = 6
  RayCaster horiz(Grid(8, 4, {{5, 1}}));
  EXPECT_DOUBLE_EQ(horiz.CastGrid(0.5, 2.0, 1, 0, 100), 4.5);
  EXPECT_DOUBLE_EQ(horiz.CastGrid(7.5, 2.0, -1, 0, 100), 1.5);
}

// cos(3 pi / 2) is -1.8e-16, not 0: from an origin on the grid line x = 20 such a ray
// leaves its column at distance 0 and, after a jump over free space, the restart found that
// boundary behind it and stepped back: it never ended. Now it runs along the line.
TEST(RayCaster, RayAlmostAlongAGridLineAfterAJumpEnds) {
  // Walls in columns 9 and 25: column 20's code is below a jump, column 19's allows one, and
  // the old restart came back to the same state.
  OccupancyGrid g = Grid(41, 41, {});
  for (int y = 0; y < 41; ++y) g.at(9, y) = g.at(25, y) = common::map::kOccupied;
  RayCaster rc(g);
  const double dx = std::cos(1.5 * M_PI);
  ASSERT_NE(dx, 0.0);
  EXPECT_DOUBLE_EQ(rc.CastGrid(20.0, 30.5, dx, -1, 100), 30.5);  // to the grid's edge
  EXPECT_DOUBLE_EQ(rc.CastGrid(20.0, 30.5, dx, -1, 100), rc.CastGridPlain(20.0, 30.5, dx, -1, 100));
  EXPECT_DOUBLE_EQ(rc.CastGrid(20.5, 20.0, -1, std::sin(M_PI), 100), 10.5);  // enters x = 10
  EXPECT_DOUBLE_EQ(rc.Cast({20.0, 30.5}, 1.5 * M_PI, 100), 30.5);
  EXPECT_DOUBLE_EQ(rc.Cast({20.0, 30.5}, 1.5 * M_PI, 7), 7);
}

TEST(RayCaster, ClearanceIsSquareToSquareDistance) {
  RayCaster rc(Grid(15, 15, {{7, 7}}), UnknownPolicy::kFree);
  EXPECT_FLOAT_EQ(rc.Clearance(7, 7), 0.0f);
  EXPECT_FLOAT_EQ(rc.Clearance(8, 8), 0.0f);  // touches the hit cell's corner
  EXPECT_FLOAT_EQ(rc.Clearance(7, 9), 1.0f);
  EXPECT_FLOAT_EQ(rc.Clearance(10, 9), std::sqrt(5.0f));  // offset (3, 2) -> (2, 1)
  // The padding ring is a stop set too: (0, 0) is next to it, (2, 7) two cells off it.
  EXPECT_FLOAT_EQ(rc.Clearance(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(rc.Clearance(2, 7), 2.0f);
}

// The fast path (clearance jumps) must give the plain DDA's answer on every ray, and
// the plain DDA's answer must be right: free before t, touching a hit cell at t.
TEST(RayCaster, FastEqualsPlainAndIsCorrectOnRandomRays) {
  common::Rng rng(7);
  OccupancyGrid g = Grid(120, 90, {});
  for (int k = 0; k < 60; ++k) {  // random wall segments, horizontal and vertical
    const bool horizontal = k % 2 == 0;
    const int x = rng.UniformInt(0, 110), y = rng.UniformInt(0, 80);
    const int len = rng.UniformInt(1, 12), thick = rng.UniformInt(1, 3);
    const int w = horizontal ? len : thick, h = horizontal ? thick : len;
    for (int yy = y; yy < std::min(y + h, 90); ++yy)
      for (int xx = x; xx < std::min(x + w, 120); ++xx) g.at(xx, yy) = common::map::kOccupied;
  }
  for (auto policy : {UnknownPolicy::kHit, UnknownPolicy::kFree}) {
    RayCaster rc(g, policy);
    int checked = 0;
    for (int k = 0; k < 4000; ++k) {
      const double x = rng.Uniform(0, 120), y = rng.Uniform(0, 90);
      const double a = rng.Uniform(-M_PI, M_PI);
      const double dx = std::cos(a), dy = std::sin(a);
      const double max_r = 200;
      const double plain = rc.CastGridPlain(x, y, dx, dy, max_r);
      const double fast = rc.CastGrid(x, y, dx, dy, max_r);
      ASSERT_DOUBLE_EQ(fast, plain) << "ray " << k << " from " << x << "," << y << " a=" << a;
      if (plain == 0.0 || plain == max_r) continue;
      // Free up to just before the hit, a hit cell just after it.
      for (double s = 0.0; s < plain - 1e-6; s += 0.05) {
        ASSERT_FALSE(rc.IsHitCell(std::floor(x + s * dx), std::floor(y + s * dy)));
      }
      const double s = plain + 1e-7;
      ASSERT_TRUE(rc.IsHitCell(std::floor(x + s * dx), std::floor(y + s * dy)));
      ++checked;
    }
    EXPECT_GT(checked, 2000);
  }
}

TEST(RayCaster, FanMatchesSingleCastsWithPanelsAndRotatedOrigin) {
  common::Rng rng(3);
  OccupancyGrid g = Grid(80, 60, {}, 0.05);
  g.mutable_info().origin = Eigen::Vector3d(-1.0, 2.0, 0.3);
  for (int k = 0; k < 150; ++k) g.at(rng.UniformInt(0, 79), rng.UniformInt(0, 59)) = 100;
  RayCaster rc(g);
  rc.SetPanels({Panel{g.GridToWorld({40, 30}), 1.0, 0.8, 0.04},
                Panel{g.GridToWorld({20, 10}), -2.0, 0.9, 0.04}});
  for (int k = 0; k < 30; ++k) {
    const Eigen::Vector2d o = g.GridToWorld({rng.Uniform(0, 80), rng.Uniform(0, 60)});
    const double yaw0 = rng.Uniform(-M_PI, M_PI), inc = 1.5 * M_PI / 540;
    std::vector<double> fan(541);
    rc.CastFan(o, yaw0, inc, 541, 3.0, fan.data());
    for (int i = 0; i < 541; ++i) {
      ASSERT_NEAR(fan[i], rc.Cast(o, yaw0 + i * inc, 3.0), 1e-9) << k << " beam " << i;
    }
  }
}

TEST(RayCaster, WorldFrameWithRotatedOrigin) {
  // 0.5 m cells, origin at (10, 20) turned by +90°: grid +x points along world +y.
  OccupancyGrid g = Grid(8, 4, {{6, 1}}, 0.5);
  g.mutable_info().origin = Eigen::Vector3d(10.0, 20.0, M_PI / 2);
  RayCaster rc(g);
  // Grid point (1.5, 1.5) cells = world (10 - 0.75, 20 + 0.75). Grid +x = world yaw 90°.
  const Eigen::Vector2d o(10.0 - 0.75, 20.0 + 0.75);
  EXPECT_NEAR(rc.Cast(o, M_PI / 2, 100), 4.5 * 0.5, 1e-12);
  EXPECT_NEAR(rc.Cast(o, M_PI / 2, 1.0), 1.0, 1e-12);
}

TEST(RayCaster, PanelsAreHitAndTheClosestHitWins) {
  RayCaster rc(Grid(10, 3, {{8, 1}}));
  EXPECT_DOUBLE_EQ(rc.Cast({0.5, 1.5}, 0.0, 100), 7.5);
  rc.SetPanels({Panel{{4.0, 1.0}, M_PI / 2, 1.0, 0.04}});
  EXPECT_NEAR(rc.Cast({0.5, 1.5}, 0.0, 100), 3.48, 1e-12);
  EXPECT_NEAR(rc.Cast({9.5 - 3.0, 1.5}, M_PI, 100), 6.5 - 4.02, 1e-12);
  EXPECT_NEAR(rc.Cast({0.5, 1.5}, 0.0, 2.0), 2.0, 1e-12);  // beyond max range
  // A panel behind the wall is not seen.
  rc.SetPanels({Panel{{8.7, 1.0}, M_PI / 2, 1.0, 0.04}});
  EXPECT_DOUBLE_EQ(rc.Cast({0.5, 1.5}, 0.0, 100), 7.5);
  double fan[3];
  rc.SetPanels({Panel{{4.0, 1.0}, M_PI / 2, 1.0, 0.04}});
  rc.CastFan({0.5, 1.5}, -M_PI / 2, M_PI / 2, 3, 100, fan);
  EXPECT_DOUBLE_EQ(fan[0], 1.5);  // down to the grid edge
  EXPECT_NEAR(fan[1], 3.48, 1e-12);
  EXPECT_DOUBLE_EQ(fan[2], 1.5);
}

}  // namespace
}  // namespace navfeat::sim::world
