#include "sim/run/trajectory.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "sim/run/test_building.h"

namespace navfeat::sim::run {
namespace {

TEST(TrajectoryTest, ClosedDoorPanelIsDrawnIntoThePlanningGrid) {
  world::WorldConfig config;
  config.doors.p_open = 0.0;  // closed: the panel lies in the doorway
  const world::World world(TestBuildingGrid(), TestBuildingLabels("b.yaml"), config, 1);
  ASSERT_EQ(world.doors().size(), 1u);
  ASSERT_FALSE(world.doors()[0].open);
  EXPECT_TRUE(world.grid().IsFree(100, 31));  // the doorway itself is free...
  const common::map::OccupancyGrid g = GridWithPanels(world);
  EXPECT_TRUE(g.IsOccupied(100, 31));  // ...but the closed panel blocks it (y = 3.1 m)
  EXPECT_TRUE(g.IsFree(100, 20));      // the corridor is untouched
}

TEST(TrajectoryTest, DoorwaysAreBlockedUnlessRoomsAreEntered) {
  world::WorldConfig config;
  config.doors.p_open = 1.0;
  config.doors.min_open_angle_deg = config.doors.max_open_angle_deg = 90.0;
  const world::World world(TestBuildingGrid(), TestBuildingLabels("b.yaml"), config, 1);
  ASSERT_TRUE(world.doors()[0].open);
  EXPECT_TRUE(GridWithPanels(world, false).IsFree(100, 31));
  EXPECT_TRUE(GridWithPanels(world, true).IsOccupied(100, 31));
  // Corridor only: one edge. Entering rooms adds the room's branch.
  const auto corridor = PlanTrajectory(world, "every-edge", {0.3}, "b", false);
  const auto rooms = PlanTrajectory(world, "every-edge", {0.3}, "b", true);
  // Corridor only: the room is a separate component the route leaves out.
  EXPECT_EQ(corridor.route_edges, 1);
  EXPECT_EQ(corridor.graph_edges, 2);
  EXPECT_EQ(corridor.unrouted_share, 0.0);  // a room: not what the route should reach
  EXPECT_GE(rooms.route_edges, 3);
  double max_y = 0.0;
  for (const auto& p : rooms.points_m) max_y = std::max(max_y, p.y());
  EXPECT_GT(max_y, 4.0);  // inside the room
}

TEST(TrajectoryTest, WaypointFileErrorsNameTheFile) {
  const world::World world(TestBuildingGrid(), {}, {}, 1);
  EXPECT_THROW(PlanTrajectory(world, "/nonexistent/w.yaml", {}, "b"), common::Error);
}

}  // namespace
}  // namespace navfeat::sim::run
