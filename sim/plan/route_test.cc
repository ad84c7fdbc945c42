#include "sim/plan/route.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "sim/plan/test_util.h"

namespace navfeat::sim::plan {
namespace {

// A star: centre node 0 at the origin, dead ends 1..4 at distances 1, 2, 3, 4 along the
// +x, +y, -x, -y axes.
CorridorGraph Star() {
  CorridorGraph g;
  g.nodes.resize(5);
  g.nodes[0].kind = NodeKind::kJunction;
  const Eigen::Vector2d dirs[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (int i = 1; i <= 4; ++i) {
    g.nodes[i].kind = NodeKind::kDeadEnd;
    g.nodes[i].position_m = dirs[i - 1] * i;
    GraphEdge e;
    e.a = 0;
    e.b = i;
    e.points = {g.nodes[0].position_m, g.nodes[i].position_m};
    e.length_m = i;
    g.edges.push_back(e);
  }
  return g;
}

// Checks the walk is connected: each edge joins consecutive nodes, path is continuous.
void ExpectValidWalk(const CorridorGraph& g, const Route& r) {
  ASSERT_EQ(r.nodes.size(), r.edges.size() + 1);
  for (size_t i = 0; i < r.edges.size(); ++i) {
    const GraphEdge& e = g.edges[r.edges[i]];
    const bool fwd = e.a == r.nodes[i] && e.b == r.nodes[i + 1];
    const bool back = e.b == r.nodes[i] && e.a == r.nodes[i + 1];
    EXPECT_TRUE(fwd || back) << "step " << i;
  }
  EXPECT_EQ(r.path_m.front(), g.nodes[r.nodes.front()].position_m);
  EXPECT_EQ(r.path_m.back(), g.nodes[r.nodes.back()].position_m);
}

TEST(RouteTest, EveryEdgeTwiceOnAStar) {
  const CorridorGraph g = Star();
  const Route r = EveryEdgeTwiceRoute(g, 1);
  ExpectValidWalk(g, r);
  EXPECT_EQ(EdgeTraversalCounts(g, r), (std::vector<int>{2, 2, 2, 2}));
  EXPECT_EQ(r.nodes.front(), 1);
  EXPECT_EQ(r.nodes.back(), 1);
  EXPECT_DOUBLE_EQ(r.length_m, 20.0);
  // Each arm out and back: 8 legs, 9 path points (1 start + 1 per leg).
  EXPECT_EQ(r.path_m.size(), 9u);
}

TEST(RouteTest, CoverageRepeatsOnlyTheCheapestPairing) {
  // Odd nodes besides the start 1: 2, 3, 4. Closest pair 2-3 (5 m) is repeated; the
  // route ends at the unpaired dead end 4.
  const CorridorGraph g = Star();
  const Route r = CoverageRoute(g, 1);
  ExpectValidWalk(g, r);
  EXPECT_EQ(EdgeTraversalCounts(g, r), (std::vector<int>{1, 2, 2, 1}));
  EXPECT_EQ(r.nodes.front(), 1);
  EXPECT_EQ(r.nodes.back(), 4);
  EXPECT_DOUBLE_EQ(r.length_m, 15.0);
}

TEST(RouteTest, OnlyTheStartComponentIsRouted) {
  CorridorGraph g = Star();
  // A separate edge 5-6.
  g.nodes.resize(7);
  g.nodes[5].position_m = {10, 10};
  g.nodes[6].position_m = {11, 10};
  g.nodes[5].kind = g.nodes[6].kind = NodeKind::kDeadEnd;
  GraphEdge e;
  e.a = 5;
  e.b = 6;
  e.points = {g.nodes[5].position_m, g.nodes[6].position_m};
  e.length_m = 1;
  g.edges.push_back(e);
  EXPECT_EQ(DefaultStartNode(g), 1);  // the star is longer
  EXPECT_EQ(EdgeTraversalCounts(g, EveryEdgeTwiceRoute(g, 1)), (std::vector<int>{2, 2, 2, 2, 0}));
  EXPECT_EQ(EdgeTraversalCounts(g, CoverageRoute(g, 5)), (std::vector<int>{0, 0, 0, 0, 1}));
}

TEST(RouteTest, EveryEdgeTwiceOnAPlusMap) {
  const CorridorGraph g = BuildCorridorGraph(PlusGrid(61, 11, 0.1), {0.2, 0.5});
  const Route r = EveryEdgeTwiceRoute(g, DefaultStartNode(g));
  ExpectValidWalk(g, r);
  for (int c : EdgeTraversalCounts(g, r)) EXPECT_EQ(c, 2);
  EXPECT_NEAR(r.length_m, 2.0 * g.TotalLengthM(), 1e-9);
}

TEST(RouteTest, BadStartOrEmptyGraphThrows) {
  EXPECT_THROW(EveryEdgeTwiceRoute(Star(), 7), common::Error);
  EXPECT_THROW(DefaultStartNode(CorridorGraph{}), common::Error);
}

}  // namespace
}  // namespace navfeat::sim::plan
