#include "nn/conv.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/random.h"
#include "nn/conv_kernels.h"
#include "nn/test_random.h"

namespace navfeat::nn::conv {
namespace {

std::vector<float> Random(int64_t n, uint64_t seed) { return RandomFloats(n, seed); }

// Brute-force gradients of L = sum(dy * conv(x, w)).
void ReferenceGrads(const ConvGeom& g, int batch, const float* x, const float* w, const float* dy,
                    std::vector<double>& dx, std::vector<double>& dw) {
  const int ho = g.ho(), wo = g.wo();
  dx.assign(int64_t{batch} * g.cin * g.h * g.w, 0.0);
  dw.assign(int64_t{g.cout} * g.cin * g.k * g.k, 0.0);
  for (int n = 0; n < batch; ++n)
    for (int co = 0; co < g.cout; ++co)
      for (int oy = 0; oy < ho; ++oy)
        for (int ox = 0; ox < wo; ++ox) {
          const double d = dy[((int64_t{n} * g.cout + co) * ho + oy) * wo + ox];
          for (int ci = 0; ci < g.cin; ++ci)
            for (int ky = 0; ky < g.k; ++ky)
              for (int kx = 0; kx < g.k; ++kx) {
                const int iy = oy * g.stride + ky - g.pad, ix = ox * g.stride + kx - g.pad;
                if (iy < 0 || iy >= g.h || ix < 0 || ix >= g.w) continue;
                const int64_t xi = ((int64_t{n} * g.cin + ci) * g.h + iy) * g.w + ix;
                const int64_t wi = ((int64_t{co} * g.cin + ci) * g.k + ky) * g.k + kx;
                dx[xi] += d * w[wi];
                dw[wi] += d * x[xi];
              }
        }
}

struct Case {
  int cin, cout, k, stride, pad, h, w, batch;
};

class ConvTest : public ::testing::TestWithParam<std::tuple<Case, bool>> {};

TEST_P(ConvTest, MatchesBruteForce) {
  const auto [c, generic] = GetParam();
  conv_kernels::ForceGeneric(generic);
  ConvGeom g{c.cin, c.cout, c.k, c.stride, c.pad, c.h, c.w};
  const int64_t nx = int64_t{c.batch} * c.cin * c.h * c.w;
  const int64_t ny = int64_t{c.batch} * c.cout * g.ho() * g.wo();
  const int64_t nw = int64_t{c.cout} * c.cin * c.k * c.k;
  auto x = Random(nx, 1), w = Random(nw, 2), dy = Random(ny, 3), bias = Random(c.cout, 4),
       res = Random(ny, 5);
  Scratch s;
  std::vector<float> y(ny + 64), yref(ny + 64);
  Forward(g, c.batch, x.data(), w.data(), Epilogue{}, y.data(), s);
  ForwardReference(g, c.batch, x.data(), w.data(), nullptr, yref.data());
  double max_err = 0;
  for (int64_t i = 0; i < ny; ++i) max_err = std::max(max_err, double{std::fabs(y[i] - yref[i])});
  EXPECT_LT(max_err, 1e-4) << "forward";
  // Epilogue: bias, residual, relu.
  Forward(g, c.batch, x.data(), w.data(), Epilogue{bias.data(), res.data(), true}, y.data(), s);
  for (int64_t i = 0; i < ny; ++i) {
    const int co = static_cast<int>(i / (int64_t{g.ho()} * g.wo()) % c.cout);
    const float want = std::max(0.0f, yref[i] + bias[co] + res[i]);
    ASSERT_NEAR(y[i], want, 1e-4) << i;
  }
  std::vector<double> dxr, dwr;
  ReferenceGrads(g, c.batch, x.data(), w.data(), dy.data(), dxr, dwr);
  std::vector<float> dx(nx + 64, 0.5f), dw(nw + 64, 0.25f), db(c.cout, 0.0f);
  BackwardData(g, c.batch, dy.data(), w.data(), dx.data(), /*accumulate=*/true, s);
  BackwardWeights(g, c.batch, x.data(), dy.data(), dw.data(), db.data(), s);
  double ex = 0, ew = 0;
  for (int64_t i = 0; i < nx; ++i) ex = std::max(ex, std::fabs(dx[i] - 0.5 - dxr[i]));
  for (int64_t i = 0; i < nw; ++i) ew = std::max(ew, std::fabs(dw[i] - 0.25 - dwr[i]));
  EXPECT_LT(ex, 1e-4) << "dx";
  EXPECT_LT(ew, 1e-3) << "dw";
  for (int co = 0; co < c.cout; ++co) {
    double sum = 0;
    for (int n = 0; n < c.batch; ++n)
      for (int64_t i = 0; i < int64_t{g.ho()} * g.wo(); ++i)
        sum += dy[(int64_t{n} * c.cout + co) * g.ho() * g.wo() + i];
    EXPECT_NEAR(db[co], sum, 1e-4);
  }
  // Overwrite mode of the input gradient.
  BackwardData(g, c.batch, dy.data(), w.data(), dx.data(), /*accumulate=*/false, s);
  for (int64_t i = 0; i < nx; ++i) ASSERT_NEAR(dx[i], dxr[i], 1e-4);
  conv_kernels::ForceGeneric(false);
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, ConvTest,
    ::testing::Combine(::testing::Values(Case{1, 3, 3, 2, 1, 9, 11, 2},  // first conv, odd size
                                         Case{3, 9, 3, 1, 1, 7, 37, 2},  // wide rows, 2 cout blocks
                                         Case{10, 4, 3, 2, 1, 13, 40, 1},
                                         Case{5, 6, 1, 2, 0, 9, 9, 3},     // 1x1 shortcut
                                         Case{4, 6, 4, 1, 0, 8, 8, 2},     // final 4x4 valid
                                         Case{9, 17, 3, 1, 1, 5, 5, 9},    // > 8 groups
                                         Case{3, 5, 3, 2, 1, 16, 16, 2},   // even size, stride 2
                                         Case{2, 3, 3, 2, 1, 31, 18, 1},   // odd rows, 2 vectors
                                         Case{4, 9, 1, 2, 0, 16, 17, 2},   // 1x1, even / odd
                                         Case{3, 4, 3, 1, 1, 8, 8, 2},     // one row per vector
                                         Case{5, 9, 3, 1, 1, 13, 12, 2},   // Winograd forward
                                         Case{2, 3, 5, 3, 2, 11, 14, 1}),  // stride 3, 5x5
                       ::testing::Bool()));

// A kernel with a hand-computed result: 1 channel, 3x3 input of ones, 3x3 kernel of ones,
// pad 1 -> corner 4, edge 6, centre 9.
TEST(ConvHandMade, OnesKernel) {
  ConvGeom g{1, 1, 3, 1, 1, 3, 3};
  std::vector<float> x(9 + 64, 1.0f), w(9 + 64, 1.0f), y(9 + 64, 0.0f);
  Scratch s;
  Forward(g, 1, x.data(), w.data(), Epilogue{}, y.data(), s);
  const float want[9] = {4, 6, 4, 6, 9, 6, 4, 6, 4};
  for (int i = 0; i < 9; ++i) EXPECT_EQ(y[i], want[i]) << i;
}

// A block's first convolution and its 1x1 shortcut in one pass: the same bytes as the two
// convolutions one after the other, on the row and the small-plane kernels, with and
// without an epilogue, at 1 and 2 threads; nothing written past either output.
TEST(ConvShortcut, OnePassSameBytesAsTwo) {
  const int saved_threads = omp_get_max_threads();
  struct Case {
    int cin, cout, h, w, batch;
    ForwardKernel kernel;
  };
  for (const Case& c :
       {Case{1, 16, 16, 16, 1, ForwardKernel::kRows}, Case{16, 32, 17, 11, 2, ForwardKernel::kRows},
        Case{32, 64, 20, 20, 1, ForwardKernel::kSmall},
        Case{9, 20, 7, 10, 3, ForwardKernel::kSmall}}) {
    const ConvGeom g{c.cin, c.cout, 3, 2, 1, c.h, c.w}, gs{c.cin, c.cout, 1, 2, 0, c.h, c.w};
    ASSERT_TRUE(FusesShortcut(c.kernel, g, gs));
    const int64_t ny = int64_t{c.batch} * c.cout * g.ho() * g.wo();
    ASSERT_EQ(ny, int64_t{c.batch} * c.cout * gs.ho() * gs.wo());
    auto x = Random(int64_t{c.batch} * c.cin * c.h * c.w, 1);
    auto w = Random(int64_t{c.cout} * c.cin * 9, 2), ws = Random(int64_t{c.cout} * c.cin, 3);
    auto bias = Random(c.cout, 4), bias_s = Random(c.cout, 5), res = Random(ny, 6);
    Scratch s;
    Tensor packed, packed_s;
    PackFor(c.kernel, g, w.data(), &packed, s);
    PackFor(c.kernel, gs, ws.data(), &packed_s, s);
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      for (bool epilogue : {false, true}) {
        const Epilogue e = epilogue ? Epilogue{bias.data(), res.data(), true} : Epilogue{};
        const Epilogue es = epilogue ? Epilogue{bias_s.data(), nullptr, false} : Epilogue{};
        std::vector<float> y(ny + 64, 7.0f), ys(ny + 64, 7.0f), want(ny + 64, 7.0f),
            want_s(ny + 64, 7.0f);
        ForwardWith(c.kernel, g, c.batch, x.data(), packed.data(), e, want.data(), s);
        ForwardWith(c.kernel, gs, c.batch, x.data(), packed_s.data(), es, want_s.data(), s);
        ForwardWithShortcut(c.kernel, g, c.batch, x.data(), packed.data(), e, y.data(),
                            Shortcut{packed_s.data(), es, ys.data()}, s);
        for (int64_t i = 0; i < ny + 64; ++i) {
          ASSERT_EQ(y[i], want[i]) << "conv, case cin " << c.cin << ", index " << i;
          ASSERT_EQ(ys[i], want_s[i]) << "shortcut, case cin " << c.cin << ", index " << i;
        }
      }
    }
  }
  omp_set_num_threads(saved_threads);
}

TEST(ConvShortcut, OnlyTheCentreTapOfTheSameStride) {
  const ConvGeom g{8, 16, 3, 2, 1, 10, 10};
  EXPECT_TRUE(FusesShortcut(ForwardKernel::kRows, g, {8, 16, 1, 2, 0, 10, 10}));
  EXPECT_FALSE(FusesShortcut(ForwardKernel::kWinograd, g, {8, 16, 1, 2, 0, 10, 10}));
  EXPECT_FALSE(FusesShortcut(ForwardKernel::kRows, g, {8, 16, 1, 1, 0, 10, 10}));  // stride
  EXPECT_FALSE(FusesShortcut(ForwardKernel::kRows, g, {8, 16, 1, 2, 1, 10, 10}));  // padding
  EXPECT_FALSE(FusesShortcut(ForwardKernel::kRows, g, {8, 32, 1, 2, 0, 10, 10}));  // channels
  EXPECT_FALSE(FusesShortcut(ForwardKernel::kRows, {8, 16, 3, 2, 0, 10, 10},
                             {8, 16, 1, 2, 0, 10, 10}));  // the 3x3's padding
}

// Two parts of a batch-1 convolution, each with its own scratch (full of NaN from "another
// layer"), each into its own buffer: every output value is written by exactly one part,
// with the whole call's bytes, and nothing outside the output is written.
TEST(ConvPart, TwoPartsWriteEachValueOnceWithTheWholeCallsBytes) {
  struct Case {
    ForwardKernel kernel;
    ConvGeom g;
    Part first, second;
    bool shortcut;
  };
  // rows: 10-wide output rows (AVX2: two vectors per row); narrow: 5-wide rows, blocks of
  // up to 3 rows per kernel call.
  const ConvGeom rows{16, 24, 3, 2, 1, 21, 19}, narrow{8, 16, 3, 2, 1, 15, 9},
      small{32, 48, 3, 2, 1, 10, 10}, wino{16, 40, 3, 1, 1, 12, 9};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (bool generic : {false, true}) {
    conv_kernels::ForceGeneric(generic);
    for (const Case& c : {
             Case{ForwardKernel::kRows, rows, {0, 5, 0, 24}, {5, 11, 0, 24}, false},
             Case{ForwardKernel::kRows, rows, {0, 1, 0, 24}, {1, 11, 0, 24}, true},
             Case{ForwardKernel::kRows, narrow, {0, 4, 0, 16}, {4, 8, 0, 16}, true},
             Case{ForwardKernel::kSmall, small, {0, 3, 0, 48}, {3, 5, 0, 48}, true},
             Case{ForwardKernel::kSmall, small, {0, 5, 0, 32}, {0, 5, 32, 48}, true},
             Case{ForwardKernel::kWinograd, wino, {0, 6, 0, 40}, {6, 12, 0, 40}, false},
             Case{ForwardKernel::kWinograd, wino, {0, 12, 0, 16}, {0, 12, 16, 40}, false},
         }) {
      const ConvGeom& g = c.g;
      const ConvGeom gs{g.cin, g.cout, 1, g.stride, 0, g.h, g.w};
      const int64_t ny = int64_t{g.cout} * g.ho() * g.wo();
      auto x = Random(int64_t{g.cin} * g.h * g.w, 1);
      auto w = Random(int64_t{g.cout} * g.cin * 9, 2), ws = Random(int64_t{g.cout} * g.cin, 3);
      auto bias = Random(g.cout, 4), res = Random(ny, 5);
      Scratch s, part_scratch[2];
      for (Scratch& ps : part_scratch)
        for (Tensor* t : {&ps.q, &ps.wino, &ps.small}) {
          t->Resize({1, 1, 1, 1 << 18});
          std::fill_n(t->data(), t->size(), nan);
        }
      Tensor packed, packed_s;
      PackFor(c.kernel, g, w.data(), &packed, s);
      if (c.shortcut) PackFor(c.kernel, gs, ws.data(), &packed_s, s);
      const Epilogue e{bias.data(), res.data(), true}, es{bias.data(), nullptr, false};
      std::vector<float> want(ny + 64, 7.0f), want_s(ny + 64, 7.0f);
      const Shortcut whole_sc{packed_s.data(), es, want_s.data()};
      if (c.shortcut) {
        ForwardWithShortcut(c.kernel, g, 1, x.data(), packed.data(), e, want.data(), whole_sc, s);
      } else {
        ForwardWith(c.kernel, g, 1, x.data(), packed.data(), e, want.data(), s);
      }
      std::vector<float> y[2], ys[2];
      for (int k = 0; k < 2; ++k) {
        y[k].assign(ny + 64, 7.0f);
        ys[k].assign(ny + 64, 7.0f);
        const Shortcut sc{packed_s.data(), es, ys[k].data()};
        ForwardPart(c.kernel, g, x.data(), packed.data(), e, y[k].data(),
                    c.shortcut ? &sc : nullptr, k == 0 ? c.first : c.second, part_scratch[k]);
      }
      const std::string what = "kernel " + std::to_string(static_cast<int>(c.kernel)) +
                               (generic ? " generic" : "") + ", index ";
      for (int64_t i = 0; i < ny + 64; ++i) {
        const bool in_output = i < ny;
        for (const auto* out : {&y, &ys}) {
          const std::vector<float>& whole = out == &y ? want : want_s;
          if (!c.shortcut && out == &ys) continue;
          const int written = ((*out)[0][i] != 7.0f) + ((*out)[1][i] != 7.0f);
          ASSERT_EQ(written, in_output ? 1 : 0) << what << i;
          if (in_output) {
            const float v = (*out)[0][i] != 7.0f ? (*out)[0][i] : (*out)[1][i];
            ASSERT_EQ(v, whole[i]) << what << i;
          }
        }
      }
    }
  }
  conv_kernels::ForceGeneric(false);
}

TEST(ConvPart, ChecksThePart) {
  const ConvGeom g{32, 48, 3, 1, 1, 10, 10};
  EXPECT_NO_THROW(CheckPart(ForwardKernel::kWinograd, g, Part{0, 4, 0, 48}));
  EXPECT_NO_THROW(CheckPart(ForwardKernel::kWinograd, g, Part{4, 10, 8, 48}));
  EXPECT_NO_THROW(CheckPart(ForwardKernel::kRows, g, Part{0, 0, 0, 0}));  // empty
  EXPECT_THROW(CheckPart(ForwardKernel::kWinograd, g, Part{3, 10, 0, 48}), common::Error);
  EXPECT_THROW(CheckPart(ForwardKernel::kWinograd, g, Part{0, 10, 0, 20}), common::Error);
  EXPECT_THROW(CheckPart(ForwardKernel::kSmall, g, Part{0, 10, 8, 48}), common::Error);
  EXPECT_THROW(CheckPart(ForwardKernel::kSmall, g, Part{0, 11, 0, 48}), common::Error);
  EXPECT_THROW(CheckPart(ForwardKernel::kRows, g, Part{0, 10, 0, 16}), common::Error);
  try {
    CheckPart(ForwardKernel::kRows, g, Part{0, 10, 0, 16});
  } catch (const common::Error& err) {
    EXPECT_STREQ(err.what(),
                 "conv::ForwardPart: rows [0, 10), channels [0, 16) of a 10-row, 48-channel "
                 "output is not a part the row kernel computes alone");
  }
}

}  // namespace
}  // namespace navfeat::nn::conv
