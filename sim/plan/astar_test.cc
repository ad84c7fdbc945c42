#include "sim/plan/astar.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/plan/test_util.h"

namespace navfeat::sim::plan {
namespace {

CellMask FreeCells(const common::map::OccupancyGrid& grid) {
  CellMask m(grid.width(), grid.height());
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < grid.width(); ++ix) m.set(ix, iy, grid.IsFree(ix, iy));
  }
  return m;
}

TEST(AStarTest, SolvesAKnownMaze) {
  // S at (1, 3), G at (1, 1): along the top, down the right side, back along the bottom.
  const auto grid = AsciiGrid({"#########", "#.......#", "#######.#", "#.......#", "#########"});
  const auto path = AStar(FreeCells(grid), {1, 3}, {1, 1});
  ASSERT_TRUE(path.has_value());
  EXPECT_DOUBLE_EQ(path->cost, 14.0);
  ASSERT_EQ(path->cells.size(), 15u);
  EXPECT_EQ(path->cells.front(), Eigen::Vector2i(1, 3));
  EXPECT_EQ(path->cells[6], Eigen::Vector2i(7, 3));
  EXPECT_EQ(path->cells[8], Eigen::Vector2i(7, 1));
  EXPECT_EQ(path->cells.back(), Eigen::Vector2i(1, 1));
}

TEST(AStarTest, UsesDiagonalsInOpenSpace) {
  const auto grid = AsciiGrid({".....", ".....", ".....", ".....", "....."});
  const auto path = AStar(FreeCells(grid), {0, 0}, {4, 2});
  ASSERT_TRUE(path.has_value());
  EXPECT_NEAR(path->cost, 2.0 + 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(path->cells.size(), 5u);
}

TEST(AStarTest, DoesNotCutCorners) {
  const auto grid = AsciiGrid({".#", "#."});
  EXPECT_FALSE(AStar(FreeCells(grid), {0, 1}, {1, 0}).has_value());
}

TEST(AStarTest, UnreachableOrBlockedEndsGiveNothing) {
  const auto grid = AsciiGrid({"..#..", "..#..", "..#.."});
  const CellMask free = FreeCells(grid);
  EXPECT_FALSE(AStar(free, {0, 0}, {4, 0}).has_value());
  EXPECT_FALSE(AStar(free, {2, 0}, {0, 0}).has_value());  // start in the wall
  EXPECT_FALSE(AStar(free, {0, 0}, {9, 9}).has_value());  // goal outside
  const auto same = AStar(free, {1, 1}, {1, 1});
  ASSERT_TRUE(same.has_value());
  EXPECT_EQ(same->cells.size(), 1u);
  EXPECT_EQ(same->cost, 0.0);
}

TEST(AStarTest, WallPenaltyKeepsToTheMiddle) {
  // A 5-cell-wide corridor; from the left end of row 1 to the right end of row 1.
  const auto grid =
      AsciiGrid({"###############", "#.............#", "#.............#", "#.............#",
                 "#.............#", "#.............#", "###############"});
  const std::vector<float> clearance = ClearanceM(grid);
  AStarOptions options;
  options.clearance_m = &clearance;
  options.wall_penalty = 10.0;
  options.comfort_clearance_m = 2.5;
  const auto plain = AStar(FreeCells(grid), {1, 2}, {13, 2});
  const auto centred = AStar(FreeCells(grid), {1, 2}, {13, 2}, options);
  ASSERT_TRUE(plain && centred);
  int plain_mid = 0, centred_mid = 0;
  for (const auto& c : plain->cells) plain_mid += c.y() == 3;
  for (const auto& c : centred->cells) centred_mid += c.y() == 3;
  EXPECT_EQ(plain_mid, 0);  // the straight row is shortest
  EXPECT_GT(centred_mid, 5);
}

}  // namespace
}  // namespace navfeat::sim::plan
