#include "nn/conv_layout.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

namespace navfeat::nn::conv {
namespace {

// 3x3 input 1..9, stride 2, pad 1: the padded 5x5 input split into its four phases.
TEST(ConvLayout, StrideTwoPhases) {
  const ConvGeom g{1, 1, 3, 2, 1, 3, 3};
  const Layout l = MakeLayout(g);
  EXPECT_EQ(l.np, 2);
  EXPECT_EQ(l.qh, 3);
  EXPECT_EQ(l.qw, 3);
  EXPECT_EQ(l.plane, 9 + 16);
  EXPECT_EQ(l.cstride, 4 * 25);
  EXPECT_FALSE(l.direct);
  std::vector<float> x = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  Scratch s;
  s.q.Resize({1, 1, 1, 100});
  s.q.Fill(-1.0f);  // stale data of another layer must be overwritten
  const float* q = PrepareInput(g, l, 1, x.data(), s);
  const float want[4][9] = {{0, 0, 0, 0, 5, 0, 0, 0, 0},   // rows 0,2,4 x columns 0,2,4
                            {0, 0, 0, 4, 6, 0, 0, 0, 0},   // columns 1,3,5
                            {0, 2, 0, 0, 8, 0, 0, 0, 0},   // rows 1,3,5
                            {1, 3, 0, 7, 9, 0, 0, 0, 0}};  // rows 1,3,5 x columns 1,3,5
  for (int ph = 0; ph < 4; ++ph) {
    for (int i = 0; i < 9; ++i) EXPECT_EQ(q[ph * 25 + i], want[ph][i]) << ph << " " << i;
    for (int i = 9; i < 25; ++i) EXPECT_EQ(q[ph * 25 + i], 0.0f) << "plane padding " << ph;
  }
  // Output pixel (0,0): tap (1,1) reads Xpad[1][1] = 1, tap (2,2) Xpad[2][2] = 5.
  EXPECT_EQ(q[TapOffset(l, 1, 1)], 1.0f);
  EXPECT_EQ(q[TapOffset(l, 2, 2)], 5.0f);
  EXPECT_EQ(q[TapOffset(l, 0, 1)], 0.0f);
}

TEST(ConvLayout, DirectNeedsNoCopy) {
  const ConvGeom g{1, 1, 3, 1, 0, 4, 4};
  const Layout l = MakeLayout(g);
  EXPECT_TRUE(l.direct);
  std::vector<float> x(16, 1.0f);
  Scratch s;
  EXPECT_EQ(PrepareInput(g, l, 1, x.data(), s), x.data());
  EXPECT_EQ(TapOffset(l, 2, 1), 2 * 4 + 1);
}

TEST(ConvLayout, BlocksOfWideAndNarrowRows) {
  conv_kernels::ForceGeneric(true);  // 16-float vectors
  std::vector<Block> b;
  BuildBlocks(2, 40, 40, 42, b);  // 3 vectors a row: 16 + 16 + 8 lanes
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[1].nv, 3);
  EXPECT_EQ(b[1].lanes[0], 16);
  EXPECT_EQ(b[1].lanes[2], 8);
  EXPECT_EQ(b[1].out_off, 40);
  EXPECT_EQ(b[1].src_off, 42);
  EXPECT_EQ(b[1].src_vstride, 16);
  BuildBlocks(7, 5, 5, 9, b);  // rows of 5: one row per vector, 3 + 3 + 1 rows
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[2].nv, 1);
  EXPECT_EQ(b[2].lanes[0], 5);
  EXPECT_EQ(b[2].out_off, 30);
  EXPECT_EQ(b[2].src_off, 54);
  EXPECT_EQ(b[2].out_vstride, 5);
  EXPECT_EQ(b[2].src_vstride, 9);
  conv_kernels::ForceGeneric(false);
}

TEST(ConvLayout, RangesGiveEachThreadWork) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  EXPECT_EQ(Ranges(1, 100), 16);  // batch 1: cut the sample's blocks in 16
  EXPECT_EQ(Ranges(1, 5), 5);     // never more pieces than blocks
  EXPECT_EQ(Ranges(60, 100), 1);  // the batch alone gives enough items
  omp_set_num_threads(saved);
}

}  // namespace
}  // namespace navfeat::nn::conv
