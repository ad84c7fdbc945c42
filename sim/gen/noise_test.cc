#include "sim/gen/noise.h"

#include <gtest/gtest.h>

namespace navfeat::sim::gen {
namespace {

// A 10 x 8 m room (0.05 m cells) with 0.2 m walls, unknown outside.
common::map::OccupancyGrid Room() {
  common::map::OccupancyGrid g(240, 200, common::map::MapInfo{}, common::map::kUnknown);
  for (int iy = 20; iy < 180; ++iy) {
    for (int ix = 20; ix < 220; ++ix) {
      const bool wall = ix < 24 || ix >= 216 || iy < 24 || iy >= 176;
      g.at(ix, iy) = wall ? common::map::kOccupied : common::map::kFree;
    }
  }
  return g;
}

TEST(AddImperfectionsTest, LevelZeroChangesNothing) {
  common::map::OccupancyGrid g = Room();
  common::Rng rng(1);
  AddImperfections(0.0, {}, 1.0, &g, rng);
  EXPECT_TRUE(g == Room());
}

TEST(AddImperfectionsTest, RoughensButSparesProtectedPointsAndIsDeterministic) {
  const std::vector<Vec2> protect = {Vec2(1.1, 5.0), Vec2(6.0, 1.1)};  // on two walls
  common::map::OccupancyGrid a = Room(), b = Room();
  common::Rng ra(5), rb(5);
  AddImperfections(1.0, protect, 1.0, &a, ra);
  AddImperfections(1.0, protect, 1.0, &b, rb);
  EXPECT_TRUE(a == b);
  const common::map::OccupancyGrid clean = Room();
  int changed = 0;
  for (int iy = 0; iy < a.height(); ++iy) {
    for (int ix = 0; ix < a.width(); ++ix) {
      if (a.at(ix, iy) == clean.at(ix, iy)) continue;
      ++changed;
      for (const Vec2& p : protect) {
        EXPECT_GT((a.CellCenterWorld(ix, iy) - p).norm(), 0.95) << ix << "," << iy;
      }
    }
  }
  EXPECT_GT(changed, 100);
}

}  // namespace
}  // namespace navfeat::sim::gen
