#include "sim/gen/rooms.h"

#include <gtest/gtest.h>

namespace navfeat::sim::gen {
namespace {

TEST(DoorPlanTest, PanelSegmentAtTheSwingFace) {
  DoorPlan d;
  d.jamb_a = Vec2(0, 0);
  d.jamb_b = Vec2(1, 0);
  d.room_normal = Vec2(0, 1);
  d.wall_t_m = 0.2;
  d.angle_deg = 0;
  Vec2 h, e;
  d.PanelSegment(&h, &e);
  EXPECT_NEAR((h - Vec2(0, 0.09)).norm(), 0, 1e-12);  // 1 cm inside the room-side face
  EXPECT_NEAR((e - Vec2(0.98, 0.09)).norm(), 0, 1e-12);
  d.angle_deg = 90;
  d.PanelSegment(&h, &e);
  EXPECT_NEAR((e - Vec2(0, 1.07)).norm(), 0, 1e-12);
  d.hinge_a = false;
  d.swing_into_room = false;
  d.PanelSegment(&h, &e);
  EXPECT_NEAR((h - Vec2(1, -0.09)).norm(), 0, 1e-12);
  EXPECT_NEAR((e - Vec2(1, -1.07)).norm(), 0, 1e-12);
  EXPECT_FALSE(d.Closed());
}

// One straight 2 m corridor along y = 10 on a 30 x 20 m canvas.
struct OneCorridor {
  Plan plan;
  Canvas canvas{600, 400, 0.05, Vec2(0, 0), Rigid2{}};
  OneCorridor() {
    plan.skeleton.nodes = {{Vec2(2, 10)}, {Vec2(28, 10)}};
    plan.skeleton.edges = {{0, 1, 2.0}};
    plan.wall_t_m = 0.25;
  }
};

TEST(PlaceRoomsTest, RoomsLineBothSidesOneWallApartWithDoorsOntoTheCorridor) {
  OneCorridor w;
  common::Rng rng(4);
  PlaceRooms(RoomParams{}, &w.plan, &w.canvas, rng);
  ASSERT_GE(w.plan.rooms.size(), 6u);
  int above = 0, below = 0;
  for (const RoomPlan& r : w.plan.rooms) {
    // The face towards the corridor is exactly one wall thickness off the corridor face.
    const double near_face = std::abs(r.box.center().y() - 10) - r.box.hy();
    EXPECT_NEAR(near_face, 1.0 + 0.25, 1e-9);
    (r.box.center().y() > 10 ? above : below)++;
    EXPECT_FALSE(r.doors.empty());
  }
  EXPECT_GT(above, 0);
  EXPECT_GT(below, 0);
  for (const DoorPlan& d : w.plan.doors) {
    const double width = (d.jamb_b - d.jamb_a).norm();
    EXPECT_GE(width, 0.8);
    EXPECT_LE(width, 1.2);
    const Vec2 mid = 0.5 * (d.jamb_a + d.jamb_b);
    if (std::abs(d.jamb_a.y() - d.jamb_b.y()) < 1e-9) {
      // A door onto the corridor: on the wall centreline, the room away from the corridor.
      EXPECT_NEAR(std::abs(mid.y() - 10), 1.0 + 0.125, 1e-9);
      EXPECT_GT(d.room_normal.dot(Vec2(0, mid.y() - 10)), 0);
    }
    EXPECT_TRUE(d.panel || d.angle_deg == 0);
  }
}

TEST(PlaceRoomsTest, SameSeedSamePlan) {
  OneCorridor a, b;
  common::Rng ra(9), rb(9);
  PlaceRooms(RoomParams{}, &a.plan, &a.canvas, ra);
  PlaceRooms(RoomParams{}, &b.plan, &b.canvas, rb);
  ASSERT_EQ(a.plan.doors.size(), b.plan.doors.size());
  EXPECT_TRUE(a.canvas.grid() == b.canvas.grid());
  EXPECT_EQ(a.plan.recesses.size(), b.plan.recesses.size());
}

}  // namespace
}  // namespace navfeat::sim::gen
