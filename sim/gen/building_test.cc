#include "sim/gen/building.h"

#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <set>

#include "common/error.h"

namespace navfeat::sim::gen {
namespace {

using common::map::FeatureClass;
using common::map::OccupancyGrid;

int8_t At(const OccupancyGrid& g, const Vec2& p) {
  const Eigen::Vector2i c = g.WorldToCell(p);
  return g.ValueOr(c.x(), c.y());
}

// Flood fill over free cells from c, within radius_m of c. Reports whether it reaches a
// cell at least depth_m on the +normal side of the line through c, and on the -normal side.
std::pair<bool, bool> ReachSides(const OccupancyGrid& g, const Vec2& c, const Vec2& normal,
                                 double radius_m, double depth_m) {
  const Eigen::Vector2i start = g.WorldToCell(c);
  std::set<std::pair<int, int>> seen{{start.x(), start.y()}};
  std::deque<Eigen::Vector2i> todo{start};
  bool plus = false, minus = false;
  while (!todo.empty()) {
    const Eigen::Vector2i q = todo.front();
    todo.pop_front();
    const double s = (g.CellCenterWorld(q.x(), q.y()) - c).dot(normal);
    plus = plus || s >= depth_m;
    minus = minus || s <= -depth_m;
    for (const Eigen::Vector2i& d : {Eigen::Vector2i(1, 0), Eigen::Vector2i(-1, 0),
                                     Eigen::Vector2i(0, 1), Eigen::Vector2i(0, -1)}) {
      const Eigen::Vector2i n = q + d;
      if (!g.Contains(n.x(), n.y()) || g.at(n.x(), n.y()) != common::map::kFree) continue;
      if ((g.CellCenterWorld(n.x(), n.y()) - c).norm() > radius_m) continue;
      if (seen.insert({n.x(), n.y()}).second) todo.push_back(n);
    }
  }
  return {plus, minus};
}

GenOptions Opts(uint64_t seed, const char* style = "mixed") {
  GenOptions o;
  o.seed = seed;
  o.style = style;
  o.size_m = Vec2(40, 34);
  return o;
}

TEST(GenerateTest, SameSeedSameMapDifferentSeedDifferentMap) {
  const GeneratedMap a = Generate(Opts(11)), b = Generate(Opts(11)), c = Generate(Opts(12));
  EXPECT_TRUE(a.grid == b.grid);
  ASSERT_EQ(a.labels.features.size(), b.labels.features.size());
  for (size_t i = 0; i < a.labels.features.size(); ++i) {
    EXPECT_EQ(a.labels.features[i].id, b.labels.features[i].id);
    EXPECT_EQ(a.labels.features[i].position_m, b.labels.features[i].position_m);
  }
  EXPECT_FALSE(a.grid == c.grid);
}

// Every label agrees with the map it annotates, over many seeds and all styles.
TEST(GenerateTest, EveryLabelConsistentWithTheMap) {
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const GeneratedMap g = Generate(Opts(seed));
    SCOPED_TRACE("seed " + std::to_string(seed) + ": " + ToString(g.stats.style));
    const Vec2 lo = g.grid.info().origin.head<2>();
    const Vec2 hi = lo + Vec2(g.grid.width_m(), g.grid.height_m());
    std::set<std::string> ids;
    std::map<std::string, int> per_intersection;
    for (const common::map::Feature& f : g.labels.features) {
      SCOPED_TRACE(f.id);
      EXPECT_TRUE(ids.insert(f.id).second);
      EXPECT_TRUE((f.position_m.array() > lo.array() + 0.5).all() &&
                  (f.position_m.array() < hi.array() - 0.5).all());
      EXPECT_EQ(At(g.grid, f.position_m), common::map::kFree) << "a label on a wall";
      if (f.cls == FeatureClass::kCorridor) {
        ASSERT_FALSE(f.door.has_value());
        ++per_intersection[f.intersection];
        // On a corridor centreline at a mouth: at least 0.55 m (half the narrowest
        // corridor, less a cell) to the nearest wall in every direction.
        for (int k = 0; k < 16; ++k) {
          const Vec2 q = f.position_m + 0.55 * Dir(k * M_PI / 8);
          EXPECT_NE(At(g.grid, q), common::map::kOccupied) << "wall near corridor label, dir " << k;
        }
        continue;
      }
      ASSERT_TRUE(f.door.has_value());
      const common::map::Doorway& d = *f.door;
      EXPECT_NEAR((f.position_m - 0.5 * (d.jamb_a_m + d.jamb_b_m)).norm(), 0, 1e-4);  // 0.1 mm
      EXPECT_GE(d.width_m(), 0.8 - 1e-3);
      EXPECT_LE(d.width_m(), 1.2 + 1e-3);
      EXPECT_TRUE(d.room_mapped);
      EXPECT_EQ(f.cls == FeatureClass::kClosedRoom, d.panel_in_map && d.panel_angle_deg == 0);
      const Vec2 u = (d.jamb_b_m - d.jamb_a_m).normalized();
      // The jambs are wall ends: wall just outside the opening, free just inside.
      EXPECT_EQ(At(g.grid, d.jamb_a_m - 0.1 * u), common::map::kOccupied);
      EXPECT_EQ(At(g.grid, d.jamb_b_m + 0.1 * u), common::map::kOccupied);
      EXPECT_EQ(At(g.grid, d.jamb_a_m + 0.1 * u), common::map::kFree);
      EXPECT_EQ(At(g.grid, d.jamb_b_m - 0.1 * u), common::map::kFree);
      for (double s = 0.1; s <= d.width_m() - 0.1; s += 0.05) {
        EXPECT_EQ(At(g.grid, d.jamb_a_m + s * u), common::map::kFree) << "doorway blocked at " << s;
      }
      const Vec2 left = Left(u);
      const Vec2 room_n = d.room == common::map::Side::kLeft ? left : Vec2(-left);
      const Vec2 swing_n = d.swing == common::map::Side::kLeft ? left : Vec2(-left);
      // An open doorway lets you through; a closed one seals it, the panel on the swing side.
      const auto [to_swing, to_other] = ReachSides(g.grid, f.position_m, swing_n, 1.3, 0.5);
      if (f.cls == FeatureClass::kOpenRoom) {
        EXPECT_TRUE(to_swing && to_other) << "open door not passable";
      } else {
        EXPECT_TRUE(to_other) << "closed door: the recess side is not open";
        EXPECT_FALSE(to_swing) << "closed door does not seal the doorway";
      }
      // The room behind exists: open space a little way in.
      const auto [to_room, unused] =
          ReachSides(g.grid, f.position_m + room_n * 0.0, room_n, 1.3, 0.5);
      (void)unused;
      if (f.cls == FeatureClass::kOpenRoom) {
        EXPECT_TRUE(to_room);
      }
    }
    for (const auto& [id, n] : per_intersection) EXPECT_GE(n, 2) << id;
  }
}

// Over a set of seeds every kind of feature and hard negative appears.
TEST(GenerateTest, RequestedFeaturesPresentOverSeeds) {
  GenStats sum;
  std::set<Style> styles;
  int rotated = 0;
  for (uint64_t seed = 1; seed <= 16; ++seed) {
    const GeneratedMap g = Generate(Opts(seed));
    const GenStats& s = g.stats;
    styles.insert(s.style);
    rotated += std::fmod(s.yaw_deg, 90.0) != 0.0;
    sum.l_junctions += s.l_junctions, sum.t_junctions += s.t_junctions;
    sum.x_junctions += s.x_junctions, sum.hall_junctions += s.hall_junctions;
    sum.dead_ends += s.dead_ends, sum.halls += s.halls, sum.alcoves += s.alcoves;
    sum.recesses += s.recesses, sum.closed_doors += s.closed_doors;
    sum.open_doors += s.open_doors, sum.open_doors_without_panel += s.open_doors_without_panel;
    sum.pillars += s.pillars;
    EXPECT_GT(s.closed_doors + s.open_doors, 5) << "seed " << seed;
  }
  EXPECT_EQ(styles.size(), 3u);
  EXPECT_GT(rotated, 0);
  EXPECT_GT(sum.l_junctions, 0);
  EXPECT_GT(sum.t_junctions, 0);
  EXPECT_GT(sum.x_junctions, 0);
  EXPECT_GT(sum.hall_junctions, 0);
  EXPECT_GT(sum.halls, 0);
  EXPECT_GT(sum.dead_ends, 0);
  EXPECT_GT(sum.alcoves, 0);
  EXPECT_GT(sum.recesses, 0);
  EXPECT_GT(sum.open_doors_without_panel, 0);
  EXPECT_GT(sum.open_doors - sum.open_doors_without_panel, 0);
  EXPECT_GT(sum.closed_doors, sum.open_doors);
}

TEST(GenerateTest, SplitModes) {
  GenOptions o = Opts(5);
  o.split = SplitMode::kTrain;
  EXPECT_EQ(Generate(o).labels.whole_map, common::map::Split::kTrain);
  o.split = SplitMode::kTest;
  EXPECT_EQ(Generate(o).labels.whole_map, common::map::Split::kTest);
  o.split = SplitMode::kRegions;
  const GeneratedMap g = Generate(o);
  EXPECT_FALSE(g.labels.whole_map.has_value());
  ASSERT_EQ(g.labels.regions.size(), 2u);
  int train = 0, test = 0;
  for (const common::map::Feature& f : g.labels.features) {
    const auto s = g.labels.SplitAt(f.position_m);
    ASSERT_TRUE(s.has_value()) << f.id << " in no region";
    (*s == common::map::Split::kTrain ? train : test)++;
  }
  EXPECT_GT(train, 0);
  EXPECT_GT(test, 0);
}

TEST(GenerateTest, FixedOptionsAreHonoured) {
  GenOptions o = Opts(3, "hall");
  o.noise = 0;
  o.clutter = 0;
  o.yaw_deg = 30;
  const GeneratedMap g = Generate(o);
  EXPECT_EQ(g.stats.style, Style::kHall);
  EXPECT_EQ(g.stats.noise, 0);
  EXPECT_EQ(g.stats.yaw_deg, 30);
  EXPECT_DOUBLE_EQ(g.grid.resolution_m(), 0.05);
}

TEST(GenerateTest, FurnitureGroupsChangeOnlyTheMapAndOnlyWhenAsked) {
  GenOptions o = Opts(3, "hall");
  const GeneratedMap base = Generate(o);
  o.furniture_groups = 0.0;
  EXPECT_EQ(Generate(o).grid.cells(), base.grid.cells());
  o.furniture_groups = 1.0;
  const GeneratedMap g = Generate(o);
  EXPECT_GT(g.stats.furniture_groups, 0);
  EXPECT_EQ(base.stats.furniture_groups, 0);
  EXPECT_NE(g.grid.cells(), base.grid.cells());
  // The labels do not move: groups keep clear of them.
  ASSERT_EQ(g.labels.features.size(), base.labels.features.size());
  for (size_t i = 0; i < g.labels.features.size(); ++i) {
    EXPECT_EQ(g.labels.features[i].position_m, base.labels.features[i].position_m);
    EXPECT_EQ(g.labels.features[i].cls, base.labels.features[i].cls);
  }
  o.furniture_groups = 2.5;
  EXPECT_THROW(Generate(o), common::Error);
}

TEST(GenerateTest, BadOptionsThrow) {
  GenOptions o = Opts(1, "castle");
  EXPECT_THROW(Generate(o), common::Error);
  o = Opts(1);
  o.size_m = Vec2(5, 40);
  EXPECT_THROW(Generate(o), common::Error);
  o = Opts(1);
  o.noise = 2;
  EXPECT_THROW(Generate(o), common::Error);
  EXPECT_FALSE(StyleFromString("mixed").has_value());
  EXPECT_EQ(StyleFromString("campus"), Style::kCampus);
}

}  // namespace
}  // namespace navfeat::sim::gen
