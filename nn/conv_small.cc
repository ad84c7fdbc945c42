#include "nn/conv_small.h"

#include <omp.h>

#include <algorithm>

#include "common/error.h"
#include "nn/conv_kernels.h"

namespace navfeat::nn::conv_small {
namespace {
namespace ck = conv_kernels;

constexpr int kPixels = 8;    // output pixels per block: the kernel's row count
constexpr int kMaxTaps = 64;  // k <= 8
int PaddedCout(int cout) { return (cout + 15) / 16 * 16; }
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

namespace {

// tmp[m][co] of channels [c0, c1) back to NCHW with the epilogue; first: the offset of the block's
// first pixel in channel 0 of y (and of the residual).
void Store(int c0, int c1, int cp, int mr, const float* tmp, const conv::Epilogue& e, float* y,
           int64_t first, int64_t oplane) {
  for (int co = c0; co < c1; ++co) {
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

// One call's constants.
struct Call {
  const conv::ConvGeom& g;
  const float* x;
  const float* packed;
  const conv::Epilogue& e;
  float* y;
  const conv::Shortcut* sc;
  int taps, cp, rows, npix, vw, nvec;
  int64_t per_thread;  // floats of one thread's slab

  Call(const conv::ConvGeom& geom, const float* in, const float* w, const conv::Epilogue& ep,
       float* out, const conv::Shortcut* shortcut)
      : g(geom), x(in), packed(w), e(ep), y(out), sc(shortcut) {
    taps = g.k * g.k;
    cp = PaddedCout(g.cout);
    rows = g.cin * taps;
    npix = g.ho() * g.wo();
    vw = ck::VectorWidth();
    nvec = cp / vw;
    // The im2col slab P[rows][8], then tmp[8][cp], then the shortcut's P[cin][8].
    per_thread =
        int64_t{rows} * kPixels + int64_t{kPixels} * cp + (sc ? int64_t{g.cin} * kPixels : 0);
  }
};

// Pixels [p0, p0 + mr) (mr <= 8) of sample n, vectors [v0, v1) of output channels.
void RunBlock(const Call& c, int n, int p0, int mr, int v0, int v1, float* pslab) {
  const conv::ConvGeom& g = c.g;
  const int wo = g.wo();
  const int64_t iplane = int64_t{g.h} * g.w, oplane = c.npix;
  float* const tmp = pslab + int64_t{c.rows} * kPixels;
  // Where tap t of pixel m reads inside an input plane, or -1 in the padding.
  int off[kMaxTaps * kPixels];
  for (int m = 0; m < kPixels; ++m) {
    const int p = std::min(p0 + m, c.npix - 1);
    const int iy0 = p / wo * g.stride - g.pad, ix0 = p % wo * g.stride - g.pad;
    for (int ky = 0; ky < g.k; ++ky)
      for (int kx = 0; kx < g.k; ++kx) {
        const int iy = iy0 + ky, ix = ix0 + kx;
        const bool in = m < mr && iy >= 0 && iy < g.h && ix >= 0 && ix < g.w;
        off[(ky * g.k + kx) * kPixels + m] = in ? iy * g.w + ix : -1;
      }
  }
  const float* const xn = c.x + int64_t{n} * g.cin * iplane;
  float* q = pslab;
  for (int ci = 0; ci < g.cin; ++ci) {
    const float* const xc = xn + ci * iplane;
    for (int t = 0; t < c.taps * kPixels; ++t) *q++ = off[t] >= 0 ? xc[off[t]] : 0.0f;
  }
  ck::BlockArgs a;
  a.src_cstride = c.cp;
  static constexpr int kTap0[1] = {0};
  a.tap_off = kTap0;
  a.ntaps = 1;
  a.src_vstride = c.vw;
  a.out_cstride = c.cp;
  a.out_vstride = c.vw;
  a.mr = mr;
  const int c0 = v0 * c.vw, c1 = std::min(g.cout, v1 * c.vw);
  // tmp[m][co] = sum_j P[j][m] W[j][co], then back to NCHW.
  auto product = [&](const float* p, int cin, const float* w, const conv::Epilogue& ep,
                     float* out) {
    a.cin = cin;
    a.w = p;
    for (int j0 = v0; j0 < v1; j0 += 3) {
      a.nv = std::min(3, v1 - j0);
      for (int j = 0; j < a.nv; ++j) a.lanes[j] = c.vw;
      a.src = w + int64_t{j0} * c.vw;
      a.out = tmp + int64_t{j0} * c.vw;
      ck::ForwardBlock(a);
    }
    Store(c0, c1, c.cp, mr, tmp, ep, out, int64_t{n} * g.cout * oplane + p0, oplane);
  };
  product(pslab, c.rows, c.packed, c.e, c.y);
  if (!c.sc) return;
  // The shortcut: the centre tap's rows of P are the pixels a pad-0 1x1 window reads.
  float* const centre = tmp + int64_t{kPixels} * c.cp;
  for (int ci = 0; ci < g.cin; ++ci)
    std::copy_n(pslab + (int64_t{ci} * c.taps + c.taps / 2) * kPixels, kPixels,
                centre + ci * kPixels);
  product(centre, g.cin, c.sc->packed, c.sc->e, c.sc->y);
}

}  // namespace

void Forward(const conv::ConvGeom& g, int batch, const float* x, const float* packed,
             const conv::Epilogue& e, float* y, conv::Scratch& s, const conv::Shortcut* sc) {
  if (g.k > 8) throw common::Error("conv_small::Forward: kernel larger than 8");
  const Call c(g, x, packed, e, y, sc);
  const int nblocks = (c.npix + kPixels - 1) / kPixels;
  s.small.Resize({omp_get_max_threads(), 1, 1, static_cast<int>(c.per_thread)});
  float* const slabs = s.small.data();
#pragma omp parallel for schedule(dynamic, 1)
  for (int item = 0; item < batch * nblocks; ++item) {
    const int n = item / nblocks, p0 = item % nblocks * kPixels;
    RunBlock(c, n, p0, std::min(kPixels, c.npix - p0), 0, c.nvec,
             slabs + omp_get_thread_num() * c.per_thread);
  }
}

void ForwardPart(const conv::ConvGeom& g, const float* x, const float* packed,
                 const conv::Epilogue& e, float* y, const conv::Shortcut* sc,
                 const conv::Part& part, conv::Scratch& s) {
  if (g.k > 8) throw common::Error("conv_small::ForwardPart: kernel larger than 8");
  const Call c(g, x, packed, e, y, sc);
  s.small.Resize({1, 1, 1, static_cast<int>(c.per_thread)});
  const int p1 = part.row1 * g.wo();
  const int v0 = part.c0 / c.vw, v1 = part.c1 >= g.cout ? c.nvec : part.c1 / c.vw;
  for (int p0 = part.row0 * g.wo(); p0 < p1; p0 += kPixels)
    RunBlock(c, 0, p0, std::min(kPixels, p1 - p0), v0, v1, s.small.data());
}

}  // namespace navfeat::nn::conv_small
