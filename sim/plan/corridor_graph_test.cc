#include "sim/plan/corridor_graph.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/error.h"
#include "sim/plan/test_util.h"

namespace navfeat::sim::plan {
namespace {

TEST(SkeletonizeTest, ThinsABarToItsMiddleRow) {
  CellMask bar(12, 5);
  for (int ix = 1; ix < 11; ++ix) {
    for (int iy = 1; iy < 4; ++iy) bar.set(ix, iy, true);
  }
  const CellMask s = Skeletonize(bar);
  EXPECT_GE(s.Count(), 6);
  for (int iy = 0; iy < 5; ++iy) {
    for (int ix = 0; ix < 12; ++ix) {
      if (s.at(ix, iy)) {
        EXPECT_EQ(iy, 2) << "skeleton pixel off the middle row at x=" << ix;
      }
    }
  }
  // One pixel wide and connected: a chain from its first to its last pixel.
  int first = 12, last = -1;
  for (int ix = 0; ix < 12; ++ix) {
    if (s.at(ix, 2)) first = std::min(first, ix), last = std::max(last, ix);
  }
  EXPECT_EQ(last - first + 1, s.Count());
}

TEST(CorridorGraphTest, PlusHasOneJunctionAndFourDeadEnds) {
  // 61 x 61 cells of 0.1 m, arms 1.1 m wide; the centre of cell 30 is at 3.05 m.
  const auto grid = PlusGrid(61, 11, 0.1);
  const CorridorGraph g = BuildCorridorGraph(grid, {0.2, 0.5});
  ASSERT_EQ(g.nodes.size(), 5u);
  ASSERT_EQ(g.edges.size(), 4u);
  int junctions = 0, dead_ends = 0;
  for (int v = 0; v < 5; ++v) {
    const GraphNode& n = g.nodes[v];
    if (n.kind == NodeKind::kJunction) {
      ++junctions;
      EXPECT_EQ(g.Degree(v), 4);
      EXPECT_NEAR(n.position_m.x(), 3.05, 0.1);
      EXPECT_NEAR(n.position_m.y(), 3.05, 0.1);
    } else {
      ++dead_ends;
      EXPECT_EQ(n.kind, NodeKind::kDeadEnd);
      EXPECT_EQ(g.Degree(v), 1);
      // On an arm's centreline, beyond 2 m from the centre.
      const double dx = std::abs(n.position_m.x() - 3.05), dy = std::abs(n.position_m.y() - 3.05);
      EXPECT_LE(std::min(dx, dy), 0.15) << n.position_m.transpose();
      EXPECT_GE(std::max(dx, dy), 2.0) << n.position_m.transpose();
    }
  }
  EXPECT_EQ(junctions, 1);
  EXPECT_EQ(dead_ends, 4);
  for (const GraphEdge& e : g.edges) {
    EXPECT_EQ(e.points.front(), g.nodes[e.a].position_m);
    EXPECT_EQ(e.points.back(), g.nodes[e.b].position_m);
    EXPECT_GT(e.length_m, 2.0);
    EXPECT_LT(e.length_m, 3.0);
  }
}

TEST(CorridorGraphTest, RingWithoutJunctionsIsOneLoop) {
  // A square ring corridor 5 cells wide around a 10 x 10 block.
  common::map::MapInfo info;
  info.resolution_m = 0.1;
  common::map::OccupancyGrid grid(22, 22, info, common::map::kOccupied);
  for (int iy = 1; iy < 21; ++iy) {
    for (int ix = 1; ix < 21; ++ix) {
      const bool block = ix >= 6 && ix < 16 && iy >= 6 && iy < 16;
      if (!block) grid.at(ix, iy) = common::map::kFree;
    }
  }
  const CorridorGraph g = BuildCorridorGraph(grid, {0.1, 0.5});
  ASSERT_EQ(g.edges.size(), 1u);
  ASSERT_EQ(g.nodes.size(), 1u);
  EXPECT_EQ(g.edges[0].a, g.edges[0].b);
  EXPECT_EQ(g.nodes[0].kind, NodeKind::kLoop);
  // Around the ring's centreline (a 1.5 m square) give or take the corners.
  EXPECT_NEAR(g.edges[0].length_m, 6.0, 0.6);
}

TEST(CorridorGraphTest, FootprintTooLargeForTheMapThrows) {
  const auto grid = PlusGrid(31, 5, 0.1);
  EXPECT_THROW(BuildCorridorGraph(grid, {0.5, 0.5}), common::Error);
}

}  // namespace
}  // namespace navfeat::sim::plan
