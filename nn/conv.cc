#include "nn/conv.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <string>

#include "common/error.h"
#include "nn/conv_kernels.h"
#include "nn/conv_layout.h"
#include "nn/conv_small.h"
#include "nn/conv_winograd.h"

namespace navfeat::nn::conv {
namespace {
namespace ck = conv_kernels;
std::atomic<bool> g_winograd{true};
}  // namespace

void UseWinograd(bool on) { g_winograd.store(on, std::memory_order_relaxed); }

void PackForward(const ConvGeom& g, const float* w, Tensor* packed, Scratch& /*s*/) {
  const int taps = g.k * g.k, ncob = (g.cout + 7) / 8;
  packed->Resize({ncob, g.cin, taps, 8});
  float* p = packed->data();
  for (int cob = 0; cob < ncob; ++cob)
    for (int ci = 0; ci < g.cin; ++ci)
      for (int t = 0; t < taps; ++t)
        for (int m = 0; m < 8; ++m) {
          const int co = cob * 8 + m;
          *p++ = co < g.cout ? w[(int64_t{co} * g.cin + ci) * taps + t] : 0.0f;
        }
}

ForwardKernel ChooseForwardKernel(const ConvGeom& g, bool allow_winograd) {
  // Winograd: 3x3 stride 1 on planes >= 10 x 10, 2.25x fewer FMAs. Small: narrow output
  // rows, output channels in the vector lanes.
  if (allow_winograd && conv_winograd::Worthwhile(g)) return ForwardKernel::kWinograd;
  if (conv_small::Worthwhile(g)) return ForwardKernel::kSmall;
  return ForwardKernel::kRows;
}

void PackFor(ForwardKernel k, const ConvGeom& g, const float* w, Tensor* packed, Scratch& s) {
  if (k == ForwardKernel::kWinograd) {
    conv_winograd::Pack(g, w, packed);
  } else if (k == ForwardKernel::kSmall) {
    conv_small::Pack(g, w, packed);
  } else {
    PackForward(g, w, packed, s);
  }
}

void ForwardWith(ForwardKernel k, const ConvGeom& g, int batch, const float* x, const float* packed,
                 const Epilogue& e, float* y, Scratch& s) {
  if (k == ForwardKernel::kWinograd) {
    conv_winograd::Forward(g, batch, x, packed, e, y, s);
  } else if (k == ForwardKernel::kSmall) {
    conv_small::Forward(g, batch, x, packed, e, y, s);
  } else {
    ForwardPacked(g, batch, x, packed, e, y, s);
  }
}

void Forward(const ConvGeom& g, int batch, const float* x, const float* w, const Epilogue& e,
             float* y, Scratch& s) {
  const ForwardKernel k = ChooseForwardKernel(g, g_winograd.load(std::memory_order_relaxed));
  PackFor(k, g, w, &s.packed, s);
  ForwardWith(k, g, batch, x, s.packed.data(), e, y, s);
}

namespace {

// One call of the row kernel: its input Q, the taps' offsets into it and its blocks.
struct RowsCall {
  const ConvGeom& g;
  const Layout& l;
  const float* q;
  const float* packed;
  const Epilogue& e;
  float* y;
  const Shortcut* sc;  // the 1x1 shortcut from the same input (FusesShortcut), or null
  const int* taps;
  int centre;  // the centre tap's offset
};

// Blocks [b0, b1) of sample n, every output channel.
void RunRowBlocks(const RowsCall& c, const std::vector<Block>& blocks, int b0, int b1, int n) {
  const ConvGeom& g = c.g;
  const int ncob = (g.cout + 7) / 8;
  const int64_t oplane = int64_t{g.ho()} * g.wo();
  ck::BlockArgs a;
  a.src_cstride = c.l.cstride;
  a.cin = g.cin;
  a.out_cstride = oplane;
  // Every 8-channel block of one pixel block: weights packed [cob][cin][ntaps][8].
  auto channel_blocks = [&](const Block& b, const int* taps, int ntaps, const float* packed,
                            const Epilogue& e, float* y) {
    a.tap_off = taps;
    a.ntaps = ntaps;
    a.relu = e.relu;
    for (int cob = 0; cob < ncob; ++cob) {
      const int64_t off = (int64_t{n} * g.cout + cob * 8) * oplane + b.out_off;
      a.w = packed + int64_t{cob} * g.cin * ntaps * 8;
      a.out = y + off;
      a.mr = std::min(8, g.cout - cob * 8);
      a.bias = e.bias ? e.bias + cob * 8 : nullptr;
      a.resid = e.residual ? e.residual + off : nullptr;
      ck::ForwardBlock(a);
    }
  };
  for (int bi = b0; bi < b1; ++bi) {
    const Block& b = blocks[bi];
    SetBlock(b, a);
    a.src = c.q + n * c.l.sstride + b.src_off;
    channel_blocks(b, c.taps, g.k * g.k, c.packed, c.e, c.y);
    // The centre tap of a pad-1 3x3 window is the pixel a pad-0 1x1 one reads.
    if (c.sc) channel_blocks(b, &c.centre, 1, c.sc->packed, c.sc->e, c.sc->y);
  }
}

void SetTaps(const ConvGeom& g, const Layout& l, Scratch& s) {
  s.taps.resize(g.k * g.k);
  for (int ky = 0; ky < g.k; ++ky)
    for (int kx = 0; kx < g.k; ++kx) s.taps[ky * g.k + kx] = TapOffset(l, ky, kx);
}

// The row kernel, and with sc the 1x1 shortcut from the same input.
void ForwardRows(const ConvGeom& g, int batch, const float* x, const float* packed,
                 const Epilogue& e, float* y, const Shortcut* sc, Scratch& s) {
  const Layout l = MakeLayout(g);
  const float* q = PrepareInput(g, l, batch, x, s);
  SetTaps(g, l, s);
  BuildBlocks(g.ho(), g.wo(), g.wo(), l.qw, s.blocks);
  const int nblocks = static_cast<int>(s.blocks.size());
  const int nranges = Ranges(batch, nblocks);
  const RowsCall c{g, l, q, packed, e, y, sc, s.taps.data(), sc ? TapOffset(l, 1, 1) : 0};
#pragma omp parallel for schedule(dynamic, 1)
  for (int item = 0; item < batch * nranges; ++item) {
    const int n = item / nranges, r = item % nranges;
    RunRowBlocks(c, s.blocks, nblocks * r / nranges, nblocks * (r + 1) / nranges, n);
  }
}

// Output rows [row0, row1): Q of the phase rows they read, their blocks.
void ForwardRowsPart(const ConvGeom& g, const float* x, const float* packed, const Epilogue& e,
                     float* y, const Shortcut* sc, int row0, int row1, Scratch& s) {
  const Layout l = MakeLayout(g);
  // Output row r reads phase rows r + ky / s, ky < k.
  const float* q = PrepareInputRows(g, l, x, row0, std::min(l.qh, row1 + (g.k - 1) / l.s), s);
  SetTaps(g, l, s);
  BuildBlocks(row1 - row0, g.wo(), g.wo(), l.qw, s.blocks);
  for (Block& b : s.blocks) {
    b.out_off += int64_t{row0} * g.wo();
    b.src_off += int64_t{row0} * l.qw;
  }
  const RowsCall c{g, l, q, packed, e, y, sc, s.taps.data(), sc ? TapOffset(l, 1, 1) : 0};
  RunRowBlocks(c, s.blocks, 0, static_cast<int>(s.blocks.size()), 0);
}

}  // namespace

void ForwardPacked(const ConvGeom& g, int batch, const float* x, const float* packed,
                   const Epilogue& e, float* y, Scratch& s) {
  ForwardRows(g, batch, x, packed, e, y, nullptr, s);
}

void CheckPart(ForwardKernel k, const ConvGeom& g, const Part& p) {
  if (p.row0 == p.row1 && p.c0 == p.c1) return;  // empty
  const int ho = g.ho(), cout = g.cout;
  auto on = [](int v, int m, int end) { return v % m == 0 || v == end; };
  bool ok =
      0 <= p.row0 && p.row0 < p.row1 && p.row1 <= ho && 0 <= p.c0 && p.c0 < p.c1 && p.c1 <= cout;
  if (k == ForwardKernel::kWinograd)
    ok = ok && p.row0 % 2 == 0 && on(p.row1, 2, ho) && p.c0 % 8 == 0 && on(p.c1, 8, cout);
  if (k == ForwardKernel::kSmall) ok = ok && p.c0 % 16 == 0 && on(p.c1, 16, cout);
  if (k == ForwardKernel::kRows) ok = ok && p.c0 == 0 && p.c1 == cout;
  if (!ok) {
    const char* const names[] = {"row", "Winograd", "small-plane"};
    throw common::Error(std::string("conv::ForwardPart: rows [") + std::to_string(p.row0) + ", " +
                        std::to_string(p.row1) + "), channels [" + std::to_string(p.c0) + ", " +
                        std::to_string(p.c1) + ") of a " + std::to_string(ho) + "-row, " +
                        std::to_string(cout) + "-channel output is not a part the " +
                        names[static_cast<int>(k)] + " kernel computes alone");
  }
}

void ForwardPart(ForwardKernel k, const ConvGeom& g, const float* x, const float* packed,
                 const Epilogue& e, float* y, const Shortcut* sc, const Part& part, Scratch& s) {
  CheckPart(k, g, part);
  if (k == ForwardKernel::kWinograd) {
    if (sc) throw common::Error("conv::ForwardPart: no shortcut with Winograd");
    conv_winograd::ForwardPart(g, x, packed, e, y, part, s);
  } else if (k == ForwardKernel::kSmall) {
    conv_small::ForwardPart(g, x, packed, e, y, sc, part, s);
  } else {
    ForwardRowsPart(g, x, packed, e, y, sc, part.row0, part.row1, s);
  }
}

bool FusesShortcut(ForwardKernel k, const ConvGeom& g, const ConvGeom& gs) {
  return (k == ForwardKernel::kRows || k == ForwardKernel::kSmall) && g.k == 3 && g.pad == 1 &&
         gs.k == 1 && gs.pad == 0 && gs.stride == g.stride && gs.cin == g.cin &&
         gs.cout == g.cout && gs.h == g.h && gs.w == g.w;
}

void ForwardWithShortcut(ForwardKernel k, const ConvGeom& g, int batch, const float* x,
                         const float* packed, const Epilogue& e, float* y, const Shortcut& sc,
                         Scratch& s) {
  if (k == ForwardKernel::kSmall) {
    conv_small::Forward(g, batch, x, packed, e, y, s, &sc);
  } else {
    ForwardRows(g, batch, x, packed, e, y, &sc, s);
  }
}

namespace {

// The input gradient's stride phases. Phase (py, px) of the input holds the pixels
// (s*u + py, s*v + px). Such a pixel only meets the taps ky = ry + s*j (ry = (py + p) mod s),
// at output row u + cy - j (cy = (py + p) / s): a stride-1 correlation of the output
// gradient with those taps, computed for exactly the phase's pixels (no padded margin).
struct PhaseAxis {
  int count, r, c, taps;  // pixels of the phase, tap residue, output offset, tap count
};
constexpr int kMaxStride = 8;
struct Phases {
  int st = 1, nph1 = 1, nph = 1;  // stride; phases along one axis; phases
  PhaseAxis ay[kMaxStride], ax[kMaxStride];
  int A = 0, need_h = 0, need_w = 0, umax = 0, vmax = 0;  // D's margin and extent
  int dh = 0, dwid = 0;                                   // D's plane (ShiftGradient)
  const PhaseAxis& y(int ph) const { return ay[ph / nph1]; }
  const PhaseAxis& x(int ph) const { return ax[ph % nph1]; }
};

Phases PhasesOf(const ConvGeom& g) {
  Phases P;
  P.st = g.stride;
  P.nph1 = g.stride;
  P.nph = P.nph1 * P.nph1;
  if (P.st > kMaxStride) throw common::Error("conv::BackwardData: stride > 8 not supported");
  const int st = g.stride, k = g.k, p = g.pad;
  auto axis = [&](int ph, int size) {
    PhaseAxis a;
    a.count = ph < size ? (size - ph + st - 1) / st : 0;
    a.r = (ph + p) % st;
    a.c = (ph + p) / st;
    a.taps = a.r < k ? (k - 1 - a.r) / st + 1 : 0;
    return a;
  };
  for (int ph = 0; ph < P.nph1; ++ph) {
    P.ay[ph] = axis(ph, g.h);
    P.ax[ph] = axis(ph, g.w);
    P.A = std::max({P.A, P.ay[ph].taps - 1 - P.ay[ph].c, P.ax[ph].taps - 1 - P.ax[ph].c});
    P.need_h = std::max(P.need_h, P.ay[ph].count + P.ay[ph].c);
    P.need_w = std::max(P.need_w, P.ax[ph].count + P.ax[ph].c);
    P.umax = std::max(P.umax, P.ay[ph].count);
    P.vmax = std::max(P.vmax, P.ax[ph].count);
  }
  return P;
}

// D = dy shifted by A rows / columns, zero elsewhere up to dh x dwid (set in P); dy itself
// when no tap reads outside it (1x1 shortcuts).
const float* ShiftGradient(const ConvGeom& g, int batch, const float* dy, Phases& P, Scratch& s) {
  const int ho = g.ho(), wo = g.wo(), A = P.A;
  const bool same = A == 0 && P.need_w == wo && P.need_h <= ho;
  const int dh = same ? ho : P.need_h + A, dwid = same ? wo : P.need_w + A;
  P.dh = dh;
  P.dwid = dwid;
  const int64_t dplane = int64_t{dh} * dwid;
  if (same) return dy;
  s.d.Resize({batch, g.cout, dh, dwid});
#pragma omp parallel for schedule(static)
  for (int64_t idx = 0; idx < int64_t{batch} * g.cout; ++idx) {
    float* const d = s.d.data();
    const float* src = dy + idx * ho * wo;
    float* dst = d + idx * dplane;
    for (int r = 0; r < dh; ++r) {
      float* row = dst + int64_t{r} * dwid;
      const int yr = r - A;
      if (yr < 0 || yr >= ho) {
        std::memset(row, 0, sizeof(float) * dwid);
        continue;
      }
      const int lo = std::min(A, dwid), hi = std::min(dwid, A + wo);
      const float* srow = src + int64_t{yr} * wo + (lo - A);
      std::fill(row, row + lo, 0.0f);
      std::copy(srow, srow + std::max(0, hi - lo), row + lo);
      std::fill(row + std::max(lo, hi), row + dwid, 0.0f);
    }
  }
  return s.d.data();
}

// Per phase: its taps (offsets into D), its transposed weights (s.packed) and its pixel
// blocks.
void PackPhases(const ConvGeom& g, const float* w, const Phases& P, Scratch& s) {
  const int st = P.st, k = g.k, nph = P.nph, ncib = (g.cin + 7) / 8, A = P.A, dwid = P.dwid;
  const bool direct = st == 1;  // one phase: the kernel writes (or adds) dx itself
  s.phase_taps.resize(nph + 1);
  s.phase_woff.resize(nph + 1);
  s.phase_blocks.resize(nph);
  s.taps.clear();
  int64_t wtotal = 0;
  for (int ph = 0; ph < nph; ++ph) {
    const PhaseAxis &y = P.y(ph), &x = P.x(ph);
    s.phase_taps[ph] = static_cast<int>(s.taps.size());
    s.phase_woff[ph] = wtotal;
    s.phase_blocks[ph].clear();
    if (y.count == 0 || x.count == 0 || y.taps == 0 || x.taps == 0) continue;
    for (int j = 0; j < y.taps; ++j)
      for (int i = 0; i < x.taps; ++i) s.taps.push_back((y.c - j + A) * dwid + (x.c - i + A));
    wtotal += int64_t{ncib} * g.cout * y.taps * x.taps * 8;
    BuildBlocks(y.count, x.count, direct ? g.w : P.vmax, dwid, s.phase_blocks[ph]);
  }
  s.phase_taps[nph] = static_cast<int>(s.taps.size());
  s.packed.Resize({1, 1, 1, static_cast<int>(std::max<int64_t>(wtotal, 1))});
  for (int ph = 0; ph < nph; ++ph) {
    const PhaseAxis &y = P.y(ph), &x = P.x(ph);
    if (s.phase_blocks[ph].empty()) continue;
    float* pk = s.packed.data() + s.phase_woff[ph];
    for (int cib = 0; cib < ncib; ++cib)
      for (int co = 0; co < g.cout; ++co)
        for (int j = 0; j < y.taps; ++j)
          for (int i = 0; i < x.taps; ++i)
            for (int m = 0; m < 8; ++m) {
              const int ci = cib * 8 + m, ky = y.r + st * j, kx = x.r + st * i;
              *pk++ = ci < g.cin ? w[((int64_t{co} * g.cin + ci) * k + ky) * k + kx] : 0.0f;
            }
  }
}

// Every phase's correlation of D with its taps: into dx directly at stride 1 (= or +=),
// else into s.dp (dP[n][ci][phase][u][v], umax x vmax planes) for InterleavePhases.
void CorrelatePhases(const ConvGeom& g, int batch, const float* d, const Phases& P, bool accumulate,
                     float* dx, Scratch& s) {
  const int nph = P.nph, ncib = (g.cin + 7) / 8;
  const bool direct = P.st == 1;
  const int64_t dplane = int64_t{P.dh} * P.dwid;
  const int64_t plane = int64_t{P.umax} * P.vmax + 16;  // padded: see MakeLayout
  const int64_t out_cstride = direct ? int64_t{g.h} * g.w : nph * plane;
  float* out_base = dx;
  if (!direct) {
    s.dp.Resize({batch, g.cin, nph, static_cast<int>(plane)});
    out_base = s.dp.data();
  }
  const int nblocks = static_cast<int>(s.phase_blocks[0].size());
  const int nranges = Ranges(batch * nph, std::max(1, nblocks));
  const float* packed = s.packed.data();
#pragma omp parallel for schedule(dynamic, 1)
  for (int item = 0; item < batch * nph * nranges; ++item) {
    const int n = item / (nph * nranges), ph = item / nranges % nph, r = item % nranges;
    const std::vector<Block>& blocks = s.phase_blocks[ph];
    const int nb = static_cast<int>(blocks.size());
    const int b0 = nb * r / nranges, b1 = nb * (r + 1) / nranges;
    const int ntaps = s.phase_taps[ph + 1] - s.phase_taps[ph];
    ck::BlockArgs a;
    a.src_cstride = dplane;
    a.tap_off = s.taps.data() + s.phase_taps[ph];
    a.cin = g.cout;
    a.ntaps = ntaps;
    a.out_cstride = out_cstride;
    a.accumulate = direct && accumulate;
    for (int bi = b0; bi < b1; ++bi) {
      const Block& b = blocks[bi];
      SetBlock(b, a);
      a.src = d + n * g.cout * dplane + b.src_off;
      for (int cib = 0; cib < ncib; ++cib) {
        a.w = packed + s.phase_woff[ph] + int64_t{cib} * g.cout * ntaps * 8;
        a.out = out_base + (int64_t{n} * g.cin + cib * 8) * out_cstride +
                (direct ? 0 : ph * plane) + b.out_off;
        a.mr = std::min(8, g.cin - cib * 8);
        ck::ForwardBlock(a);
      }
    }
  }
}

// Strided layers: the phases of s.dp interleaved back into dx (= or +=), row by row; phases
// without taps are zero.
void InterleavePhases(const ConvGeom& g, int batch, const Phases& P, bool accumulate, float* dx,
                      Scratch& s) {
  const int st = P.st, nph1 = P.nph1, nph = P.nph, vmax = P.vmax;
  const int64_t plane = int64_t{P.umax} * P.vmax + 16;
  const int h = g.h, wi = g.w;
  const float* dp = s.dp.data();
  s.zeros.Resize({1, 1, 1, vmax});
  s.zeros.SetZero();
  const float* zero = s.zeros.data();
#pragma omp parallel for schedule(static)
  for (int64_t idx = 0; idx < int64_t{batch} * g.cin; ++idx) {
    const float* src = dp + idx * nph * plane;
    float* dst = dx + idx * h * wi;
    for (int y = 0; y < h; ++y) {
      const int py = y % st, u = y / st;
      float* drow = dst + int64_t{y} * wi;
      auto row_of = [&](int px) {
        const int ph = py * nph1 + px;
        return s.phase_blocks[ph].empty() ? nullptr : src + ph * plane + int64_t{u} * vmax;
      };
      if (st == 2 && wi > 1) {
        // Both column phases at once: an interleave the compiler vectorises.
        const float* r0 = row_of(0);
        const float* r1 = row_of(1);
        if (accumulate && !r0 && !r1) continue;
        if (!r0 && !r1) {
          std::fill_n(drow, wi, 0.0f);
          continue;
        }
        if (!r0) r0 = zero;
        if (!r1) r1 = zero;
        if (accumulate) {
          for (int v = 0; v < wi / 2; ++v) {
            drow[2 * v] += r0[v];
            drow[2 * v + 1] += r1[v];
          }
          if (wi % 2) drow[wi - 1] += r0[wi / 2];
        } else {
          for (int v = 0; v < wi / 2; ++v) {
            drow[2 * v] = r0[v];
            drow[2 * v + 1] = r1[v];
          }
          if (wi % 2) drow[wi - 1] = r0[wi / 2];
        }
        continue;
      }
      for (int px = 0; px < st && px < wi; ++px) {
        const float* srow = row_of(px);
        if (!srow) {
          if (!accumulate)
            for (int x = px; x < wi; x += st) drow[x] = 0.0f;
        } else if (accumulate) {
          for (int x = px, v = 0; x < wi; x += st, ++v) drow[x] += srow[v];
        } else {
          for (int x = px, v = 0; x < wi; x += st, ++v) drow[x] = srow[v];
        }
      }
    }
  }
}

}  // namespace

void BackwardData(const ConvGeom& g, int batch, const float* dy, const float* w, float* dx,
                  bool accumulate, Scratch& s) {
  Phases P = PhasesOf(g);
  const float* d = ShiftGradient(g, batch, dy, P, s);
  PackPhases(g, w, P, s);
  CorrelatePhases(g, batch, d, P, accumulate, dx, s);
  if (P.st != 1) InterleavePhases(g, batch, P, accumulate, dx, s);
}

void BackwardWeights(const ConvGeom& g, int batch, const float* x, const float* dy, float* dw,
                     float* db, Scratch& s) {
  const Layout l = MakeLayout(g);
  const float* q = PrepareInput(g, l, batch, x, s);
  const int taps = g.k * g.k, ho = g.ho(), wo = g.wo();
  s.taps.resize(taps);
  for (int ky = 0; ky < g.k; ++ky)
    for (int kx = 0; kx < g.k; ++kx) s.taps[ky * g.k + kx] = TapOffset(l, ky, kx);
  const int K = g.cin * taps;
  // A fixed split of the batch (not of the threads) keeps the sums' order fixed.
  const int groups = std::min(batch, 8);
  s.partial.Resize({groups, g.cout, 1, K});
  s.partial.SetZero();
  float* part = s.partial.data();
  const int ncob = (g.cout + 7) / 8, npb = (K + 2) / 3;
  const int64_t oplane = int64_t{ho} * wo;
  // The output gradient widened to Q's row length, zero in the extra columns: then a
  // band of rows is one contiguous run in both (the products of the wrapped columns
  // are zero), and the kernel's dot products run without a per-row loop or mask. Not
  // worth its copy when there are few (ci, tap) pairs (the first layer).
  const int qw = l.qw;
  const bool widen = K >= 32 && qw > wo;
  const bool flat = widen || qw == wo;  // rows contiguous in both: one run per band
  const int rlen = flat ? qw : wo;      // row stride of the gradient the kernel reads
  const int64_t eplane = int64_t{ho} * rlen;
  const float* de = dy;
  if (widen) {
    s.dext.Resize({batch, g.cout, ho, qw});
    float* e = s.dext.data();
#pragma omp parallel for schedule(static)
    for (int64_t idx = 0; idx < int64_t{batch} * g.cout; ++idx)
      for (int y = 0; y < ho; ++y) {
        float* row = e + idx * eplane + int64_t{y} * qw;
        std::copy_n(dy + idx * oplane + int64_t{y} * wo, wo, row);
        std::fill(row + wo, row + qw, 0.0f);
      }
    de = e;
  }
  // Bands of about 1024 floats keep the 8 channels' rows in L1 across the (ci, tap)
  // pairs; planes that fit in one band are summed over all the group's samples per call.
  const int band_rows = std::max(1, 1024 / qw);
  const bool by_sample = flat && ho <= band_rows;
#pragma omp parallel for schedule(dynamic, 1)
  for (int item = 0; item < groups * ncob; ++item) {
    const int gi = item / ncob, cob = item % ncob, co0 = cob * 8;
    const int mr = std::min(8, g.cout - co0);
    const int n0 = batch * gi / groups, n1 = batch * (gi + 1) / groups;
    ck::WeightsArgs a;
    a.mr = mr;
    a.out_ld = K;
    for (int n = n0; n < (by_sample ? n0 + 1 : n1); ++n) {
      for (int y0 = 0; y0 < ho; y0 += band_rows) {
        const int rows = std::min(band_rows, ho - y0);
        if (by_sample) {  // "rows" are the samples, each one contiguous plane
          a.rows = n1 - n0;
          a.wo = static_cast<int>(eplane);
          a.dy_rstride = int64_t{g.cout} * eplane;
          a.src_rstride = l.sstride;
        } else if (flat) {
          a.rows = 1;
          a.wo = rows * qw;
        } else {
          a.rows = rows;
          a.wo = wo;
          a.dy_rstride = wo;
          a.src_rstride = qw;
        }
        for (int m = 0; m < mr; ++m)
          a.dy[m] = de + (int64_t{n} * g.cout + co0 + m) * eplane + int64_t{y0} * rlen;
        for (int pb = 0; pb < npb; ++pb) {
          const int p0 = pb * 3;
          a.nt = std::min(3, K - p0);
          for (int t = 0; t < a.nt; ++t) {
            const int pair = p0 + t, ci = pair / taps, tap = pair % taps;
            a.src[t] = q + n * l.sstride + ci * l.cstride + s.taps[tap] + int64_t{y0} * qw;
          }
          a.out = part + (int64_t{gi} * g.cout + co0) * K + p0;
          ck::WeightsBlock(a);
        }
      }
    }
  }
  const int64_t total = int64_t{g.cout} * K;
#pragma omp parallel for schedule(static)
  for (int64_t i = 0; i < total; ++i) {
    float sum = 0.0f;
    for (int gi = 0; gi < groups; ++gi) sum += part[gi * total + i];
    dw[i] += sum;
  }
  if (db != nullptr) {
    for (int co = 0; co < g.cout; ++co) {
      double sum = 0.0;
      for (int n = 0; n < batch; ++n) {
        const float* p = dy + (int64_t{n} * g.cout + co) * oplane;
        for (int64_t i = 0; i < oplane; ++i) sum += p[i];
      }
      db[co] += static_cast<float>(sum);
    }
  }
}

void ForwardReference(const ConvGeom& g, int batch, const float* x, const float* w,
                      const float* bias, float* y) {
  const int ho = g.ho(), wo = g.wo();
  for (int n = 0; n < batch; ++n)
    for (int co = 0; co < g.cout; ++co)
      for (int oy = 0; oy < ho; ++oy)
        for (int ox = 0; ox < wo; ++ox) {
          double acc = bias ? bias[co] : 0.0;
          for (int ci = 0; ci < g.cin; ++ci)
            for (int ky = 0; ky < g.k; ++ky)
              for (int kx = 0; kx < g.k; ++kx) {
                const int iy = oy * g.stride + ky - g.pad, ix = ox * g.stride + kx - g.pad;
                if (iy < 0 || iy >= g.h || ix < 0 || ix >= g.w) continue;
                acc += double{w[((int64_t{co} * g.cin + ci) * g.k + ky) * g.k + kx]} *
                       x[((int64_t{n} * g.cin + ci) * g.h + iy) * g.w + ix];
              }
          y[((int64_t{n} * g.cout + co) * ho + oy) * wo + ox] = static_cast<float>(acc);
        }
}

}  // namespace navfeat::nn::conv
