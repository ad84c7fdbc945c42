#include "infer/eval/wall_score.h"

#include <gtest/gtest.h>

#include <cmath>

namespace navfeat::infer::eval {
namespace {

using common::map::kFree;
using common::map::kOccupied;
constexpr auto kHit = sim::world::UnknownPolicy::kHit;

// A corridor 10 m long and 2 m wide (0.1 m cells; y = 0.1 .. 2.1 m) between a south wall
// (row 0) and a north wall 2 cells thick (y = 2.1 .. 2.3 m) with a closed door 1 m wide at
// x = 4.5 .. 5.5 m (label at (5, 2.2)), and a room behind it (y = 2.3 .. 4.1 m, north wall
// row 41). Both ends open onto unknown.
struct Corridor {
  common::map::MapLabels labels;
  sim::world::World world;
};

Corridor MakeCorridor() {
  common::map::MapInfo info;
  info.resolution_m = 0.1;
  common::map::OccupancyGrid g(100, 42, info, kFree);
  for (int x = 0; x < 100; ++x) {
    g.at(x, 0) = g.at(x, 41) = kOccupied;
    if (x < 45 || x > 54) g.at(x, 21) = g.at(x, 22) = kOccupied;
  }
  common::map::MapLabels l;
  common::map::Feature door;
  door.id = "door";
  door.cls = FeatureClass::kClosedRoom;
  door.position_m = {5.0, 2.2};
  common::map::Doorway d;
  d.jamb_a_m = {4.5, 2.2};
  d.jamb_b_m = {5.5, 2.2};
  d.room = common::map::Side::kLeft;  // north of a -> b
  d.swing = common::map::Side::kLeft;
  d.room_mapped = false;  // the door keeps its label's state: closed
  door.door = d;
  l.features = {door};
  sim::world::World w(g, l, {}, 1);
  return {l, std::move(w)};
}

// The robot drives the corridor's middle (y = 1 m) facing east, a frame every 0.5 m.
std::vector<WallSample> SeenFromTheCorridor(const sim::world::World& world) {
  SeenWalls seen(world, kHit, FieldOfView{});
  for (int k = 1; k <= 19; ++k) {
    const Pose2 pose(0.5 * k, 1.0, 0.0);
    seen.Mark(pose, pose);
  }
  return seen.Seen();
}

MapScore Scored(const common::map::MapLabels& labels, const MapScoreOptions& o) {
  const std::vector<ScoredPoint> features = {
      {FeatureClass::kClosedRoom, 0.9f, {5.0, 2.15}},  // on its door: matched
      {FeatureClass::kClosedRoom, 0.8f, {2.0, 0.15}},  // south wall: on a plain wall
      {FeatureClass::kClosedRoom, 0.7f, {8.0, 2.1}},   // north wall, 3 m from the door
      {FeatureClass::kClosedRoom, 0.6f, {5.8, 2.1}},   // 0.81 m from the door, unmatched
      {FeatureClass::kOpenRoom, 0.9f, {7.0, 0.15}},    // another class
  };
  return ScoreMap(features, labels, {true}, o);
}

// Seen: the south wall's 100 cells and the north wall's 90 corridor-facing cells (the room
// behind the closed door and the wall's back are not). Farther than 1 m from the door:
// 100 + 80 cells (the north wall's x <= 3.95 and x >= 6.05), 18 m; 2 closed rooms on them.
TEST(WallScore, CorridorWithOneDoor) {
  const Corridor c = MakeCorridor();
  const std::vector<WallSample> seen = SeenFromTheCorridor(c.world);
  // 100 + 90, and the two jambs' inner faces north of the panel, seen past its edge to
  // within the tolerance (both within 0.6 m of the label).
  EXPECT_EQ(seen.size(), 192u);
  MapScoreOptions o;
  EXPECT_NEAR(PlainWallM(seen, c.labels, o), 18.0, 1e-9);
  const PlainWallCount p = ScorePlainWalls(seen, Scored(c.labels, o), c.labels, o);
  EXPECT_EQ(p.closed_rooms, 2);
  EXPECT_NEAR(p.plain_wall_m, 18.0, 1e-9);
  EXPECT_NEAR(p.per_20m(), 40.0 / 18.0, 1e-9);
  EXPECT_EQ(PlainWallLine(p), "closed rooms on plain walls: 2 over 18.0 m seen (2.22 per 20 m)");
  for (const WallSample& w : seen) EXPECT_LT(w.position_m.y(), 2.3);  // nothing of the room
}

// A margin of 0.6 m: the north wall's x <= 4.35 and x >= 5.65 (88 cells), and the feature
// 0.81 m from the door counts.
TEST(WallScore, MarginIsAnOption) {
  const Corridor c = MakeCorridor();
  const std::vector<WallSample> seen = SeenFromTheCorridor(c.world);
  MapScoreOptions o;
  o.plain_wall_margin_m = 0.6;
  const PlainWallCount p = ScorePlainWalls(seen, Scored(c.labels, o), c.labels, o);
  EXPECT_EQ(p.closed_rooms, 3);
  EXPECT_NEAR(p.plain_wall_m, 18.8, 1e-9);
}

// Split: the test region x < 4.8 m holds 48 + 40 plain-wall cells and the south-wall feature.
TEST(WallScore, SplitRegion) {
  Corridor c = MakeCorridor();
  const std::vector<WallSample> seen = SeenFromTheCorridor(c.world);
  common::map::SplitRegion test;
  test.split = common::map::Split::kTest;
  test.polygon_m = {{-1, -1}, {4.8, -1}, {4.8, 5}, {-1, 5}};
  c.labels.regions = {test};
  MapScoreOptions o;
  o.split = common::map::Split::kTest;
  const PlainWallCount p = ScorePlainWalls(seen, Scored(c.labels, o), c.labels, o);
  EXPECT_EQ(p.closed_rooms, 1);
  EXPECT_NEAR(p.plain_wall_m, 8.8, 1e-9);
}

TEST(WallScore, SumsAndNoWall) {
  PlainWallCount a{2, 10.0}, b{1, 30.0};
  a += b;
  EXPECT_EQ(a.closed_rooms, 3);
  EXPECT_DOUBLE_EQ(a.plain_wall_m, 40.0);
  EXPECT_DOUBLE_EQ(a.per_20m(), 1.5);
  EXPECT_TRUE(std::isnan(PlainWallCount{}.per_20m()));
  EXPECT_EQ(PlainWallLine({}), "closed rooms on plain walls: 0 over 0.0 m seen (– per 20 m)");
}

}  // namespace
}  // namespace navfeat::infer::eval
