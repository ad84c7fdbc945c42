#include "sim/slam/log_odds_grid.h"

#include <gtest/gtest.h>

namespace navfeat::sim::slam {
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
  const map::OccupancyGrid m = g.ToOccupancyGrid(0.65, 0.35);
  EXPECT_EQ(m.at(end.x(), end.y()), map::kOccupied);
  // One miss (p = 0.4) is not yet free at free_prob 0.35: the map needs two sightings.
  const Eigen::Vector2i first = cell(0.15, 0.05);
  EXPECT_EQ(m.at(first.x(), first.y()), map::kUnknown);
  g.InsertScan({0.05, 0.05}, {{{0.55, 0.05}, true}});
  EXPECT_EQ(g.ToOccupancyGrid(0.65, 0.35).at(first.x(), first.y()), map::kFree);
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

}  // namespace
}  // namespace navfeat::sim::slam
