#include "sim/plan/planner.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "sim/plan/corridor_graph.h"
#include "sim/plan/free_space.h"
#include "sim/plan/test_util.h"

namespace navfeat::sim::plan {
namespace {

// Two rooms side by side, 1 m cells; only the left one (x in 1..4) reachable from (1.5, 1.5).
common::map::OccupancyGrid TwoRooms() {
  return AsciiGrid({"##########", "#....#...#", "#....#...#", "#....#...#", "##########"});
}

std::string ErrorOf(const common::map::OccupancyGrid& grid, const Waypoints& w,
                    double radius_m = 0.5) {
  PlanOptions options;
  options.footprint_radius_m = radius_m;
  try {
    PlanThroughWaypoints(grid, w, options, "w.yaml");
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}

TEST(PlannerTest, PathThroughWaypointsStaysInFreeSpace) {
  const auto grid = TwoRooms();
  Waypoints w;
  w.points_m = {{1.5, 1.5}, {4.5, 3.5}, {1.5, 3.5}};
  PlanOptions options;
  options.footprint_radius_m = 0.5;
  const PlannedPath p = PlanThroughWaypoints(grid, w, options, "w.yaml");
  EXPECT_EQ(p.points_m.front(), w.points_m[0]);
  EXPECT_EQ(p.points_m.back(), w.points_m[2]);
  for (const auto& q : p.points_m) {
    const auto c = grid.WorldToCell(q);
    EXPECT_TRUE(grid.IsFree(c.x(), c.y())) << q.transpose();
  }
  EXPECT_GE(p.length_m, (w.points_m[1] - w.points_m[0]).norm() + 3.0);
  EXPECT_NEAR(p.start_yaw_rad, std::atan2(1.0, 1.0), 1e-12);  // first A* step is diagonal
}

TEST(PlannerTest, BadWaypointsNameTheWaypoint) {
  const auto grid = TwoRooms();
  Waypoints w;
  w.points_m = {{1.5, 1.5}, {5.5, 2.5}};
  EXPECT_EQ(ErrorOf(grid, w),
            "w.yaml: waypoints[1] (5.5, 2.5): inside a wall (cell (5, 2) is occupied)");
  w.points_m = {{1.5, 1.5}, {12.0, 2.5}};
  EXPECT_EQ(ErrorOf(grid, w),
            "w.yaml: waypoints[1] (12, 2.5): outside the map (cell (12, 2) of a 10 x 5 grid)");
  w.points_m = {{1.5, 1.5}, {7.5, 2.5}};
  EXPECT_EQ(ErrorOf(grid, w),
            "w.yaml: waypoints[1] (7.5, 2.5): unreachable from waypoints[0] (1.5, 1.5): no "
            "collision-free path for a footprint radius of 0.5 m");
  w.points_m = {{1.5, 1.5}};
  EXPECT_EQ(ErrorOf(grid, w, 0.6),
            "w.yaml: waypoints[0] (1.5, 1.5): too close to a wall: 0.5 m of clearance, the "
            "footprint needs 0.6 m");
}

TEST(PlannerTest, MapWithoutFreeSpaceIsAnError) {
  Waypoints w;
  w.points_m = {{1.5, 1.5}};
  EXPECT_EQ(ErrorOf(AsciiGrid({"###", "#?#", "###"}), w),
            "w.yaml: map has no free space: no cell is free (0..free_thresh)");
  EXPECT_THROW(PlanRoute(AsciiGrid({"###", "###"}), RouteKind::kCoverage, {}, "m.yaml"),
               common::Error);
}

TEST(PlannerTest, EveryEdgeRouteOnAPlusDrivesEachArmTwice) {
  const auto grid = PlusGrid(61, 11, 0.1);
  PlanOptions options;
  options.footprint_radius_m = 0.2;
  const PlannedPath every = PlanRoute(grid, RouteKind::kEveryEdgeTwice, options, "plus");
  const PlannedPath cover = PlanRoute(grid, RouteKind::kCoverage, options, "plus");
  EXPECT_EQ(every.graph_edges, 4);
  EXPECT_EQ(every.route_edges, 4);
  EXPECT_EQ(every.route_steps, 8);
  EXPECT_EQ(cover.route_steps, 6);  // two arms repeated to pair up four dead ends
  EXPECT_EQ(every.points_m.front(), every.points_m.back());  // a closed tour
  const CellMask free = Traversable(grid, 0.2);
  for (const auto& q : every.points_m) {
    const auto c = grid.WorldToCell(q);
    EXPECT_TRUE(free.at(c.x(), c.y())) << q.transpose();
  }
}

TEST(PlannerTest, ShortExcursionsAreCutLongOnesKept) {
  // Along x with a 0.3 m stub up at x = 1 and back.
  const std::vector<Eigen::Vector2d> stub = {{0, 0},   {1, 0},   {1, 0.1}, {1, 0.2}, {1, 0.3},
                                             {1, 0.2}, {1, 0.1}, {1, 0},   {2, 0}};
  EXPECT_EQ(RemoveShortExcursions(stub, 2.0),
            (std::vector<Eigen::Vector2d>{{0, 0}, {1, 0}, {2, 0}}));
  // The same stub 1.5 m long (3 m out and back) stays.
  std::vector<Eigen::Vector2d> spur = {{0, 0}, {1, 0}, {1, 1.5}, {1, 0}, {2, 0}};
  EXPECT_EQ(RemoveShortExcursions(spur, 2.0), spur);
  // A small loop: back near (not exactly at) its start.
  const std::vector<Eigen::Vector2d> loop = {{0, 0},     {1, 0},       {1.3, 0.3},
                                             {1.0, 0.5}, {1.05, 0.05}, {2, 0}};
  EXPECT_EQ(RemoveShortExcursions(loop, 2.0),
            (std::vector<Eigen::Vector2d>{{0, 0}, {1, 0}, {1.05, 0.05}, {2, 0}}));
}

TEST(PlannerTest, ResampleSpacesPointsEvenly) {
  const auto r = Resample({{0, 0}, {1, 0}, {1, 1.2}}, 0.5);
  // Samples at 0, 0.5, 1, 1.5 m; the one at 2 m is 0.2 m (< half a step) from the end,
  // which replaces it.
  ASSERT_EQ(r.size(), 5u);
  EXPECT_TRUE(r[1].isApprox(Eigen::Vector2d(0.5, 0)));
  EXPECT_TRUE(r[2].isApprox(Eigen::Vector2d(1.0, 0)));
  EXPECT_TRUE(r[3].isApprox(Eigen::Vector2d(1.0, 0.5)));
  EXPECT_EQ(r[4], Eigen::Vector2d(1.0, 1.2));
}

// Two areas joined by a 1 m corridor: too narrow to turn in at 0.65 m, drivable at 0.435 m.
TEST(PlannerTest, RouteVisitsBothAreasThroughANarrowCorridor) {
  const auto grid = DumbbellGrid(10);
  PlanOptions options;
  options.footprint_radius_m = 0.65;
  options.min_bridged_part_m = 0.0;  // the areas' graphs are 0.9 and 1.9 m long
  for (RouteKind kind : {RouteKind::kEveryEdgeTwice, RouteKind::kCoverage}) {
    const PlannedPath p = PlanRoute(grid, kind, options, "dumbbell");
    EXPECT_EQ(p.graph_components, 2);
    EXPECT_EQ(p.bridges, 1);
    EXPECT_EQ(p.route_edges, p.graph_edges);
    EXPECT_EQ(p.unrouted_share, 0.0);
    double min_x = 1e9, max_x = -1e9;
    for (const auto& q : p.points_m) min_x = std::min(min_x, q.x()), max_x = std::max(max_x, q.x());
    EXPECT_LT(min_x, 4.0);  // inside the left area (x < 4.1 m)
    EXPECT_GT(max_x, 6.2);  // inside the right area (x > 6.1 m)
  }
  // A part shorter than min_bridged_part_m is not worth the squeeze: the left area's
  // 0.9 m graph is left out, the 1.9 m one kept.
  options.min_bridged_part_m = 1.0;
  const PlannedPath skip = PlanRoute(grid, RouteKind::kEveryEdgeTwice, options, "dumbbell");
  EXPECT_EQ(skip.bridges, 0);
  EXPECT_LT(skip.route_edges, skip.graph_edges);
  for (const auto& q : skip.points_m) EXPECT_GT(q.x(), 6.1);
  options.min_bridged_part_m = 0.0;
  // Without joining, only one area is driven and the rest is reported.
  options.passage_radius_m = 0.0;
  const PlannedPath p = PlanRoute(grid, RouteKind::kEveryEdgeTwice, options, "dumbbell");
  EXPECT_EQ(p.bridges, 0);
  EXPECT_LT(p.route_edges, p.graph_edges);
  EXPECT_GT(p.unrouted_share, 0.2);
  EXPECT_LT(p.unrouted_share, 0.5);  // the part with the longer skeleton is routed
  bool left = false, right = false;
  for (const auto& q : p.points_m) left |= q.x()<4.0, right |= q.x()> 6.2;
  EXPECT_NE(left, right);  // one area only
}

// The unrouted share counts only corridors in the start's free space: a walled-off area
// (a room behind a blocked doorway) is no loss, a passage too narrow to drive is.
TEST(PlannerTest, UnroutedShareCountsOnlyTheStartsFreeSpace) {
  PlanOptions options;
  options.footprint_radius_m = 0.65;
  // No corridor at all: two separate areas, one routed.
  const PlannedPath walled = PlanRoute(DumbbellGrid(0), RouteKind::kEveryEdgeTwice, options, "w");
  EXPECT_EQ(walled.graph_components, 2);
  EXPECT_LT(walled.route_edges, walled.graph_edges);
  EXPECT_EQ(walled.unrouted_share, 0.0);
  // A 0.8 m corridor (clearance 0.35 m < the 0.435 m passage radius): the other area is
  // in the same free space, but out of reach: its share of the graph is reported.
  const auto grid = DumbbellGrid(8);
  options.min_bridged_part_m = 0.0;
  const PlannedPath narrow = PlanRoute(grid, RouteKind::kEveryEdgeTwice, options, "n");
  EXPECT_EQ(narrow.bridges, 0);
  const CorridorGraph graph = BuildCorridorGraph(grid, {0.65, 0.5});
  double left_m = 0.0, right_m = 0.0;
  for (const GraphEdge& e : graph.edges) (e.points[0].x() < 5.0 ? left_m : right_m) += e.length_m;
  // The area with the longer skeleton is routed (here the right one: 1.9 vs 0.9 m).
  ASSERT_GT(right_m, left_m);
  EXPECT_NEAR(narrow.region_graph_m, left_m + right_m, 1e-9);
  EXPECT_NEAR(narrow.unrouted_share, left_m / (left_m + right_m), 1e-12);
}

}  // namespace
}  // namespace navfeat::sim::plan
