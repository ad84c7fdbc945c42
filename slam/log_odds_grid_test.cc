#include "slam/log_odds_grid.h"

#include <gtest/gtest.h>

namespace navfeat::slam {
namespace {

LogOddsOptions Opts(bool field) {
  LogOddsOptions o;
  o.resolution_m = 0.1;
  o.with_field = field;
  return o;
}

TEST(LogOddsGridTest, BeamFreesItsPathAndHitsItsEnd) {
  LogOddsGrid g(Opts(false));
  // Sensor in cell (0,0) of the lattice at 0.05 m; beam along +x ending at 0.55 m.
  g.InsertScan({0.05, 0.05}, {{{0.55, 0.05}, true}});
  const Eigen::Vector2d o = g.origin_m();
  auto cell = [&](double x, double y) {
    return Eigen::Vector2i(static_cast<int>(std::floor((x - o.x()) / 0.1)),
                           static_cast<int>(std::floor((y - o.y()) / 0.1)));
  };
  for (double x = 0.05; x < 0.5; x += 0.1) {
    const Eigen::Vector2i c = cell(x, 0.05);
    EXPECT_FLOAT_EQ(g.LogOdds(c.x(), c.y()), -0.4f) << x;
  }
  const Eigen::Vector2i end = cell(0.55, 0.05);
  EXPECT_FLOAT_EQ(g.LogOdds(end.x(), end.y()), 0.85f);
  const Eigen::Vector2i beside = cell(0.25, 0.15);
  EXPECT_FALSE(g.Observed(beside.x(), beside.y()));
  const common::map::OccupancyGrid m = g.ToOccupancyGrid(0.65, 0.35);
  EXPECT_EQ(m.at(end.x(), end.y()), common::map::kOccupied);
  // One miss (p = 0.4) is not yet free at free_prob 0.35: the map needs two sightings.
  const Eigen::Vector2i first = cell(0.15, 0.05);
  EXPECT_EQ(m.at(first.x(), first.y()), common::map::kUnknown);
  g.InsertScan({0.05, 0.05}, {{{0.55, 0.05}, true}});
  EXPECT_EQ(g.ToOccupancyGrid(0.65, 0.35).at(first.x(), first.y()), common::map::kFree);
  EXPECT_FLOAT_EQ(g.LogOdds(end.x(), end.y()), 1.7f);
}

TEST(LogOddsGridTest, NoReturnBeamOnlyFrees) {
  LogOddsGrid g(Opts(false));
  g.InsertScan({0.05, 0.05}, {{{0.35, 0.05}, false}});
  const Eigen::Vector2d o = g.origin_m();
  const int ix = static_cast<int>(std::floor((0.35 - o.x()) / 0.1));
  const int iy = static_cast<int>(std::floor((0.05 - o.y()) / 0.1));
  EXPECT_FLOAT_EQ(g.LogOdds(ix, iy), -0.4f);
}

TEST(LogOddsGridTest, GrowingKeepsCellsAndLattice) {
  LogOddsGrid g(Opts(true));
  g.InsertScan({0.05, 0.05}, {{{0.55, 0.05}, true}});
  const Eigen::Vector2d o1 = g.origin_m();
  const float before = g.LogOdds(static_cast<int>(std::floor((0.55 - o1.x()) / 0.1)),
                                 static_cast<int>(std::floor((0.05 - o1.y()) / 0.1)));
  g.InsertScan({0.05, 0.05}, {{{-20.05, 30.05}, true}});  // far outside: the grid grows
  const Eigen::Vector2d o2 = g.origin_m();
  EXPECT_NEAR(std::remainder(o2.x() - o1.x(), 0.1), 0.0, 1e-9);
  EXPECT_LT(o2.x(), -20.0);
  const float after = g.LogOdds(static_cast<int>(std::floor((0.55 - o2.x()) / 0.1 + 1e-9)),
                                static_cast<int>(std::floor((0.05 - o2.y()) / 0.1 + 1e-9)));
  EXPECT_FLOAT_EQ(before, after);
}

TEST(LogOddsGridTest, FieldPeaksOnAWallAndPyramidPoolsMax) {
  LogOddsOptions o = Opts(true);
  LogOddsGrid g(o);
  // A wall at x = 1.05 from y = -1 to 1 seen from the origin.
  std::vector<Beam> beams;
  for (double y = -1.0; y <= 1.0; y += 0.05) beams.push_back({{1.05, y}, true});
  g.InsertScan({0.0, 0.0}, beams);
  const Eigen::Vector2d org = g.origin_m();
  const Eigen::Vector2d wall = (Eigen::Vector2d(1.05, 0.05) - org) / 0.1;
  const int wx = static_cast<int>(std::floor(wall.x())),
            wy = static_cast<int>(std::floor(wall.y()));
  const float peak = g.FieldAt(Eigen::Vector2d(wx + 0.5, wy + 0.5), nullptr);
  // Occupied p = 0.70 after one hit; the kernel's 1D normalisation keeps a line at p.
  EXPECT_NEAR(peak, 0.70, 0.01);
  Eigen::Vector2f grad;
  g.FieldAt(Eigen::Vector2d(wx - 0.5, wy + 0.5), &grad);
  EXPECT_GT(grad.x(), 0.0f);  // rising towards the wall
  EXPECT_NEAR(grad.y(), 0.0f, 1e-3);
  float m = 0;
  for (int dy = 0; dy < 16; ++dy)
    for (int dx = 0; dx < 16; ++dx)
      m = std::max(m, g.PooledAt(0, (wx & ~15) + dx, (wy & ~15) + dy));
  EXPECT_FLOAT_EQ(g.PooledAt(4, wx, wy), m);
}

// Freezing crops the field to where it is non-zero, block-aligned: smaller, and every
// field and pooled lookup at a metric position returns what it did before.
TEST(LogOddsGridTest, FreezeCropsAndKeepsEveryLookup) {
  LogOddsGrid g(Opts(true));
  // A short wall at x = 1.05 seen from the origin, plus a long no-return beam whose free
  // space (and the growth margin) the crop may drop.
  std::vector<Beam> beams;
  for (double y = -0.5; y <= 0.5; y += 0.05) beams.push_back({{1.05, y}, true});
  beams.push_back({{-12.0, 0.0}, false});
  g.InsertScan({0.0, 0.0}, beams);
  struct Probe {
    Eigen::Vector2d p_m;
    float field;
    float pooled[5];
  };
  std::vector<Probe> probes;
  auto cell = [&](const Eigen::Vector2d& p, int axis) {
    return static_cast<int>(std::floor((p[axis] - g.origin_m()[axis]) / 0.1));
  };
  for (double x = -13.0; x <= 8.0; x += 0.37) {
    for (double y = -8.0; y <= 8.0; y += 0.23) {
      Probe pr{{x, y}, g.FieldAt((Eigen::Vector2d(x, y) - g.origin_m()) / 0.1, nullptr), {}};
      for (int k = 0; k <= 4; ++k) pr.pooled[k] = g.PooledAt(k, cell(pr.p_m, 0), cell(pr.p_m, 1));
      probes.push_back(pr);
    }
  }
  const size_t before = g.MemoryBytes();
  const int width_before = g.width();
  g.FreezeField();
  EXPECT_LT(g.width(), width_before);
  EXPECT_LT(g.MemoryBytes(), before / 4);
  for (const Probe& pr : probes) {
    EXPECT_FLOAT_EQ(g.FieldAt((pr.p_m - g.origin_m()) / 0.1, nullptr), pr.field);
    for (int k = 0; k <= 4; ++k) {
      EXPECT_FLOAT_EQ(g.PooledAt(k, cell(pr.p_m, 0), cell(pr.p_m, 1)), pr.pooled[k]) << k;
    }
  }
}

}  // namespace
}  // namespace navfeat::slam
