#include "sim/world/world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"

namespace navfeat::sim::world {
namespace {

using common::map::Doorway;
using common::map::Feature;
using common::map::FeatureClass;
using common::map::MapLabels;

// 2 m x 2 m at 10 cm: a wall along row 10 (y in [1.0, 1.1)) with a doorway in cells
// 8..11, i.e. jambs at x = 0.8 and x = 1.2 on the wall's centreline y = 1.05.
common::map::OccupancyGrid WallWithDoorway() {
  common::map::MapInfo info;
  info.resolution_m = 0.1;
  common::map::OccupancyGrid g(20, 20, info, common::map::kFree);
  for (int x = 0; x < 20; ++x) {
    if (x < 8 || x > 11) g.at(x, 10) = common::map::kOccupied;
  }
  return g;
}

Doorway Door(common::map::Jamb hinge = common::map::Jamb::kA,
             common::map::Side swing = common::map::Side::kLeft) {
  Doorway d;
  d.jamb_a_m = {0.8, 1.05};
  d.jamb_b_m = {1.2, 1.05};
  d.hinge = hinge;
  d.swing = swing;
  return d;
}

MapLabels OneDoor(const Doorway& d, FeatureClass cls = FeatureClass::kClosedRoom) {
  MapLabels l;
  Feature f;
  f.id = "door1";
  f.cls = cls;
  f.position_m = 0.5 * (d.jamb_a_m + d.jamb_b_m);
  f.door = d;
  l.features.push_back(f);
  return l;
}

TEST(World, PlacePanelHingeAndSwing) {
  const Panel closed = World::PlacePanel(Door(), 0.0, 0.04);
  EXPECT_NEAR(closed.yaw_rad, 0.0, 1e-12);
  EXPECT_NEAR(closed.length_m, 0.4, 1e-12);
  EXPECT_NEAR(closed.hinge_m.x(), 0.8, 1e-12);
  // Left of a->b (+x) is +y: open 90° from either hinge points up.
  const Panel a_left =
      World::PlacePanel(Door(common::map::Jamb::kA, common::map::Side::kLeft), 90, 0.04);
  EXPECT_NEAR(a_left.yaw_rad, M_PI / 2, 1e-12);
  const Panel b_left =
      World::PlacePanel(Door(common::map::Jamb::kB, common::map::Side::kLeft), 90, 0.04);
  EXPECT_NEAR(b_left.hinge_m.x(), 1.2, 1e-12);
  EXPECT_NEAR(std::remainder(b_left.yaw_rad - M_PI / 2, 2 * M_PI), 0.0, 1e-12);
  const Panel a_right =
      World::PlacePanel(Door(common::map::Jamb::kA, common::map::Side::kRight), 30, 0.04);
  EXPECT_NEAR(a_right.yaw_rad, -M_PI / 6, 1e-12);
  const Panel b_right =
      World::PlacePanel(Door(common::map::Jamb::kB, common::map::Side::kRight), 100, 0.04);
  EXPECT_NEAR(std::remainder(b_right.yaw_rad - (M_PI + 100 * M_PI / 180), 2 * M_PI), 0.0, 1e-12);
  EXPECT_LT(b_right.center_m().y(), 1.05);  // swung to the right side (-y)
}

TEST(World, ErasesDrawnPanelsButNotWalls) {
  // Drawn open at 90° (up) from jamb a: column 8, rows 11..14 (the panel's axis runs
  // up x = 0.8 from y = 1.05 to 1.45). Row 15's centre is 0.11 m past its end (within the
  // 0.15 m erase margin), row 16 is 0.21 m off: something else, kept.
  common::map::OccupancyGrid g = WallWithDoorway();
  for (int y = 11; y <= 16; ++y) g.at(8, y) = common::map::kOccupied;
  Doorway d = Door();
  d.panel_in_map = true;
  d.panel_angle_deg = 90;
  EXPECT_EQ(World::ErasePanel(d, DoorConfig{}, g), 5);
  for (int y = 11; y <= 15; ++y) EXPECT_EQ(g.at(8, y), common::map::kFree) << y;
  EXPECT_EQ(g.at(8, 16), common::map::kOccupied);
  for (int x : {0, 6, 7, 12, 13, 19}) EXPECT_EQ(g.at(x, 10), common::map::kOccupied) << x;
  // Drawn closed: the doorway's cells.
  common::map::OccupancyGrid c = WallWithDoorway();
  for (int x = 8; x <= 11; ++x) c.at(x, 10) = common::map::kOccupied;
  d.panel_angle_deg = 0;
  EXPECT_EQ(World::ErasePanel(d, DoorConfig{}, c), 4);
  EXPECT_EQ(c, WallWithDoorway());
  // Not drawn: nothing to erase.
  d.panel_in_map = false;
  EXPECT_EQ(World::ErasePanel(d, DoorConfig{}, c), 0);
}

TEST(World, DoorAnglesStayInRangeAndLabelsFollowStates) {
  int open = 0;
  const int runs = 2000;
  for (uint64_t seed = 0; seed < runs; ++seed) {
    const World w(WallWithDoorway(), OneDoor(Door()), WorldConfig{}, seed);
    ASSERT_EQ(w.doors().size(), 1u);
    const DoorState& s = w.doors()[0];
    EXPECT_EQ(s.feature_id, "door1");
    const FeatureClass cls = w.labels().features[0].cls;
    if (s.open) {
      ++open;
      EXPECT_GE(s.angle_deg, 30.0);
      EXPECT_LE(s.angle_deg, 100.0);
      EXPECT_EQ(cls, FeatureClass::kOpenRoom);
      EXPECT_GT(s.panel.center_m().y(), 1.05);  // swings left = +y
    } else {
      EXPECT_EQ(s.angle_deg, 0.0);
      EXPECT_EQ(cls, FeatureClass::kClosedRoom);
    }
  }
  EXPECT_NEAR(double(open) / runs, 0.5, 0.04);
}

TEST(World, UnmappedRoomKeepsItsLabelledState) {
  Doorway d = Door();
  d.room_mapped = false;
  for (uint64_t seed = 0; seed < 50; ++seed) {
    const World closed(WallWithDoorway(), OneDoor(d, FeatureClass::kClosedRoom), {}, seed);
    EXPECT_FALSE(closed.doors()[0].open);
    EXPECT_EQ(closed.labels().features[0].cls, FeatureClass::kClosedRoom);
    const World open(WallWithDoorway(), OneDoor(d, FeatureClass::kOpenRoom), {}, seed);
    EXPECT_TRUE(open.doors()[0].open);
    EXPECT_EQ(open.labels().features[0].cls, FeatureClass::kOpenRoom);
  }
}

TEST(World, SameSeedSameDoorsAndReplay) {
  WorldConfig cfg;
  cfg.doors.p_open = 1.0;
  const World a(WallWithDoorway(), OneDoor(Door()), cfg, 9);
  const World b(WallWithDoorway(), OneDoor(Door()), cfg, 9);
  const World c(WallWithDoorway(), OneDoor(Door()), cfg, 10);
  EXPECT_EQ(a.doors()[0].angle_deg, b.doors()[0].angle_deg);
  EXPECT_NE(a.doors()[0].angle_deg, c.doors()[0].angle_deg);
  const World replay(WallWithDoorway(), OneDoor(Door()), cfg, a.doors());
  EXPECT_EQ(replay.doors()[0].panel.yaw_rad, a.doors()[0].panel.yaw_rad);
  EXPECT_THROW(World(WallWithDoorway(), OneDoor(Door()), cfg, std::vector<DoorState>{}),
               common::Error);
}

TEST(World, BadInputNamesTheProblem) {
  Doorway d = Door();
  d.jamb_b_m = d.jamb_a_m;
  try {
    World(WallWithDoorway(), OneDoor(d), WorldConfig{}, 1);
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_STREQ(e.what(), "labels: feature 'door1': door jambs coincide (zero width)");
  }
  WorldConfig cfg;
  cfg.doors.p_open = 1.5;
  EXPECT_THROW(World(WallWithDoorway(), OneDoor(Door()), cfg, 1), common::Error);
  cfg = WorldConfig{};
  cfg.doors.min_open_angle_deg = 120;
  EXPECT_THROW(World(WallWithDoorway(), OneDoor(Door()), cfg, 1), common::Error);
}

TEST(World, TheLaserSeesDoorPanels) {
  WorldConfig cfg;
  cfg.doors.p_open = 0.0;  // closed: the panel fills the frame, its face at y = 1.03
  const World closed(WallWithDoorway(), OneDoor(Door()), cfg, 1);
  EXPECT_NEAR(closed.caster().Cast({1.0, 0.05}, M_PI / 2, 10), 0.98, 1e-12);
  cfg.doors.p_open = 1.0;
  const World open(WallWithDoorway(), OneDoor(Door()), cfg, 1);
  const Panel& p = open.doors()[0].panel;
  // Aim at the open panel's midpoint from below the wall: the ray passes the doorway.
  const Eigen::Vector2d from(1.15, 0.05), target = p.center_m();
  const Eigen::Vector2d dir = (target - from).normalized();
  const double r = open.caster().Cast(from, std::atan2(dir.y(), dir.x()), 10);
  EXPECT_NEAR(r, IntersectPanel(p, from, dir), 1e-12);
  EXPECT_LT(r, (target - from).norm());
  EXPECT_GT(r, (target - from).norm() - 0.03);  // within half a thickness of the axis
  ASSERT_EQ(open.panels().size(), 1u);
}

}  // namespace
}  // namespace navfeat::sim::world
