// AVX2 row passes of the Winograd F(2x2, 3x3) convolution (nn/conv_winograd.h): eight
// tiles per vector. Compiled for AVX2 whatever the project's flags; the caller checks
// the CPU first. The operations and their order are those of the portable versions.
#pragma GCC target("avx2,fma")
#include <immintrin.h>

#include "nn/conv_winograd.h"

namespace navfeat::nn::conv_winograd {
namespace {

inline __m256i Mask(int lanes) {
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  return _mm256_cmpgt_epi32(_mm256_set1_epi32(lanes), iota);
}

// One output row (16 columns from 2 * tx) of eight tiles: interleave the even / odd
// columns, add bias and residual, ReLU, store the valid columns.
inline void StoreRow(__m256 even, __m256 odd, const OutputRowArgs& a, const float* res, float* out,
                     int x0) {
  const __m256 lo = _mm256_unpacklo_ps(even, odd), hi = _mm256_unpackhi_ps(even, odd);
  __m256 p[2] = {_mm256_permute2f128_ps(lo, hi, 0x20), _mm256_permute2f128_ps(lo, hi, 0x31)};
  const __m256 bias = _mm256_set1_ps(a.bias), zero = _mm256_setzero_ps();
  const int valid = a.width - x0;
  for (int h = 0; h < 2; ++h) {
    const int n = valid - 8 * h;
    if (n <= 0) break;
    float* o = out + x0 + 8 * h;
    __m256 x = _mm256_add_ps(p[h], bias);
    if (n >= 8) {
      if (res) x = _mm256_add_ps(x, _mm256_loadu_ps(res + x0 + 8 * h));
      if (a.relu) x = _mm256_max_ps(x, zero);
      _mm256_storeu_ps(o, x);
    } else {
      const __m256i k = Mask(n);
      if (res) x = _mm256_add_ps(x, _mm256_maskload_ps(res + x0 + 8 * h, k));
      if (a.relu) x = _mm256_max_ps(x, zero);
      _mm256_maskstore_ps(o, k, x);
    }
  }
}

// Channels [m0, m0 + MR) of a product: the inner loop of the tap kernel without its
// tap offsets and epilogue (a call here has only cin iterations).
template <int MR, int NV>
void Gemm(const GemmArgs& a, int m0) {
  __m256 acc[MR][NV];
#pragma GCC unroll 8
  for (int m = 0; m < MR; ++m)
#pragma GCC unroll 8
    for (int j = 0; j < NV; ++j) acc[m][j] = _mm256_setzero_ps();
  const float* u = a.u + m0;
  const float* v = a.v;
  for (int ci = 0; ci < a.cin; ++ci, u += 8, v += a.v_cstride) {
    __m256 x[NV];
#pragma GCC unroll 8
    for (int j = 0; j < NV; ++j) x[j] = _mm256_loadu_ps(v + 8 * j);
#pragma GCC unroll 8
    for (int m = 0; m < MR; ++m) {
      const __m256 b = _mm256_broadcast_ss(u + m);
#pragma GCC unroll 8
      for (int j = 0; j < NV; ++j) acc[m][j] = _mm256_fmadd_ps(b, x[j], acc[m][j]);
    }
  }
#pragma GCC unroll 8
  for (int m = 0; m < MR; ++m)
#pragma GCC unroll 8
    for (int j = 0; j < NV; ++j) _mm256_storeu_ps(a.m + (m0 + m) * a.m_cstride + 8 * j, acc[m][j]);
}

using GemmFn = void (*)(const GemmArgs&, int);
template <int MR>
constexpr GemmFn kGemmRow[3] = {Gemm<MR, 1>, Gemm<MR, 2>, Gemm<MR, 3>};
constexpr const GemmFn* kGemm[4] = {kGemmRow<1>, kGemmRow<2>, kGemmRow<3>, kGemmRow<4>};

}  // namespace

void GemmAvx2(const GemmArgs& a) {
  // 16 registers: 4 channels x 3 vectors per pass, 8 channels in two passes.
  const int first = a.mr > 4 ? (a.mr + 1) / 2 : a.mr;
  kGemm[first - 1][a.nv - 1](a, 0);
  if (a.mr > first) kGemm[a.mr - first - 1][a.nv - 1](a, first);
}

void DeinterleaveAvx2(const float* xr, int w, int rowlen, float* e, float* o) {
  if (xr == nullptr) {
    for (int k = 0; k < rowlen; ++k) e[k] = o[k] = 0.0f;
    return;
  }
  // Pairs (x[2k], x[2k+1]) go to o[k] and e[k+1]; sixteen at a time.
  e[0] = 0.0f;
  int k = 0;
  for (; 2 * k + 16 <= w; k += 8) {
    const __m256 a = _mm256_loadu_ps(xr + 2 * k), b = _mm256_loadu_ps(xr + 2 * k + 8);
    const __m256 ev = _mm256_shuffle_ps(a, b, 0x88), od = _mm256_shuffle_ps(a, b, 0xDD);
    _mm256_storeu_ps(o + k, _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(ev), 0xD8)));
    _mm256_storeu_ps(e + k + 1,
                     _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(od), 0xD8)));
  }
  for (; 2 * k < w; ++k) {
    o[k] = xr[2 * k];
    e[k + 1] = 2 * k + 1 < w ? xr[2 * k + 1] : 0.0f;
  }
  for (int i = k; i < rowlen; ++i) o[i] = 0.0f;
  for (int i = k + 1; i < rowlen; ++i) e[i] = 0.0f;
}

void InputRowAvx2(const InputRowArgs& a) {
  const int64_t fs = a.fstride;
  for (int tx = 0; tx < a.tw; tx += 8) {
    __m256 t[4][4];
    for (int i = 0; i < 4; ++i) {  // d B, row by row
      const __m256 d0 = _mm256_loadu_ps(a.e[i] + tx), d1 = _mm256_loadu_ps(a.o[i] + tx);
      const __m256 d2 = _mm256_loadu_ps(a.e[i] + tx + 1), d3 = _mm256_loadu_ps(a.o[i] + tx + 1);
      t[i][0] = _mm256_sub_ps(d0, d2);
      t[i][1] = _mm256_add_ps(d1, d2);
      t[i][2] = _mm256_sub_ps(d2, d1);
      t[i][3] = _mm256_sub_ps(d1, d3);
    }
    float* v = a.v + tx;
    for (int j = 0; j < 4; ++j) {  // B^T (d B)
      _mm256_storeu_ps(v + (0 + j) * fs, _mm256_sub_ps(t[0][j], t[2][j]));
      _mm256_storeu_ps(v + (4 + j) * fs, _mm256_add_ps(t[1][j], t[2][j]));
      _mm256_storeu_ps(v + (8 + j) * fs, _mm256_sub_ps(t[2][j], t[1][j]));
      _mm256_storeu_ps(v + (12 + j) * fs, _mm256_sub_ps(t[1][j], t[3][j]));
    }
  }
}

void OutputRowAvx2(const OutputRowArgs& a) {
  const int64_t fs = a.fstride;
  for (int tx = 0; tx < a.tw; tx += 8) {
    const float* m = a.m + tx;
    __m256 r[2][4];
    for (int j = 0; j < 4; ++j) {  // A^T M
      const __m256 m0 = _mm256_loadu_ps(m + j * fs), m1 = _mm256_loadu_ps(m + (4 + j) * fs);
      const __m256 m2 = _mm256_loadu_ps(m + (8 + j) * fs), m3 = _mm256_loadu_ps(m + (12 + j) * fs);
      r[0][j] = _mm256_add_ps(_mm256_add_ps(m0, m1), m2);
      r[1][j] = _mm256_sub_ps(_mm256_sub_ps(m1, m2), m3);
    }
    for (int i = 0; i < 2; ++i) {  // (A^T M) A, then the epilogue
      float* out = i == 0 ? a.out0 : a.out1;
      if (out == nullptr) break;
      const __m256 even = _mm256_add_ps(_mm256_add_ps(r[i][0], r[i][1]), r[i][2]);
      const __m256 odd = _mm256_sub_ps(_mm256_sub_ps(r[i][1], r[i][2]), r[i][3]);
      StoreRow(even, odd, a, i == 0 ? a.resid0 : a.resid1, out, 2 * tx);
    }
  }
}

}  // namespace navfeat::nn::conv_winograd
