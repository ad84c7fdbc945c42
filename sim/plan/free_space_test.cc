#include "sim/plan/free_space.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "sim/plan/test_util.h"

namespace navfeat::sim::plan {
namespace {

TEST(FreeSpaceTest, ClearanceIsDistanceToNearestObstacleEdge) {
  // 5 x 5 free cells: the grid's edge is the obstacle.
  const auto grid = AsciiGrid({".....", ".....", ".....", ".....", "....."}, 0.5);
  const auto c = ClearanceM(grid);
  EXPECT_FLOAT_EQ(c[0], 0.25);          // corner cell: half a cell from the edge
  EXPECT_FLOAT_EQ(c[2 * 5 + 2], 1.25);  // centre: 2.5 cells
  EXPECT_FLOAT_EQ(c[1 * 5 + 2], 0.75);  // (2, 1): 1.5 cells to the bottom edge
}

TEST(FreeSpaceTest, ObstaclesAndUnknownHaveZeroClearanceAndBlock) {
  const auto grid = AsciiGrid({".....", ".....", "..#..", ".....", "....?"}, 1.0);
  const auto c = ClearanceM(grid);
  EXPECT_FLOAT_EQ(c[2 * 5 + 2], 0.0f);
  EXPECT_FLOAT_EQ(c[0 * 5 + 4], 0.0f);                    // unknown
  EXPECT_FLOAT_EQ(c[3 * 5 + 2], 0.5f);                    // next to the wall
  EXPECT_FLOAT_EQ(c[1 * 5 + 3], std::sqrt(2.0f) - 0.5f);  // diagonal to the wall and to '?'
}

TEST(FreeSpaceTest, TraversableKeepsCellsWithEnoughClearance) {
  const auto grid = AsciiGrid({".....", ".....", ".....", ".....", "....."}, 1.0);
  EXPECT_EQ(Traversable(grid, 0.5).Count(), 25);
  EXPECT_EQ(Traversable(grid, 1.5).Count(), 9);
  const CellMask centre = Traversable(grid, 2.5);
  EXPECT_EQ(centre.Count(), 1);
  EXPECT_TRUE(centre.at(2, 2));
  EXPECT_FALSE(centre.at(-1, 2));  // outside reads false
}

TEST(FreeSpaceTest, NoFreeSpaceIsAnError) {
  const auto walls = AsciiGrid({"###", "#?#", "###"});
  EXPECT_THROW(Traversable(walls, 0.1), common::Error);
  const auto narrow = AsciiGrid({"###", "#.#", "###"});
  try {
    Traversable(narrow, 1.0);
    FAIL() << "expected an error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("footprint radius"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace navfeat::sim::plan
