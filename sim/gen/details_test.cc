#include "sim/gen/details.h"

#include <gtest/gtest.h>

namespace navfeat::sim::gen {
namespace {

int Count(const common::map::OccupancyGrid& g, int8_t v) {
  int n = 0;
  for (int8_t c : g.cells()) n += c == v;
  return n;
}

TEST(DrawWallsTest, SquareRingOfTheGivenThickness) {
  // 0.1 m cells; a 1 x 1 m room at [0.5, 1.5]^2 holds cells 5..14 (100 cells).
  Canvas c(20, 20, 0.1, Vec2(0, 0), Rigid2{});
  Plan plan;
  plan.rooms.push_back({1, Shape::Box(Vec2(1, 1), 0, 0.5, 0.5), {}});
  c.Claim(plan.rooms[0].box, 1);
  DrawWalls(plan, 0.2, &c);
  // Grown to [0.3, 1.7]^2: cells 3..16, a 14 x 14 block less the room.
  EXPECT_EQ(Count(c.grid(), common::map::kFree), 100);
  EXPECT_EQ(Count(c.grid(), common::map::kOccupied), 14 * 14 - 100);
  EXPECT_EQ(c.grid().at(3, 3), common::map::kOccupied);  // square corner, not rounded
  EXPECT_EQ(c.grid().at(2, 5), common::map::kUnknown);
}

TEST(DrawPanelsTest, ClosedPanelSealsTheDoorwayAndSparesTheCentreline) {
  // A 0.3 m wall along y = 1 (y in [0.85, 1.15]) with a 1 m doorway at x in [1, 2].
  Canvas c(60, 40, 0.05, Vec2(0, 0), Rigid2{});
  c.Claim(Shape::Box(Vec2(1.5, 1.0), 0, 0.5, 0.2), 1);
  Plan plan;
  DoorPlan d;
  d.jamb_a = Vec2(1, 1);
  d.jamb_b = Vec2(2, 1);
  d.room_normal = Vec2(0, 1);
  d.wall_t_m = 0.3;
  plan.doors.push_back(d);
  DrawPanels(plan, &c);
  // The panel lies at y = 1 + 0.14; every column of the opening is blocked there, and
  // the centreline row (y = 1) stays free.
  for (int ix = 20; ix < 40; ++ix) {
    bool blocked = false;
    for (int iy = 0; iy < 40; ++iy)
      blocked = blocked || c.grid().at(ix, iy) == common::map::kOccupied;
    EXPECT_TRUE(blocked) << ix;
    EXPECT_EQ(c.grid().at(ix, 20), common::map::kFree) << ix;
  }
  EXPECT_EQ(c.grid().at(30, 22), common::map::kOccupied);  // centre y 1.125: 0.015 from the panel
  EXPECT_NEAR(PanelHalfThickness(0.05), 0.036, 1e-12);
}

TEST(DrawClutterTest, FurnitureStaysInsideRoomsAndClearOfDoors) {
  Canvas c(200, 200, 0.05, Vec2(0, 0), Rigid2{});
  Plan plan;
  plan.rooms.push_back({1, Shape::Box(Vec2(5, 5), 0, 3, 2.5), {0}});
  c.Claim(plan.rooms[0].box, 1);
  DoorPlan d;
  d.jamb_a = Vec2(4.5, 2.4);
  d.jamb_b = Vec2(5.5, 2.4);
  plan.doors.push_back(d);
  common::Rng rng(3);
  DrawClutter(2.0, plan, &c, rng);
  int occupied_in_room = 0;
  for (int iy = 0; iy < 200; ++iy) {
    for (int ix = 0; ix < 200; ++ix) {
      const Vec2 p = c.CellCenterBuilding(ix, iy);
      if (c.grid().at(ix, iy) == common::map::kOccupied) {
        EXPECT_LT(plan.rooms[0].box.SignedDistance(p), 0);
        EXPECT_GT((p - Vec2(5, 2.4)).norm(), 1.3);
        ++occupied_in_room;
      }
    }
  }
  EXPECT_GT(occupied_in_room, 0);
}

TEST(DrawFurnitureGroupsTest, NoneAtDensityZeroAndGroupsClearOfEdgesLabelsAndDoors) {
  // A 10 x 10 m hall centred at (6, 6) on 0.05 m cells, a doorway in its wall at (6, 1)
  // and a label (keep-clear point) at (9, 6).
  auto make = [](Canvas* c, Plan* plan) {
    Hall h;
    h.parts.push_back(Shape::Box(Vec2(6, 6), 0, 5, 5));
    plan->skeleton.halls.push_back(h);
    c->Claim(h.parts[0], 1);
    DoorPlan d;
    d.jamb_a = Vec2(5.5, 1);
    d.jamb_b = Vec2(6.5, 1);
    plan->doors.push_back(d);
  };
  const std::vector<Vec2> keep_clear = {Vec2(9, 6)};
  {
    Canvas c(240, 240, 0.05, Vec2(0, 0), Rigid2{});
    Plan plan;
    make(&c, &plan);
    common::Rng rng(5), fresh(5);
    EXPECT_EQ(DrawFurnitureGroups(0.0, keep_clear, plan, &c, rng), 0);
    EXPECT_EQ(Count(c.grid(), common::map::kOccupied), 0);
    EXPECT_EQ(rng.NextU64(), fresh.NextU64());  // no number drawn: old maps keep their bytes
  }
  Canvas c(240, 240, 0.05, Vec2(0, 0), Rigid2{}), again(240, 240, 0.05, Vec2(0, 0), Rigid2{});
  Plan plan, plan2;
  make(&c, &plan);
  make(&again, &plan2);
  common::Rng rng(5), rng2(5);
  const int groups = DrawFurnitureGroups(2.0, keep_clear, plan, &c, rng);
  EXPECT_GE(groups, 3);
  EXPECT_EQ(DrawFurnitureGroups(2.0, keep_clear, plan2, &again, rng2), groups);
  EXPECT_EQ(c.grid().cells(), again.grid().cells());
  int occupied = 0;
  for (int iy = 0; iy < 240; ++iy) {
    for (int ix = 0; ix < 240; ++ix) {
      if (c.grid().at(ix, iy) != common::map::kOccupied) continue;
      ++occupied;
      const Vec2 p = c.CellCenterBuilding(ix, iy);
      EXPECT_LT(plan.skeleton.halls[0].parts[0].SignedDistance(p), -1.0) << ix << " " << iy;
      EXPECT_GT((p - Vec2(9, 6)).norm(), 1.5);
      EXPECT_GT((p - Vec2(6, 1)).norm(), 2.0);
    }
  }
  // Legs and outlines, not blocks: a group is a few dozen cells at most.
  EXPECT_GT(occupied, groups);
  EXPECT_LT(occupied, 120 * groups);
}

}  // namespace
}  // namespace navfeat::sim::gen
