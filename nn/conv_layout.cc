#include "nn/conv_layout.h"

#include <omp.h>

#include <algorithm>
#include <cstring>

namespace navfeat::nn::conv {

namespace ck = conv_kernels;

Layout MakeLayout(const ConvGeom& g) {
  Layout l;
  l.s = g.stride;
  l.np = std::min(g.stride, g.k);
  l.direct = g.stride == 1 && g.pad == 0;
  if (l.direct) {
    l.qh = g.h;
    l.qw = g.w;
  } else {
    l.qh = (g.h + 2 * g.pad + l.s - 1) / l.s;
    l.qw = (g.w + 2 * g.pad + l.s - 1) / l.s;
  }
  // A padded plane stride: phase planes of 2^k floats would all map to the same L1
  // sets (the 32 x 32 phases of a stride-2 layer on 61 x 61 thrash without it).
  l.plane = int64_t{l.qh} * l.qw + (l.direct ? 0 : 16);
  l.cstride = l.np * l.np * l.plane;
  l.sstride = g.cin * l.cstride;
  return l;
}

int TapOffset(const Layout& l, int ky, int kx) {
  return static_cast<int>(((ky % l.s) * l.np + kx % l.s) * l.plane + (ky / l.s) * l.qw + kx / l.s);
}

// Phase rows [u0, u1) of plane idx (sample * cin + channel) of Q; with u0 == 0 also the
// plane's stride padding.
void FillPlaneRows(const ConvGeom& g, const Layout& l, const float* x, float* q, int64_t idx,
                   int u0, int u1) {
  const int h = g.h, w = g.w, p = g.pad, st = l.s, np = l.np, qh = l.qh, qw = l.qw;
  const float* src = x + idx * h * w;
  for (int py = 0; py < np; ++py) {
    for (int px = 0; px < np; ++px) {
      float* dst = q + idx * l.cstride + (py * np + px) * l.plane;
      if (u0 == 0) std::fill(dst + int64_t{qh} * qw, dst + l.plane, 0.0f);  // stride padding
      // Columns v with 0 <= v*st + px - p < w read the input; zero margins.
      const int off = px - p;
      const int lo = std::min(qw, std::max(0, (-off + st - 1) / st));
      const int last = w - 1 - off;  // v*st <= last
      const int hi = last < 0 ? lo : std::max(lo, std::min(qw, last / st + 1));
      for (int u = u0; u < u1; ++u) {
        float* row = dst + int64_t{u} * qw;
        const int y = u * st + py - p;
        if (y < 0 || y >= h) {
          std::memset(row, 0, sizeof(float) * qw);
          continue;
        }
        const float* srow = src + int64_t{y} * w;
        std::fill(row, row + lo, 0.0f);
        if (st == 1) {
          std::copy(srow + lo + off, srow + hi + off, row + lo);
        } else if (st == 2) {
          for (int v = lo; v < hi; ++v) row[v] = srow[2 * v + off];  // vectorised
        } else {
          for (int v = lo; v < hi; ++v) row[v] = srow[v * st + off];
        }
        std::fill(row + hi, row + qw, 0.0f);
      }
    }
  }
}

// Q[n][ci][py][px][u][v] = Xpad[n][ci][u*s+py][v*s+px]; every element written (reused
// buffers hold another layer's data).
const float* PrepareInput(const ConvGeom& g, const Layout& l, int batch, const float* x,
                          Scratch& s) {
  if (l.direct) return x;
  s.q.Resize({batch, g.cin, 1, static_cast<int>(l.cstride)});
  float* q = s.q.data();
  const int qh = l.qh;
  // Items of whole planes, or of row chunks when there are few planes (a batch-1 input of
  // one channel, the first layer, still splits across threads). Per-row items cost more
  // in index arithmetic than the copy (76 of 425 us on a 32-channel 40 x 40 layer).
  const int planes = batch * g.cin, threads = omp_get_max_threads();
  const int chunks = planes >= 4 * threads ? 1 : std::min(qh, (4 * threads + planes - 1) / planes);
#pragma omp parallel for schedule(static)
  for (int item = 0; item < planes * chunks; ++item) {
    const int chunk = item % chunks;
    FillPlaneRows(g, l, x, q, item / chunks, qh * chunk / chunks, qh * (chunk + 1) / chunks);
  }
  return q;
}

const float* PrepareInputRows(const ConvGeom& g, const Layout& l, const float* x, int u0, int u1,
                              Scratch& s) {
  if (l.direct) return x;
  s.q.Resize({1, g.cin, 1, static_cast<int>(l.cstride)});
  for (int ci = 0; ci < g.cin; ++ci) FillPlaneRows(g, l, x, s.q.data(), ci, u0, u1);
  return s.q.data();
}

void BuildBlocks(int rows, int cols, int64_t out_rstride, int64_t src_rstride,
                 std::vector<Block>& blocks) {
  blocks.clear();
  const int vw = ck::VectorWidth();
  if (cols > vw) {
    const int nvec = (cols + vw - 1) / vw;
    const int nchunks = (nvec + 2) / 3;
    for (int r = 0; r < rows; ++r) {
      int start = 0;
      for (int c = 0; c < nchunks; ++c) {
        Block b;
        b.nv = nvec / nchunks + (c < nvec % nchunks ? 1 : 0);
        const int x0 = start * vw;
        for (int j = 0; j < 3; ++j) b.lanes[j] = std::clamp(cols - (x0 + vw * j), 0, vw);
        b.out_off = r * out_rstride + x0;
        b.src_off = r * src_rstride + x0;
        b.out_vstride = vw;
        b.src_vstride = vw;
        blocks.push_back(b);
        start += b.nv;
      }
    }
  } else {
    for (int r0 = 0; r0 < rows; r0 += 3) {
      Block b;
      b.nv = std::min(3, rows - r0);
      for (int j = 0; j < 3; ++j) b.lanes[j] = cols;
      b.out_off = r0 * out_rstride;
      b.src_off = r0 * src_rstride;
      b.out_vstride = out_rstride;
      b.src_vstride = src_rstride;
      blocks.push_back(b);
    }
  }
}

int Ranges(int batch, int nblocks) {
  const int threads = omp_get_max_threads();
  return std::clamp((8 * threads + batch - 1) / batch, 1, std::max(1, nblocks));
}

void SetBlock(const Block& b, ck::BlockArgs& a) {
  a.src_vstride = b.src_vstride;
  a.out_vstride = b.out_vstride;
  a.nv = b.nv;
  for (int j = 0; j < 3; ++j) a.lanes[j] = b.lanes[j];
}

}  // namespace navfeat::nn::conv
