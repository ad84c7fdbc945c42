#include "nn/conv_small.h"

#include <gtest/gtest.h>

#include <vector>

#include "nn/conv.h"
#include "nn/conv_kernels.h"
#include "nn/test_random.h"

namespace navfeat::nn::conv_small {
namespace {

struct Case {
  int cin, cout, k, stride, pad, h, w, batch;
};

class ConvSmallTest : public ::testing::TestWithParam<std::tuple<Case, bool>> {};

// Same multiply-adds in the same order as the row-vector kernel (input channel outer,
// tap inner, one accumulator per output), and the same epilogue: the same bytes.
TEST_P(ConvSmallTest, SameBytesAsTheRowKernel) {
  const auto [c, generic] = GetParam();
  conv_kernels::ForceGeneric(generic);
  const conv::ConvGeom g{c.cin, c.cout, c.k, c.stride, c.pad, c.h, c.w};
  const int64_t ny = int64_t{c.batch} * c.cout * g.ho() * g.wo();
  auto x = RandomFloats(int64_t{c.batch} * c.cin * c.h * c.w, 1);
  auto w = RandomFloats(int64_t{c.cout} * c.cin * c.k * c.k, 2);
  auto bias = RandomFloats(c.cout, 3), res = RandomFloats(ny, 4);
  conv::Scratch s;
  Tensor packed, row_packed;
  Pack(g, w.data(), &packed);
  conv::PackForward(g, w.data(), &row_packed, s);
  for (const conv::Epilogue& e :
       {conv::Epilogue{}, conv::Epilogue{bias.data(), res.data(), true}}) {
    // Sentinels past the end: nothing may be written outside the output.
    std::vector<float> y(ny + 64, 7.0f), want(ny + 64, 7.0f);
    conv_small::Forward(g, c.batch, x.data(), packed.data(), e, y.data(), s);
    conv::ForwardPacked(g, c.batch, x.data(), row_packed.data(), e, want.data(), s);
    for (int64_t i = 0; i < ny + 64; ++i) ASSERT_EQ(y[i], want[i]) << i;
  }
  // And the plain six-loop reference, within float rounding.
  std::vector<float> ref(ny), y(ny);
  conv::ForwardReference(g, c.batch, x.data(), w.data(), nullptr, ref.data());
  conv_small::Forward(g, c.batch, x.data(), packed.data(), {}, y.data(), s);
  for (int64_t i = 0; i < ny; ++i) ASSERT_NEAR(y[i], ref[i], 1e-4f) << i;
  conv_kernels::ForceGeneric(false);
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, ConvSmallTest,
    ::testing::Combine(::testing::Values(Case{1, 1, 1, 1, 0, 1, 1, 1},        // one pixel
                                         Case{3, 5, 3, 1, 1, 7, 9, 2},        // odd sizes
                                         Case{16, 16, 3, 1, 1, 5, 5, 1},      // 25 px: tail
                                         Case{64, 128, 3, 2, 1, 20, 20, 2},   // stride 2
                                         Case{128, 128, 1, 2, 0, 10, 10, 1},  // 1x1 shortcut
                                         Case{128, 6, 4, 1, 0, 8, 8, 1},      // paper's head
                                         Case{9, 40, 3, 1, 1, 10, 10, 3}),    // 40 channels
                       ::testing::Bool()));

// Hand-made: a 3x3 ones kernel on a 3x3 image of ones (pad 1), two output channels, the
// second with weights 2: corners 4, edges 6, centre 9 (and twice that), plus bias 1.
TEST(ConvSmallHandMade, OnesKernel) {
  const conv::ConvGeom g{1, 2, 3, 1, 1, 3, 3};
  std::vector<float> x(9 + 64, 1.0f), w(18 + 64, 1.0f), y(18 + 64, 0.0f), bias{1.0f, 1.0f};
  for (int i = 9; i < 18; ++i) w[i] = 2.0f;
  Tensor packed;
  Pack(g, w.data(), &packed);
  EXPECT_EQ(packed.shape(), (Shape{1, 9, 1, 16}));
  for (int j = 0; j < 9; ++j) {
    EXPECT_EQ(packed[j * 16], 1.0f);
    EXPECT_EQ(packed[j * 16 + 1], 2.0f);
    EXPECT_EQ(packed[j * 16 + 2], 0.0f);  // padded channels
  }
  conv::Scratch s;
  conv_small::Forward(g, 1, x.data(), packed.data(), {bias.data(), nullptr, false}, y.data(), s);
  const float want[9] = {4, 6, 4, 6, 9, 6, 4, 6, 4};
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(y[i], want[i] + 1) << i;
    EXPECT_EQ(y[9 + i], 2 * want[i] + 1) << i;
  }
}

}  // namespace
}  // namespace navfeat::nn::conv_small
