#include "infer/seen_walls.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"

namespace navfeat::infer {
namespace {

using common::map::kFree;
using common::map::kOccupied;
using common::map::OccupancyGrid;
constexpr auto kHit = sim::world::UnknownPolicy::kHit;

OccupancyGrid FreeGrid(int w, int h) {
  common::map::MapInfo info;
  info.resolution_m = 0.1;
  return OccupancyGrid(w, h, info, kFree);
}

double TotalM(const std::vector<WallSample>& s) {
  double m = 0;
  for (const WallSample& w : s) m += w.length_m;
  return m;
}

TEST(WallSurface, AxisAlignedWallOneCellPerColumn) {
  // A wall 3 cells thick along the bottom: only its top row faces free space (outside the
  // grid is not free).
  OccupancyGrid g = FreeGrid(10, 10);
  for (int x = 0; x < 10; ++x) {
    for (int y = 0; y < 3; ++y) g.at(x, y) = kOccupied;
  }
  const std::vector<WallSample> s = WallSurface(g);
  ASSERT_EQ(s.size(), 10u);
  for (int x = 0; x < 10; ++x) {
    EXPECT_DOUBLE_EQ(s[x].position_m.x(), 0.05 + 0.1 * x);
    EXPECT_DOUBLE_EQ(s[x].position_m.y(), 0.25);
    EXPECT_DOUBLE_EQ(s[x].length_m, 0.1);
  }
}

TEST(WallSurface, DiagonalWallHasItsTrueLength) {
  // The half-plane y <= x: its surface is the 12 diagonal cells, 0.1 * sqrt(2) m each, so
  // 1.2 * sqrt(2) m in all, the boundary's length (count x resolution: 1.2 m).
  OccupancyGrid g = FreeGrid(12, 12);
  for (int x = 0; x < 12; ++x) {
    for (int y = 0; y <= x; ++y) g.at(x, y) = kOccupied;
  }
  const std::vector<WallSample> s = WallSurface(g);
  ASSERT_EQ(s.size(), 12u);
  for (int i = 0; i < 12; ++i) {
    EXPECT_DOUBLE_EQ(s[i].position_m.x(), s[i].position_m.y());
    EXPECT_NEAR(s[i].length_m, 0.1 * std::sqrt(2.0), 1e-12);
  }
  EXPECT_NEAR(TotalM(s), 1.2 * std::sqrt(2.0), 1e-12);
}

TEST(WallSurface, LoneCellAndThinWall) {
  OccupancyGrid g = FreeGrid(10, 10);
  g.at(2, 2) = kOccupied;  // a lone cell: no direction, one cell's edge
  for (int x = 0; x < 10; ++x) g.at(x, 7) = kOccupied;  // 1 cell thick: both faces, one cell
  const std::vector<WallSample> s = WallSurface(g);
  ASSERT_EQ(s.size(), 11u);
  EXPECT_DOUBLE_EQ(s[0].length_m, 0.1);
  EXPECT_NEAR(TotalM(s), 1.1, 1e-12);
}

// The laser stops at unknown cells by default: unknown space bounding the free space is wall
// (most walls of the real maps are).
TEST(WallSurface, UnknownIsWallWhereTheLaserStopsAtIt) {
  OccupancyGrid g = FreeGrid(10, 10);
  for (int x = 0; x < 10; ++x) {
    for (int y = 5; y < 10; ++y) g.at(x, y) = common::map::kUnknown;
  }
  const std::vector<WallSample> hit = WallSurface(g);
  ASSERT_EQ(hit.size(), 10u);
  EXPECT_DOUBLE_EQ(hit[0].position_m.y(), 0.55);
  EXPECT_NEAR(TotalM(hit), 1.0, 1e-12);
  EXPECT_TRUE(WallSurface(g, sim::world::UnknownPolicy::kFree).empty());
}

// A wall 2 cells thick across a 6 x 4 m room of 0.1 m cells, at y = 2.0 .. 2.2 m: its
// south face (row 20, centres y = 2.05) and north face (row 21, y = 2.15).
sim::world::World WallWorld() {
  OccupancyGrid g = FreeGrid(60, 40);
  for (int x = 0; x < 60; ++x) g.at(x, 20) = g.at(x, 21) = kOccupied;
  return sim::world::World(g, {}, {}, 1);
}

// Seen from (3.02, 1): the ray to a south-face centre (x, 2.05) meets the face 0.05 m
// before it, times dist / 1.05; within the 0.1 m tolerance while dist <= 2.1 m, i.e.
// |x - 3.02| <= 1.819: x = 1.25 .. 4.75, 36 cells. The north face is the wall's back.
TEST(SeenWalls, FrontFaceSeenToWithinTheToleranceBackFaceNever) {
  const sim::world::World world = WallWorld();
  SeenWalls seen(world, kHit, FieldOfView{});
  EXPECT_EQ(seen.surface_cells(), 120u);
  const Pose2 facing(3.02, 1.0, M_PI / 2);
  seen.Mark(facing, facing);
  std::vector<WallSample> s = seen.Seen();
  ASSERT_EQ(s.size(), 36u);
  EXPECT_NEAR(s.front().position_m.x(), 1.25, 1e-12);
  EXPECT_NEAR(s.back().position_m.x(), 4.75, 1e-12);
  for (const WallSample& w : s) EXPECT_NEAR(w.position_m.y(), 2.05, 1e-12);
  EXPECT_NEAR(TotalM(s), 3.6, 1e-12);
  seen.Mark(facing, facing);  // once seen is seen
  EXPECT_EQ(seen.Seen().size(), 36u);
  // From the other side: the north face, the same 36 cells mirrored.
  const Pose2 north(3.02, 3.2, -M_PI / 2);
  seen.Mark(north, north);
  s = seen.Seen();
  ASSERT_EQ(s.size(), 72u);
  EXPECT_NEAR(s.back().position_m.y(), 2.15, 1e-12);
}

TEST(SeenWalls, OnlyInTheFieldOfView) {
  const sim::world::World world = WallWorld();
  // Facing +x: the 270° fan leaves out the wedge behind, x - 3.02 < -1.05: x >= 2.05 of the
  // 36 cells in sight, 28 cells.
  SeenWalls fan(world, kHit, FieldOfView{});
  const Pose2 east(3.02, 1.0, 0.0);
  fan.Mark(east, east);
  const std::vector<WallSample> s = fan.Seen();
  ASSERT_EQ(s.size(), 28u);
  EXPECT_NEAR(s.front().position_m.x(), 2.05, 1e-12);
  // A 2 x 2 m square does not reach the wall 1.05 m away.
  FieldOfView small;
  small.half_extent_m = 1.0;
  SeenWalls near(world, kHit, small);
  const Pose2 facing(3.02, 1.0, M_PI / 2);
  near.Mark(facing, facing);
  EXPECT_TRUE(near.Seen().empty());
  EXPECT_THROW(SeenWalls(world, kHit, FieldOfView{}, -1.0), common::Error);
}

}  // namespace
}  // namespace navfeat::infer
