// AVX2 + FMA versions of nn/conv_kernels.h (8-float vectors, 16 registers: blocks of
// up to 4 output channels x 3 vectors, larger requests split in two). Compiled for AVX2
// whatever the project's flags; the caller checks the CPU first. Only <immintrin.h> and
// our plain header are included (no inline library code compiled for AVX2 here).
#pragma GCC target("avx2,fma")
#include <immintrin.h>

#include "nn/conv_kernels.h"

namespace navfeat::nn::conv_kernels {
namespace {

inline __m256i Mask(int lanes) {
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  return _mm256_cmpgt_epi32(_mm256_set1_epi32(lanes), iota);
}

inline float HSum(__m256 v) {
  const __m128 b = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
  const __m128 c = _mm_add_ps(b, _mm_movehl_ps(b, b));
  return _mm_cvtss_f32(_mm_add_ss(c, _mm_shuffle_ps(c, c, 1)));
}

// Rows [m0, m0 + MR) of the request.
template <int MR, int NV>
void Forward(const BlockArgs& a, int m0) {
  __m256 acc[MR][NV];
#pragma GCC unroll 8
  for (int m = 0; m < MR; ++m)
#pragma GCC unroll 8
    for (int j = 0; j < NV; ++j) acc[m][j] = _mm256_setzero_ps();
  const float* w = a.w + m0;
  const int ntaps = a.ntaps;
  const int64_t vs = a.src_vstride;
  for (int ci = 0; ci < a.cin; ++ci) {
    const float* s = a.src + ci * a.src_cstride;
    for (int t = 0; t < ntaps; ++t, w += 8) {
      const float* st = s + a.tap_off[t];
      __m256 v[NV];
#pragma GCC unroll 8
      for (int j = 0; j < NV; ++j) v[j] = _mm256_loadu_ps(st + j * vs);
#pragma GCC unroll 8
      for (int m = 0; m < MR; ++m) {
        const __m256 b = _mm256_broadcast_ss(w + m);
#pragma GCC unroll 8
        for (int j = 0; j < NV; ++j) acc[m][j] = _mm256_fmadd_ps(b, v[j], acc[m][j]);
      }
    }
  }
  const __m256 zero = _mm256_setzero_ps();
#pragma GCC unroll 8
  for (int j = 0; j < NV; ++j) {
    const __m256i k = Mask(a.lanes[j]);
    const bool full = a.lanes[j] == 8;
#pragma GCC unroll 8
    for (int m = 0; m < MR; ++m) {
      const int64_t off = (m0 + m) * a.out_cstride + j * a.out_vstride;
      float* o = a.out + off;
      __m256 x = acc[m][j];
      // Masked loads / stores only for partial vectors: a masked store costs about
      // three plain ones here (~12 cycles), a noticeable part of a short call.
      if (full) {
        if (a.accumulate) x = _mm256_add_ps(x, _mm256_loadu_ps(o));
        if (a.bias) x = _mm256_add_ps(x, _mm256_set1_ps(a.bias[m0 + m]));
        if (a.resid) x = _mm256_add_ps(x, _mm256_loadu_ps(a.resid + off));
        if (a.relu) x = _mm256_max_ps(x, zero);
        _mm256_storeu_ps(o, x);
        continue;
      }
      if (a.accumulate) x = _mm256_add_ps(x, _mm256_maskload_ps(o, k));
      if (a.bias) x = _mm256_add_ps(x, _mm256_set1_ps(a.bias[m0 + m]));
      if (a.resid) x = _mm256_add_ps(x, _mm256_maskload_ps(a.resid + off, k));
      if (a.relu) x = _mm256_max_ps(x, zero);
      _mm256_maskstore_ps(o, k, x);
    }
  }
}

template <int MR, int NT>
void Weights(const WeightsArgs& a, int m0) {
  __m256 acc[MR][NT];
#pragma GCC unroll 8
  for (int m = 0; m < MR; ++m)
#pragma GCC unroll 8
    for (int t = 0; t < NT; ++t) acc[m][t] = _mm256_setzero_ps();
  const int full = a.wo / 8 * 8;
  const __m256i tail = Mask(a.wo - full);
  for (int y = 0; y < a.rows; ++y) {
    const float* d[MR];
    const float* s[NT];
#pragma GCC unroll 8
    for (int m = 0; m < MR; ++m) d[m] = a.dy[m0 + m] + y * a.dy_rstride;
#pragma GCC unroll 8
    for (int t = 0; t < NT; ++t) s[t] = a.src[t] + y * a.src_rstride;
    for (int x = 0; x < full; x += 8) {
      __m256 v[NT];
#pragma GCC unroll 8
      for (int t = 0; t < NT; ++t) v[t] = _mm256_loadu_ps(s[t] + x);
#pragma GCC unroll 8
      for (int m = 0; m < MR; ++m) {
        const __m256 g = _mm256_loadu_ps(d[m] + x);
#pragma GCC unroll 8
        for (int t = 0; t < NT; ++t) acc[m][t] = _mm256_fmadd_ps(g, v[t], acc[m][t]);
      }
    }
    if (full < a.wo) {
      __m256 v[NT];
#pragma GCC unroll 8
      for (int t = 0; t < NT; ++t) v[t] = _mm256_maskload_ps(s[t] + full, tail);
#pragma GCC unroll 8
      for (int m = 0; m < MR; ++m) {
        const __m256 g = _mm256_maskload_ps(d[m] + full, tail);
#pragma GCC unroll 8
        for (int t = 0; t < NT; ++t) acc[m][t] = _mm256_fmadd_ps(g, v[t], acc[m][t]);
      }
    }
  }
#pragma GCC unroll 8
  for (int m = 0; m < MR; ++m)
#pragma GCC unroll 8
    for (int t = 0; t < NT; ++t) a.out[(m0 + m) * a.out_ld + t] += HSum(acc[m][t]);
}

using ForwardFn = void (*)(const BlockArgs&, int);
using WeightsFn = void (*)(const WeightsArgs&, int);

template <int MR>
constexpr ForwardFn kForwardRow[3] = {Forward<MR, 1>, Forward<MR, 2>, Forward<MR, 3>};
constexpr const ForwardFn* kForward[4] = {kForwardRow<1>, kForwardRow<2>, kForwardRow<3>,
                                          kForwardRow<4>};
template <int MR>
constexpr WeightsFn kWeightsRow[3] = {Weights<MR, 1>, Weights<MR, 2>, Weights<MR, 3>};
constexpr const WeightsFn* kWeights[4] = {kWeightsRow<1>, kWeightsRow<2>, kWeightsRow<3>,
                                          kWeightsRow<4>};

}  // namespace

void ForwardBlockAvx2(const BlockArgs& a) {
  // Split rows in halves of at most 4 (6 + 2 would leave the second call short).
  const int first = a.mr > 4 ? (a.mr + 1) / 2 : a.mr;
  kForward[first - 1][a.nv - 1](a, 0);
  if (a.mr > first) kForward[a.mr - first - 1][a.nv - 1](a, first);
}

void WeightsBlockAvx2(const WeightsArgs& a) {
  const int first = a.mr > 4 ? (a.mr + 1) / 2 : a.mr;
  kWeights[first - 1][a.nt - 1](a, 0);
  if (a.mr > first) kWeights[a.mr - first - 1][a.nt - 1](a, first);
}

}  // namespace navfeat::nn::conv_kernels
