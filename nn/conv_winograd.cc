#include "nn/conv_winograd.h"

#include <omp.h>

#include <algorithm>
#include <cstring>

#include "common/error.h"
#include "nn/conv_kernels.h"

namespace navfeat::nn::conv_winograd {
namespace {

namespace ck = conv_kernels;
constexpr int kF = 16;  // transformed values per 4x4 tile

int RoundUp(int v, int m) { return (v + m - 1) / m * m; }

// Tiles per vector: 8 (the AVX2 kernels; the portable path uses the same layout).
constexpr int kVw = 8;

// Vectors of a band cut into kernel calls of up to 3 vectors, balanced (no call of one
// vector when avoidable: it leaves the FMA unit waiting on 4 accumulator chains).
int Chunks(int nvec) { return (nvec + 2) / 3; }
int ChunkStart(int nvec, int c) {
  const int n = Chunks(nvec);
  return c * (nvec / n) + std::min(c, nvec % n);
}

// How one call is cut into work items, from the geometry and batch only.
struct Plan {
  int th, tw;             // tile rows / columns
  int band_rows, nbands;  // tile rows per band
  int ncob, cobs, ncg;    // 8-channel output blocks, blocks per group, groups
  int64_t cs;             // tiles per (f, channel) plane in V and M (padded)
  int rowlen;             // floats of one even / odd deinterleaved input row
  int64_t vfs, mfs;       // floats between the f planes of V / M
  int64_t v_floats, m_floats, per_thread;
};

Plan MakePlan(const conv::ConvGeom& g, int batch) {
  Plan p;
  p.th = (g.h + 1) / 2;
  p.tw = (g.w + 1) / 2;
  // V and M of a band (16 * (cin + cout) * tiles floats) within ~256 KB of L2; then
  // up to twice that many rows if it makes the vectors a multiple of 3 (full calls).
  const int r0 = std::clamp(std::max(p.tw, 4096 / (g.cin + g.cout)) / p.tw, 1, p.th);
  p.band_rows = r0;
  double best = 1e9;
  for (int r = r0; r <= std::min(p.th, 2 * r0); ++r) {
    const int nvec = (r * p.tw + kVw - 1) / kVw;
    const double waste = (3.0 * Chunks(nvec) - nvec) / nvec;
    if (waste < best - 1e-9) {
      best = waste;
      p.band_rows = r;
    }
  }
  p.nbands = (p.th + p.band_rows - 1) / p.band_rows;
  p.ncob = (g.cout + 7) / 8;
  // Small planes (the trunk) give few bands: split the output channels too, so two
  // threads have work (each group redoes the cheap input transform).
  const int want_groups = std::clamp((8 + batch * p.nbands - 1) / (batch * p.nbands), 1, p.ncob);
  p.cobs = (p.ncob + want_groups - 1) / want_groups;
  p.ncg = (p.ncob + p.cobs - 1) / p.cobs;
  p.cs = RoundUp(p.band_rows * p.tw, kVw) + 8;  // + 8: row passes may write past tw
  // Strides of 2^k bytes put the 16 streams of a row pass (or the channel rows of a
  // product) in the same L1 sets: 1 KB rows made the 122 x 122 layer 1.5x slower.
  if (p.cs % 64 == 0) p.cs += 8;
  p.vfs = g.cin * p.cs + 16;
  p.mfs = int64_t{p.cobs} * 8 * p.cs + 16;
  p.rowlen = RoundUp(p.tw + 9, 8);
  p.v_floats = kF * p.vfs;
  p.m_floats = kF * p.mfs;
  const int64_t rows = 2 * (2 * p.band_rows + 2) * int64_t{p.rowlen};
  p.per_thread = RoundUp(static_cast<int>(p.v_floats + p.m_floats + rows), 16);
  return p;
}

// The portable product: the tap kernel with one tap.
void GemmGeneric(const GemmArgs& g) {
  static const int kTap0[1] = {0};
  ck::BlockArgs a;
  a.w = g.u;
  a.src = g.v;
  a.src_cstride = g.v_cstride;
  a.tap_off = kTap0;
  a.cin = g.cin;
  a.ntaps = 1;
  a.src_vstride = kVw;
  a.out = g.m;
  a.out_cstride = g.m_cstride;
  a.out_vstride = kVw;
  a.mr = g.mr;
  a.nv = g.nv;
  for (int j = 0; j < 3; ++j) a.lanes[j] = kVw;
  ck::ForwardBlockGeneric(a);
}

}  // namespace

bool Applies(const conv::ConvGeom& g) { return g.k == 3 && g.stride == 1 && g.pad == 1; }

bool Worthwhile(const conv::ConvGeom& g) { return Applies(g) && g.h >= 10 && g.w >= 10; }

void DeinterleaveGeneric(const float* xr, int w, int rowlen, float* e, float* o) {
  if (xr == nullptr) {
    std::fill_n(e, rowlen, 0.0f);
    std::fill_n(o, rowlen, 0.0f);
    return;
  }
  e[0] = 0.0f;  // e[k] = xpad[2k] = x[2k-1], o[k] = xpad[2k+1] = x[2k]
  for (int k = 1; k <= w / 2; ++k) e[k] = xr[2 * k - 1];
  std::fill(e + w / 2 + 1, e + rowlen, 0.0f);
  for (int k = 0; k <= (w - 1) / 2; ++k) o[k] = xr[2 * k];
  std::fill(o + (w - 1) / 2 + 1, o + rowlen, 0.0f);
}

void Pack(const conv::ConvGeom& g, const float* w, Tensor* packed) {
  if (!Applies(g)) throw common::Error("conv_winograd::Pack: not a 3x3 stride-1 pad-1 layer");
  const int ncob = (g.cout + 7) / 8;
  packed->Resize({kF, ncob, g.cin, 8});
  packed->SetZero();
  static constexpr double kG[4][3] = {{1, 0, 0}, {0.5, 0.5, 0.5}, {0.5, -0.5, 0.5}, {0, 0, 1}};
  for (int co = 0; co < g.cout; ++co)
    for (int ci = 0; ci < g.cin; ++ci) {
      const float* k = w + (int64_t{co} * g.cin + ci) * 9;
      double t[4][3];  // G k
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j)
          t[i][j] = kG[i][0] * k[j] + kG[i][1] * k[3 + j] + kG[i][2] * k[6 + j];
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const double u = t[i][0] * kG[j][0] + t[i][1] * kG[j][1] + t[i][2] * kG[j][2];
          const int f = i * 4 + j;
          (*packed)[((int64_t{f} * ncob + co / 8) * g.cin + ci) * 8 + co % 8] =
              static_cast<float>(u);
        }
    }
}

namespace {

struct RowKernels {
  void (*input_row)(const InputRowArgs&);
  void (*output_row)(const OutputRowArgs&);
  void (*deinterleave)(const float*, int, int, float*, float*);
  void (*gemm)(const GemmArgs&);
};

RowKernels ChooseKernels() {
  if (ck::ActivePath() != ck::Path::kGeneric)
    return {InputRowAvx2, OutputRowAvx2, DeinterleaveAvx2, GemmAvx2};
  return {InputRowGeneric, OutputRowGeneric, DeinterleaveGeneric, GemmGeneric};
}

// Tile rows [ty0, ty1) of sample n, output channel blocks [cob0, cob1) (at most p.cobs):
// input transform, 16 products, output transform with the epilogue. buf: p.per_thread.
void RunItem(const Plan& p, const conv::ConvGeom& g, const RowKernels& k, int n, int ty0, int ty1,
             int cob0, int cob1, const float* x, const float* packed, const conv::Epilogue& e,
             float* y, float* buf) {
  const int h = g.h, wd = g.w;
  const int64_t plane = int64_t{h} * wd;
  float* v = buf;
  float* m = v + p.v_floats;
  float* rows = m + p.m_floats;
  const int tiles = (ty1 - ty0) * p.tw, nvec = (tiles + kVw - 1) / kVw;
  // Input transform, channel by channel: the band's input rows split into even /
  // odd columns once, then one pass per tile row.
  const int nrows = 2 * (ty1 - ty0) + 2;
  for (int ci = 0; ci < g.cin; ++ci) {
    const float* xc = x + (int64_t{n} * g.cin + ci) * plane;
    for (int rr = 0; rr < nrows; ++rr) {
      const int r = 2 * ty0 - 1 + rr;
      float* er = rows + int64_t{rr} * 2 * p.rowlen;
      k.deinterleave(r >= 0 && r < h ? xc + int64_t{r} * wd : nullptr, wd, p.rowlen, er,
                     er + p.rowlen);
    }
    for (int ty = ty0; ty < ty1; ++ty) {
      InputRowArgs a;
      for (int i = 0; i < 4; ++i) {
        a.e[i] = rows + int64_t{2 * (ty - ty0) + i} * 2 * p.rowlen;
        a.o[i] = a.e[i] + p.rowlen;
      }
      a.tw = p.tw;
      a.v = v + ci * p.cs + int64_t{ty - ty0} * p.tw;
      a.fstride = p.vfs;
      k.input_row(a);
    }
  }
  // 16 products [cout x cin] x [cin x tiles]: the tap kernel with a single tap.
  const int64_t mfs = p.mfs;  // M: [f][channel of group][tile]
  GemmArgs a;
  a.cin = g.cin;
  a.v_cstride = p.cs;
  a.m_cstride = p.cs;
  for (int f = 0; f < kF; ++f)
    for (int cob = cob0; cob < cob1; ++cob) {
      a.u = packed + (int64_t{f} * p.ncob + cob) * g.cin * 8;
      a.mr = std::min(8, g.cout - cob * 8);
      for (int c = 0; c < Chunks(nvec); ++c) {
        const int v0 = ChunkStart(nvec, c);
        a.nv = ChunkStart(nvec, c + 1) - v0;
        a.v = v + f * p.vfs + int64_t{v0} * kVw;
        a.m = m + f * mfs + (cob - cob0) * 8 * p.cs + int64_t{v0} * kVw;
        k.gemm(a);
      }
    }
  // Output transform with the epilogue, channel by channel, tile row by tile row.
  for (int co = cob0 * 8; co < std::min(g.cout, cob1 * 8); ++co) {
    const int64_t base = (int64_t{n} * g.cout + co) * plane;
    for (int ty = ty0; ty < ty1; ++ty) {
      OutputRowArgs o;
      o.m = m + (co - cob0 * 8) * p.cs + int64_t{ty - ty0} * p.tw;
      o.fstride = mfs;
      o.tw = p.tw;
      o.width = wd;
      o.bias = e.bias ? e.bias[co] : 0.0f;
      const bool second = 2 * ty + 1 < h;
      const int64_t r0 = base + int64_t{2 * ty} * wd;
      o.out0 = y + r0;
      o.out1 = second ? y + r0 + wd : nullptr;
      o.resid0 = e.residual ? e.residual + r0 : nullptr;
      o.resid1 = e.residual && second ? e.residual + r0 + wd : nullptr;
      o.relu = e.relu;
      k.output_row(o);
    }
  }
}

}  // namespace

void Forward(const conv::ConvGeom& g, int batch, const float* x, const float* packed,
             const conv::Epilogue& e, float* y, conv::Scratch& s) {
  if (!Applies(g)) throw common::Error("conv_winograd::Forward: not a 3x3 stride-1 pad-1 layer");
  const Plan p = MakePlan(g, batch);
  s.wino.Resize({omp_get_max_threads(), 1, 1, static_cast<int>(p.per_thread)});
  const RowKernels k = ChooseKernels();
  const int items = batch * p.nbands * p.ncg;
  float* const wino = s.wino.data();
#pragma omp parallel for schedule(dynamic, 1)
  for (int item = 0; item < items; ++item) {
    const int n = item / (p.nbands * p.ncg), band = item / p.ncg % p.nbands, cg = item % p.ncg;
    const int ty0 = band * p.band_rows, ty1 = std::min(p.th, ty0 + p.band_rows);
    const int cob0 = cg * p.cobs, cob1 = std::min(p.ncob, cob0 + p.cobs);
    RunItem(p, g, k, n, ty0, ty1, cob0, cob1, x, packed, e, y,
            wino + omp_get_thread_num() * p.per_thread);
  }
}

void ForwardPart(const conv::ConvGeom& g, const float* x, const float* packed,
                 const conv::Epilogue& e, float* y, const conv::Part& part, conv::Scratch& s) {
  if (!Applies(g))
    throw common::Error("conv_winograd::ForwardPart: not a 3x3 stride-1 pad-1 layer");
  const Plan p = MakePlan(g, 1);
  s.wino.Resize({1, 1, 1, static_cast<int>(p.per_thread)});
  const RowKernels k = ChooseKernels();
  const int ty_end = (part.row1 + 1) / 2, cob_end = (part.c1 + 7) / 8;
  for (int ty0 = part.row0 / 2; ty0 < ty_end; ty0 += p.band_rows)
    for (int cob0 = part.c0 / 8; cob0 < cob_end; cob0 += p.cobs)
      RunItem(p, g, k, 0, ty0, std::min(ty_end, ty0 + p.band_rows), cob0,
              std::min(cob_end, cob0 + p.cobs), x, packed, e, y, s.wino.data());
}

void InputRowGeneric(const InputRowArgs& a) {
  for (int tx = 0; tx < a.tw; ++tx) {
    float t[4][4];
    for (int i = 0; i < 4; ++i) {  // d B, row by row
      const float d0 = a.e[i][tx], d1 = a.o[i][tx], d2 = a.e[i][tx + 1], d3 = a.o[i][tx + 1];
      t[i][0] = d0 - d2;
      t[i][1] = d1 + d2;
      t[i][2] = d2 - d1;
      t[i][3] = d1 - d3;
    }
    for (int j = 0; j < 4; ++j) {  // B^T (d B)
      a.v[(0 + j) * a.fstride + tx] = t[0][j] - t[2][j];
      a.v[(4 + j) * a.fstride + tx] = t[1][j] + t[2][j];
      a.v[(8 + j) * a.fstride + tx] = t[2][j] - t[1][j];
      a.v[(12 + j) * a.fstride + tx] = t[1][j] - t[3][j];
    }
  }
}

void OutputRowGeneric(const OutputRowArgs& a) {
  for (int tx = 0; tx < a.tw; ++tx) {
    float r[2][4];
    for (int j = 0; j < 4; ++j) {  // A^T M
      const float m0 = a.m[j * a.fstride + tx], m1 = a.m[(4 + j) * a.fstride + tx];
      const float m2 = a.m[(8 + j) * a.fstride + tx], m3 = a.m[(12 + j) * a.fstride + tx];
      r[0][j] = m0 + m1 + m2;
      r[1][j] = m1 - m2 - m3;
    }
    for (int i = 0; i < 2; ++i) {  // (A^T M) A, then the epilogue
      float* out = i == 0 ? a.out0 : a.out1;
      if (out == nullptr) break;
      const float* res = i == 0 ? a.resid0 : a.resid1;
      const float yv[2] = {r[i][0] + r[i][1] + r[i][2], r[i][1] - r[i][2] - r[i][3]};
      for (int c = 0; c < 2 && 2 * tx + c < a.width; ++c) {
        float val = yv[c] + a.bias;
        if (res) val += res[2 * tx + c];
        if (a.relu) val = std::max(val, 0.0f);
        out[2 * tx + c] = val;
      }
    }
  }
}

}  // namespace navfeat::nn::conv_winograd
