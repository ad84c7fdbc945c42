#include "train/conv_small.h"

#include <omp.h>

#include <algorithm>

#include "sim/common/error.h"
#include "train/conv_kernels.h"

namespace navfeat::train::conv_small {
namespace {
namespace ck = conv_kernels;

constexpr int kPixels = 8;    // output pixels per block: the kernel's row count
constexpr int kMaxTaps = 64;  // k <= 8
int PaddedCout(int cout) { return (cout + 15) / 16 * 16; }
// tmp[m][co] back to NCHW with the epilogue; first: the offset of the block's first
// pixel in channel 0 of y (and of the residual).
void Store(int cout, int cp, int mr, const float* tmp, const conv::Epilogue& e, float* y,
           int64_t first, int64_t oplane) {
  for (int co = 0; co < cout; ++co) {
    const int64_t base = first + co * oplane;
    const float b = e.bias ? e.bias[co] : 0.0f;
    for (int m = 0; m < mr; ++m) {
      float v = tmp[m * cp + co] + b;
      if (e.residual) v += e.residual[base + m];
      if (e.relu) v = std::max(v, 0.0f);
      y[base + m] = v;
    }
  }
}
}  // namespace

bool Worthwhile(const conv::ConvGeom& g) {
  // The row kernel's lane use: wo of the ceil(wo / width) vectors' lanes per output row.
  const int vw = ck::VectorWidth(), wo = g.wo();
  const double lane_use = static_cast<double>(wo) / ((wo + vw - 1) / vw * vw);
  return lane_use < 0.7 && g.cout >= 16 && g.k <= 8;
}

void Pack(const conv::ConvGeom& g, const float* w, Tensor* packed) {
  const int taps = g.k * g.k, cp = PaddedCout(g.cout);
  packed->Resize({1, g.cin * taps, 1, cp});
  float* p = packed->data();
  std::fill_n(p, packed->size(), 0.0f);
  for (int co = 0; co < g.cout; ++co)
    for (int j = 0; j < g.cin * taps; ++j)
      p[int64_t{j} * cp + co] = w[int64_t{co} * g.cin * taps + j];
}

void Forward(const conv::ConvGeom& g, int batch, const float* x, const float* packed,
             const conv::Epilogue& e, float* y, conv::Scratch& s, const conv::Shortcut* sc) {
  if (g.k > 8) throw sim::common::Error("conv_small::Forward: kernel larger than 8");
  const int taps = g.k * g.k, cp = PaddedCout(g.cout), ho = g.ho(), wo = g.wo();
  const int rows = g.cin * taps, npix = ho * wo, nblocks = (npix + kPixels - 1) / kPixels;
  const int vw = ck::VectorWidth(), nvec = cp / vw;
  const int64_t iplane = int64_t{g.h} * g.w, oplane = npix;
  // Per thread: the im2col slab P[rows][8], then tmp[8][cp], then the shortcut's P[cin][8].
  const int64_t per_thread =
      int64_t{rows} * kPixels + int64_t{kPixels} * cp + (sc ? int64_t{g.cin} * kPixels : 0);
  s.small.Resize({omp_get_max_threads(), 1, 1, static_cast<int>(per_thread)});
  float* const slabs = s.small.data();
  auto run = [&](int item) {
    const int n = item / nblocks, p0 = item % nblocks * kPixels;
    const int mr = std::min(kPixels, npix - p0);
    float* const pslab = slabs + omp_get_thread_num() * per_thread;
    float* const tmp = pslab + int64_t{rows} * kPixels;
    // Where tap t of pixel m reads inside an input plane, or -1 in the padding.
    int off[kMaxTaps * kPixels];
    for (int m = 0; m < kPixels; ++m) {
      const int p = std::min(p0 + m, npix - 1);
      const int iy0 = p / wo * g.stride - g.pad, ix0 = p % wo * g.stride - g.pad;
      for (int ky = 0; ky < g.k; ++ky)
        for (int kx = 0; kx < g.k; ++kx) {
          const int iy = iy0 + ky, ix = ix0 + kx;
          const bool in = m < mr && iy >= 0 && iy < g.h && ix >= 0 && ix < g.w;
          off[(ky * g.k + kx) * kPixels + m] = in ? iy * g.w + ix : -1;
        }
    }
    const float* const xn = x + int64_t{n} * g.cin * iplane;
    float* q = pslab;
    for (int ci = 0; ci < g.cin; ++ci) {
      const float* const xc = xn + ci * iplane;
      for (int t = 0; t < taps * kPixels; ++t) *q++ = off[t] >= 0 ? xc[off[t]] : 0.0f;
    }
    ck::BlockArgs a;
    a.src_cstride = cp;
    static constexpr int kTap0[1] = {0};
    a.tap_off = kTap0;
    a.ntaps = 1;
    a.src_vstride = vw;
    a.out_cstride = cp;
    a.out_vstride = vw;
    a.mr = mr;
    // tmp[m][co] = sum_j P[j][m] W[j][co], then back to NCHW.
    auto product = [&](const float* p, int cin, const float* w, const conv::Epilogue& ep,
                       float* out) {
      a.cin = cin;
      a.w = p;
      for (int j0 = 0; j0 < nvec; j0 += 3) {
        a.nv = std::min(3, nvec - j0);
        for (int j = 0; j < a.nv; ++j) a.lanes[j] = vw;
        a.src = w + int64_t{j0} * vw;
        a.out = tmp + int64_t{j0} * vw;
        ck::ForwardBlock(a);
      }
      Store(g.cout, cp, mr, tmp, ep, out, int64_t{n} * g.cout * oplane + p0, oplane);
    };
    product(pslab, rows, packed, e, y);
    if (!sc) return;
    // The shortcut: the centre tap's rows of P are the pixels a pad-0 1x1 window reads.
    float* const centre = tmp + int64_t{kPixels} * cp;
    for (int ci = 0; ci < g.cin; ++ci)
      std::copy_n(pslab + (int64_t{ci} * taps + taps / 2) * kPixels, kPixels,
                  centre + ci * kPixels);
    product(centre, g.cin, sc->packed, sc->e, sc->y);
  };
#pragma omp parallel for schedule(dynamic, 1)
  for (int item = 0; item < batch * nblocks; ++item) run(item);
}

}  // namespace navfeat::train::conv_small
