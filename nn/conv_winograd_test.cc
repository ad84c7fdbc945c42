#include "nn/conv_winograd.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/random.h"
#include "nn/conv_kernels.h"
#include "nn/test_random.h"

namespace navfeat::nn::conv_winograd {
namespace {

std::vector<float> Random(int64_t n, uint64_t seed) { return RandomFloats(n, seed); }

// Double-precision direct convolution and, per output, sum |w| |x| (the error scale).
void Reference(const conv::ConvGeom& g, int batch, const float* x, const float* w,
               std::vector<double>& y, std::vector<double>& scale) {
  const int h = g.h, wd = g.w;
  y.assign(int64_t{batch} * g.cout * h * wd, 0.0);
  scale.assign(y.size(), 0.0);
  for (int n = 0; n < batch; ++n)
    for (int co = 0; co < g.cout; ++co)
      for (int oy = 0; oy < h; ++oy)
        for (int ox = 0; ox < wd; ++ox) {
          const int64_t o = ((int64_t{n} * g.cout + co) * h + oy) * wd + ox;
          for (int ci = 0; ci < g.cin; ++ci)
            for (int ky = 0; ky < 3; ++ky)
              for (int kx = 0; kx < 3; ++kx) {
                const int iy = oy + ky - 1, ix = ox + kx - 1;
                if (iy < 0 || iy >= h || ix < 0 || ix >= wd) continue;
                const double a = w[((int64_t{co} * g.cin + ci) * 3 + ky) * 3 + kx];
                const double b = x[((int64_t{n} * g.cin + ci) * h + iy) * wd + ix];
                y[o] += a * b;
                scale[o] += std::fabs(a * b);
              }
        }
}

struct Case {
  int cin, cout, h, w, batch;
};

class WinogradTest : public ::testing::TestWithParam<std::tuple<Case, bool>> {};

TEST_P(WinogradTest, MatchesDirectWithinStatedError) {
  const auto [c, generic] = GetParam();
  conv_kernels::ForceGeneric(generic);
  const conv::ConvGeom g{c.cin, c.cout, 3, 1, 1, c.h, c.w};
  const int64_t ny = int64_t{c.batch} * c.cout * c.h * c.w;
  auto x = Random(int64_t{c.batch} * c.cin * c.h * c.w, 1);
  auto w = Random(int64_t{c.cout} * c.cin * 9, 2);
  auto bias = Random(c.cout, 3), res = Random(ny, 4);
  std::vector<double> ref, scale;
  Reference(g, c.batch, x.data(), w.data(), ref, scale);
  Tensor packed;
  Pack(g, w.data(), &packed);
  conv::Scratch s;
  // Sentinels past the end: nothing may be written outside the output.
  std::vector<float> y(ny + 64, 7.0f);
  conv_winograd::Forward(g, c.batch, x.data(), packed.data(), {}, y.data(), s);
  double worst = 0;  // error / (sum |w x| + 1e-1), the measured relative error
  for (int64_t i = 0; i < ny; ++i) {
    const double err = std::fabs(y[i] - ref[i]);
    ASSERT_LE(err, 1e-5 * scale[i] + 1e-6) << i;
    worst = std::max(worst, err / (scale[i] + 1e-1));
  }
  for (int i = 0; i < 64; ++i) ASSERT_EQ(y[ny + i], 7.0f);
  std::printf("cin %d cout %d %dx%d batch %d %s: max |err| / sum|wx| = %.2e\n", c.cin, c.cout, c.h,
              c.w, c.batch, generic ? "generic" : conv_kernels::PathName(), worst);
  // Fused epilogue: bias, residual, ReLU, element by element on the plain result.
  std::vector<float> plain(y.begin(), y.end());
  conv_winograd::Forward(g, c.batch, x.data(), packed.data(), {bias.data(), res.data(), true},
                         y.data(), s);
  for (int64_t i = 0; i < ny; ++i) {
    const int co = static_cast<int>(i / (int64_t{c.h} * c.w) % c.cout);
    ASSERT_EQ(y[i], std::max(0.0f, plain[i] + bias[co] + res[i])) << i;
  }
  conv_kernels::ForceGeneric(false);
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, WinogradTest,
    ::testing::Combine(::testing::Values(Case{1, 1, 1, 1, 1},      // one pixel, one tile
                                         Case{3, 5, 7, 9, 2},      // odd sizes: partial tiles
                                         Case{16, 16, 10, 10, 1},  // even, one channel block
                                         Case{9, 17, 12, 37, 2},   // 3 cout blocks, wide rows
                                         Case{20, 8, 31, 31, 1},   // several bands
                                         Case{130, 130, 8, 8, 1},  // channel groups, tails
                                         Case{4, 6, 3, 40, 3}),    // rows with tail vectors
                       ::testing::Bool()));

// Hand-made: ones kernel on a 3x3 image of ones (pad 1) -> corners 4, edges 6, centre 9,
// exact (the transforms of integers by 0, +-1, +-0.5 are exact in float).
TEST(WinogradHandMade, OnesKernel) {
  const conv::ConvGeom g{1, 1, 3, 1, 1, 3, 3};
  std::vector<float> x(9 + 64, 1.0f), w(9, 1.0f), y(9 + 64, 0.0f);
  Tensor packed;
  Pack(g, w.data(), &packed);
  EXPECT_EQ(packed.shape(), (Shape{16, 1, 1, 8}));
  // U = G g G^T of the ones kernel: rows / columns (1, 1.5, 0.5, 1) outer product.
  const float u1[4] = {1.0f, 1.5f, 0.5f, 1.0f};
  for (int f = 0; f < 16; ++f) {
    EXPECT_EQ(packed[f * 8], u1[f / 4] * u1[f % 4]) << f;
    for (int m = 1; m < 8; ++m) EXPECT_EQ(packed[f * 8 + m], 0.0f);  // padded channels
  }
  conv::Scratch s;
  conv_winograd::Forward(g, 1, x.data(), packed.data(), {}, y.data(), s);
  const float want[9] = {4, 6, 4, 6, 9, 6, 4, 6, 4};
  for (int i = 0; i < 9; ++i) EXPECT_EQ(y[i], want[i]) << i;
}

// A single tile through the row passes: input transform of a 4x4 patch 0..15 (row
// major) gives B^T d B by hand, and the output pass of the products gives A^T M A.
TEST(WinogradHandMade, RowPassesOfOneTile) {
  for (bool generic : {true, false}) {
    if (!generic && conv_kernels::ActivePath() == conv_kernels::Path::kGeneric) continue;
    std::vector<float> e(4 * 24, 0.0f), o(4 * 24, 0.0f), v(16 * 16, -1.0f);
    InputRowArgs in;
    for (int i = 0; i < 4; ++i) {
      in.e[i] = e.data() + 24 * i;
      in.o[i] = o.data() + 24 * i;
      e[24 * i] = 4 * i;          // d[i][0]
      o[24 * i] = 4 * i + 1;      // d[i][1]
      e[24 * i + 1] = 4 * i + 2;  // d[i][2]
      o[24 * i + 1] = 4 * i + 3;  // d[i][3]
    }
    in.tw = 1;
    in.v = v.data();
    in.fstride = 16;
    (generic ? InputRowGeneric : InputRowAvx2)(in);
    // d = [[0..3],[4..7],[8..11],[12..15]]: B^T d B, worked by hand.
    const float want[16] = {0, -16, 0, 0, -4, 30, 2, -4, 0, 8, 0, 0, 0, -16, 0, 0};
    for (int f = 0; f < 16; ++f) EXPECT_EQ(v[f * 16], want[f]) << f << (generic ? " generic" : "");
    // Output pass of M = 1..16 with bias 0.5 and ReLU: A^T M A = [[54, -27], [-54, 21]] + 0.5.
    std::vector<float> m(16 * 16, 0.0f), out(2 * 24, 9.0f);
    for (int f = 0; f < 16; ++f) m[f * 16] = f + 1;
    OutputRowArgs oa{m.data(), 16, 1, 2, 0.5f, nullptr, nullptr, out.data(), out.data() + 24, true};
    (generic ? OutputRowGeneric : OutputRowAvx2)(oa);
    EXPECT_EQ(out[0], 54.5f);
    EXPECT_EQ(out[1], 0.0f);
    EXPECT_EQ(out[24], 0.0f);
    EXPECT_EQ(out[25], 21.5f);
    EXPECT_EQ(out[2], 9.0f);  // past the width: untouched
  }
}

// Even / odd split of a padded row: x = 1..w -> e = 0, 2, 4, ..., o = 1, 3, 5, ..., zeros
// after; both versions, every width from 1 to 40 (vector body and scalar tail).
TEST(WinogradHandMade, Deinterleave) {
  for (int w = 1; w <= 40; ++w) {
    std::vector<float> x(w);
    for (int i = 0; i < w; ++i) x[i] = i + 1.0f;
    const int rowlen = 32;
    for (bool generic : {true, false}) {
      if (!generic && conv_kernels::ActivePath() == conv_kernels::Path::kGeneric) continue;
      std::vector<float> e(rowlen, -1.0f), o(rowlen, -1.0f);
      (generic ? DeinterleaveGeneric : DeinterleaveAvx2)(x.data(), w, rowlen, e.data(), o.data());
      for (int k = 0; k < rowlen; ++k) {
        // xpad column c holds input column c - 1, i.e. the value c (1-based), or 0.
        const float ev = 2 * k >= 1 && 2 * k <= w ? 2.0f * k : 0.0f;
        const float ov = 2 * k + 1 <= w ? 2.0f * k + 1 : 0.0f;
        ASSERT_EQ(e[k], ev) << "w " << w << " k " << k << (generic ? " generic" : "");
        ASSERT_EQ(o[k], ov) << "w " << w << " k " << k << (generic ? " generic" : "");
      }
      (generic ? DeinterleaveGeneric : DeinterleaveAvx2)(nullptr, w, rowlen, e.data(), o.data());
      for (int k = 0; k < rowlen; ++k) ASSERT_EQ(e[k] + o[k], 0.0f);
    }
  }
}

TEST(WinogradHandMade, WhichLayers) {
  EXPECT_TRUE(Worthwhile({16, 16, 3, 1, 1, 122, 122}));
  EXPECT_TRUE(Worthwhile({128, 128, 3, 1, 1, 16, 16}));
  EXPECT_FALSE(Worthwhile({128, 128, 3, 1, 1, 8, 8}));  // measured slower than direct
  EXPECT_TRUE(Applies({128, 128, 3, 1, 1, 8, 8}));
  EXPECT_FALSE(Applies({16, 32, 3, 2, 1, 122, 122}));  // stride 2
  EXPECT_FALSE(Applies({16, 32, 1, 1, 0, 122, 122}));  // 1x1
}

}  // namespace
}  // namespace navfeat::nn::conv_winograd
