// The column walk (raycast_columns.cc) through the public entry points: CastGrid uses
// it, CastGridPlain never does.
#include <gtest/gtest.h>

#include <cmath>

#include "common/random.h"
#include "sim/world/raycast.h"

namespace navfeat::sim::world {
namespace {

common::map::OccupancyGrid Free(int w, int h) {
  common::map::MapInfo info;
  info.resolution_m = 1.0;
  return common::map::OccupancyGrid(w, h, info, common::map::kFree);
}

TEST(ColumnWalk, LongJumpsLandExactlyOnAFarWall) {
  // 300 free columns, a wall at x = 250: the ray from (0.5, 100.25) jumps most of the
  // way and must still report the wall's face exactly, for shallow and steep slopes.
  common::map::OccupancyGrid g = Free(300, 200);
  for (int y = 0; y < 200; ++y) g.at(250, y) = common::map::kOccupied;
  const RayCaster rc(g, UnknownPolicy::kFree);
  for (double a : {0.0, 0.1, -0.3, 0.35}) {  // all reach x = 250 inside the grid
    const double dx = std::cos(a), dy = std::sin(a);
    EXPECT_DOUBLE_EQ(rc.CastGrid(0.5, 100.25, dx, dy, 1000), (250 - 0.5) / dx) << a;
  }
  // Steeper than 45° the walk runs along y: a floor wall at y = 10, from y = 190.7.
  common::map::OccupancyGrid f = Free(200, 200);
  for (int x = 0; x < 200; ++x) f.at(x, 10) = common::map::kOccupied;
  const RayCaster rf(f, UnknownPolicy::kFree);
  for (double a : {-M_PI / 2 + 0.01, -M_PI / 2 - 0.4, -1.3}) {
    const double dx = std::cos(a), dy = std::sin(a);
    EXPECT_DOUBLE_EQ(rf.CastGrid(100.3, 190.7, dx, dy, 1000), (190.7 - 11) / -dy) << a;
  }
}

TEST(ColumnWalk, MaxRangeCutsJumpsAndWalks) {
  common::map::OccupancyGrid g = Free(300, 20);
  g.at(200, 10) = common::map::kOccupied;
  const RayCaster rc(g, UnknownPolicy::kFree);
  EXPECT_DOUBLE_EQ(rc.CastGrid(0.5, 10.5, 1, 1e-9, 199.5), 199.5);  // reaches the face exactly
  EXPECT_DOUBLE_EQ(rc.CastGrid(0.5, 10.5, 1, 1e-9, 199.49), 199.49);
  EXPECT_DOUBLE_EQ(rc.CastGrid(0.5, 10.5, 1, 1e-9, 250), 199.5);
  EXPECT_DOUBLE_EQ(rc.CastGrid(0.5, 10.5, 1, 1e-9, 37.25), 37.25);  // mid-jump
}

TEST(ColumnWalk, LatticePointsAreHandedToTheDda) {
  // A 45° ray from a cell centre meets a lattice point at every column: between the two
  // diagonal wall cells (4,3) and (3,4) it must stop at (4,4), not slip through.
  common::map::OccupancyGrid g = Free(10, 10);
  g.at(4, 3) = g.at(3, 4) = common::map::kOccupied;
  const RayCaster rc(g);
  const double s = std::sqrt(0.5);
  EXPECT_DOUBLE_EQ(rc.CastGrid(0.5, 0.5, s, s, 100), 3.5 / s);
  EXPECT_DOUBLE_EQ(rc.CastGrid(0.5, 0.5, s, s, 100), rc.CastGridPlain(0.5, 0.5, s, s, 100));
  // Slope 1/2 from (0.5, 0.25): w = 0.5, 1.0 (lattice), ... the side cell (2, 0) is hit.
  common::map::OccupancyGrid h = Free(10, 10);
  h.at(2, 0) = common::map::kOccupied;
  const RayCaster rh(h);
  const double n = std::sqrt(1.25);
  EXPECT_DOUBLE_EQ(rh.CastGrid(0.5, 0.25, 1 / n, 0.5 / n, 100), 1.5 * n);
}

TEST(ColumnWalk, SameAnswerAsTheDdaInEveryOctant) {
  // Rooms with pillars; rays in all directions, from centres and from arbitrary points.
  common::map::OccupancyGrid g = Free(160, 140);
  common::Rng rng(11);
  for (int k = 0; k < 300; ++k) {
    const int x = int(rng.UniformInt(uint64_t(160))), y = int(rng.UniformInt(uint64_t(140)));
    g.at(x, y) = common::map::kOccupied;
  }
  g.at(80, 70) = common::map::kFree;
  for (auto policy : {UnknownPolicy::kHit, UnknownPolicy::kFree}) {
    const RayCaster rc(g, policy);
    for (int k = 0; k < 20000; ++k) {
      const double x = k % 2 ? 80.5 : rng.Uniform(0, 160), y = k % 2 ? 70.5 : rng.Uniform(0, 140);
      const double a = rng.Uniform(-M_PI, M_PI);
      const double dx = std::cos(a), dy = std::sin(a);
      const double max_r = k % 3 ? 300 : rng.Uniform(0, 40);
      ASSERT_DOUBLE_EQ(rc.CastGrid(x, y, dx, dy, max_r), rc.CastGridPlain(x, y, dx, dy, max_r))
          << k << ": " << x << "," << y << " a=" << a << " max=" << max_r;
    }
  }
}

}  // namespace
}  // namespace navfeat::sim::world
