#include "train/row_bands.h"

#include <gtest/gtest.h>

namespace navfeat::train::row_bands {
namespace {

void ExpectBand(const Band& b, int first, int rows, int lo, int hi) {
  EXPECT_EQ(b.first, first);
  EXPECT_EQ(b.rows, rows);
  EXPECT_EQ(b.lo, lo);
  EXPECT_EQ(b.hi, hi);
}

// The blocks of the network's branch: 3x3 stride 2, 3x3, shortcut 1x1 stride 2.
Block Downsampling() { return Block{{{3, 2, 1}, {3, 1, 1}}, {{1, 2, 0}}}; }

TEST(RowBands, ThreeByThreeStrideOne) {
  // Rows [0, 5) of 10: row 4 reads row 5, which the band does not have.
  ExpectBand(After(Conv{3, 1, 1}, 10, Band{0, 5, 0, 5}), 0, 5, 0, 4);
  // Rows [5, 10): row 5 reads row 4; row 9 reads the image's own padding.
  ExpectBand(After(Conv{3, 1, 1}, 10, Band{5, 5, 5, 10}), 5, 5, 6, 10);
  // Already inexact rows spread by one more row on each side.
  ExpectBand(After(Conv{3, 1, 1}, 10, Band{5, 5, 6, 10}), 5, 5, 7, 10);
}

TEST(RowBands, StrideTwo) {
  // Rows [4, 10) of 10 -> output rows [2, 5); row 2 reads input rows 3..5.
  ExpectBand(After(Conv{3, 2, 1}, 10, Band{4, 6, 4, 10}), 2, 3, 3, 5);
  // Rows [0, 6) -> output rows 0..2; row 2 reads rows 3..5: exact.
  ExpectBand(After(Conv{3, 2, 1}, 10, Band{0, 6, 0, 6}), 0, 3, 0, 3);
  // A 1x1 stride-2 shortcut reads row 2i only.
  ExpectBand(After(Conv{1, 2, 0}, 10, Band{4, 6, 5, 10}), 2, 3, 3, 5);
}

TEST(RowBands, BlockIsExactWhereBothPathsAre) {
  int rows = 0;
  // Main path: [37, 80) then [38, 80); shortcut: [36, 80).
  ExpectBand(After(Downsampling(), 160, Band{72, 88, 72, 160}, &rows), 36, 44, 38, 80);
  EXPECT_EQ(rows, 80);
  // Identity shortcut: the main path decides.
  const Block identity{{{3, 1, 1}, {3, 1, 1}}, {}};
  ExpectBand(After(identity, 20, Band{0, 12, 0, 12}, &rows), 0, 12, 0, 10);
  EXPECT_EQ(rows, 20);
}

// The shipped network's first two blocks on 160 rows, cuts on multiples of 8: the bottom
// band from row 72 is exact from row 21 of the 40-row output; the top band needs 90 rows
// to reach it (82 for a cut at 64 would leave 96 for the bottom band).
TEST(RowBands, ChoosesTheBalancedSplit) {
  const std::vector<Block> blocks{Downsampling(), Downsampling()};
  ExpectBand(Through(blocks, 160, 72, 88), 18, 22, 21, 40);
  ExpectBand(Through(blocks, 160, 0, 90), 0, 23, 0, 21);
  ExpectBand(Through(blocks, 160, 0, 89), 0, 23, 0, 20);
  const std::optional<Split> s = ChooseSplit(blocks, 160, 8);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->top_rows, 90);
  EXPECT_EQ(s->bottom_first, 72);
  EXPECT_EQ(s->cut, 21);
}

TEST(RowBands, NoSplitOfATinyImage) {
  const std::vector<Block> blocks{Downsampling(), Downsampling(), Downsampling()};
  EXPECT_FALSE(ChooseSplit(blocks, 16, 16).has_value());
}

}  // namespace
}  // namespace navfeat::train::row_bands
