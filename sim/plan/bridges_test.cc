#include "sim/plan/bridges.h"

#include <gtest/gtest.h>

#include "sim/plan/free_space.h"
#include "sim/plan/test_util.h"

namespace navfeat::sim::plan {
namespace {

// Graph at 0.65 m (too wide for the 1 m corridor), bridged at 0.435 m.
BridgeReport Bridge(const common::map::OccupancyGrid& grid, CorridorGraph* graph) {
  *graph = BuildCorridorGraph(grid, {0.65, 0.5});
  return BridgeComponents(grid, ClearanceM(grid), 0.435, {}, graph);
}

TEST(BridgesTest, ComponentIdsFollowEdges) {
  CorridorGraph g;
  g.nodes.resize(4);
  g.edges.push_back({2, 0, {}, 1.0});
  int count = 0;
  EXPECT_EQ(ComponentIds(g, &count), (std::vector<int>{0, 1, 0, 2}));
  EXPECT_EQ(count, 3);
}

TEST(BridgesTest, NarrowCorridorJoinsTheTwoAreas) {
  const auto grid = DumbbellGrid(10);  // 1 m wide: centre clearance 0.45 m
  CorridorGraph graph;
  const size_t edges_before = BuildCorridorGraph(grid, {0.65, 0.5}).edges.size();
  const BridgeReport r = Bridge(grid, &graph);
  EXPECT_EQ(r.components_before, 2);
  EXPECT_EQ(r.bridges, 1);
  EXPECT_EQ(r.components_after, 1);
  EXPECT_FLOAT_EQ(r.min_bridge_clearance_m, 0.45f);  // the corridor's middle rows
  ASSERT_EQ(graph.edges.size(), edges_before + 1);
  const GraphEdge& bridge = graph.edges.back();
  EXPECT_EQ(bridge.points.front(), graph.nodes[bridge.a].position_m);
  EXPECT_EQ(bridge.points.back(), graph.nodes[bridge.b].position_m);
  // From one area to the other, through the whole corridor (x 4.1 .. 6.1 m).
  EXPECT_LT(std::min(bridge.points.front().x(), bridge.points.back().x()), 4.1);
  EXPECT_GT(std::max(bridge.points.front().x(), bridge.points.back().x()), 6.1);
  EXPECT_GT(bridge.length_m, 2.0);
  int count = 0;
  ComponentIds(graph, &count);
  EXPECT_EQ(count, 1);
}

TEST(BridgesTest, PartsShorterThanTheMinimumAreNotBridged) {
  const auto grid = DumbbellGrid(10);
  CorridorGraph graph = BuildCorridorGraph(grid, {0.65, 0.5});
  const size_t edges_before = graph.edges.size();
  // The two areas' graphs are 0.9 and 1.9 m long: one of them is below 1 m.
  BridgeReport r = BridgeComponents(grid, ClearanceM(grid), 0.435, {}, &graph, 1.0);
  EXPECT_EQ(r.small_parts, 1);
  EXPECT_EQ(r.bridges, 0);
  EXPECT_EQ(graph.edges.size(), edges_before);
  r = BridgeComponents(grid, ClearanceM(grid), 0.435, {}, &graph, 0.85);  // both longer
  EXPECT_EQ(r.small_parts, 0);
  EXPECT_EQ(r.bridges, 1);
}

TEST(BridgesTest, TooNarrowCorridorStaysSplit) {
  const auto grid = DumbbellGrid(8);  // 0.8 m wide: clearance 0.35 m < 0.435 m
  CorridorGraph graph;
  const BridgeReport r = Bridge(grid, &graph);
  EXPECT_EQ(r.components_before, 2);
  EXPECT_EQ(r.bridges, 0);
  EXPECT_EQ(r.components_after, 2);
  EXPECT_EQ(r.min_bridge_clearance_m, 0.0);
}

TEST(BridgesTest, SingleComponentIsLeftAlone) {
  const auto grid = DumbbellGrid(16);  // 1.6 m: the graph is connected at 0.65 m
  CorridorGraph graph;
  const size_t edges_before = BuildCorridorGraph(grid, {0.65, 0.5}).edges.size();
  const BridgeReport r = Bridge(grid, &graph);
  EXPECT_EQ(r.components_before, 1);
  EXPECT_EQ(r.bridges, 0);
  EXPECT_EQ(graph.edges.size(), edges_before);
}

}  // namespace
}  // namespace navfeat::sim::plan
