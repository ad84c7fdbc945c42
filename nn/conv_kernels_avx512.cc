// AVX-512 versions of nn/conv_kernels.h, compiled for AVX-512 whatever the project's
// flags (the caller checks the CPU first). Only <immintrin.h> and our own plain header
// are included, so no inline library function is compiled here with AVX-512 and then
// picked by the linker for code that runs on other CPUs.
#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw,fma,avx2")
#include <immintrin.h>

#include "nn/conv_kernels.h"

namespace navfeat::nn::conv_kernels {
namespace {

inline __mmask16 Mask(int lanes) {
  return lanes >= 16 ? __mmask16(0xFFFF) : __mmask16((1u << lanes) - 1u);
}

// Horizontal sum in a fixed order (the library's reduce intrinsic warns in GCC 12).
inline float HSum(__m512 v) {
  alignas(64) float t[16];
  _mm512_store_ps(t, v);
  float s = 0.0f;
  for (float x : t) s += x;
  return s;
}

template <int MR, int NV>
void Forward(const BlockArgs& a) {
  __m512 acc[MR][NV];
#pragma GCC unroll 8
  for (int m = 0; m < MR; ++m)
#pragma GCC unroll 8
    for (int j = 0; j < NV; ++j) acc[m][j] = _mm512_setzero_ps();
  const float* w = a.w;
  const int ntaps = a.ntaps;
  const int64_t vs = a.src_vstride;
  for (int ci = 0; ci < a.cin; ++ci) {
    const float* s = a.src + ci * a.src_cstride;
    for (int t = 0; t < ntaps; ++t, w += 8) {
      const float* st = s + a.tap_off[t];
      __m512 v[NV];
#pragma GCC unroll 8
      for (int j = 0; j < NV; ++j) v[j] = _mm512_loadu_ps(st + j * vs);
#pragma GCC unroll 8
      for (int m = 0; m < MR; ++m) {
        const __m512 b = _mm512_set1_ps(w[m]);
#pragma GCC unroll 8
        for (int j = 0; j < NV; ++j) acc[m][j] = _mm512_fmadd_ps(b, v[j], acc[m][j]);
      }
    }
  }
  const __m512 zero = _mm512_setzero_ps();
#pragma GCC unroll 8
  for (int j = 0; j < NV; ++j) {
    const __mmask16 k = Mask(a.lanes[j]);
#pragma GCC unroll 8
    for (int m = 0; m < MR; ++m) {
      const int64_t off = m * a.out_cstride + j * a.out_vstride;
      float* o = a.out + off;
      __m512 x = acc[m][j];
      if (a.accumulate) x = _mm512_add_ps(x, _mm512_maskz_loadu_ps(k, o));
      if (a.bias) x = _mm512_add_ps(x, _mm512_set1_ps(a.bias[m]));
      if (a.resid) x = _mm512_add_ps(x, _mm512_maskz_loadu_ps(k, a.resid + off));
      if (a.relu)
        x = _mm512_maskz_max_ps(__mmask16(0xFFFF), x, zero);  // (no undefined-value warning)
      _mm512_mask_storeu_ps(o, k, x);
    }
  }
}

template <int MR, int NT>
void Weights(const WeightsArgs& a) {
  __m512 acc[MR][NT];
#pragma GCC unroll 8
  for (int m = 0; m < MR; ++m)
#pragma GCC unroll 8
    for (int t = 0; t < NT; ++t) acc[m][t] = _mm512_setzero_ps();
  const int full = a.wo / 16 * 16;
  const __mmask16 tail = Mask(a.wo - full);
  for (int y = 0; y < a.rows; ++y) {
    const float* d[MR];
    const float* s[NT];
#pragma GCC unroll 8
    for (int m = 0; m < MR; ++m) d[m] = a.dy[m] + y * a.dy_rstride;
#pragma GCC unroll 8
    for (int t = 0; t < NT; ++t) s[t] = a.src[t] + y * a.src_rstride;
    for (int x = 0; x < full; x += 16) {
      __m512 v[NT];
#pragma GCC unroll 8
      for (int t = 0; t < NT; ++t) v[t] = _mm512_loadu_ps(s[t] + x);
#pragma GCC unroll 8
      for (int m = 0; m < MR; ++m) {
        const __m512 g = _mm512_loadu_ps(d[m] + x);
#pragma GCC unroll 8
        for (int t = 0; t < NT; ++t) acc[m][t] = _mm512_fmadd_ps(g, v[t], acc[m][t]);
      }
    }
    if (full < a.wo) {
      __m512 v[NT];
#pragma GCC unroll 8
      for (int t = 0; t < NT; ++t) v[t] = _mm512_maskz_loadu_ps(tail, s[t] + full);
#pragma GCC unroll 8
      for (int m = 0; m < MR; ++m) {
        const __m512 g = _mm512_maskz_loadu_ps(tail, d[m] + full);
#pragma GCC unroll 8
        for (int t = 0; t < NT; ++t) acc[m][t] = _mm512_fmadd_ps(g, v[t], acc[m][t]);
      }
    }
  }
#pragma GCC unroll 8
  for (int m = 0; m < MR; ++m)
#pragma GCC unroll 8
    for (int t = 0; t < NT; ++t) a.out[m * a.out_ld + t] += HSum(acc[m][t]);
}

using ForwardFn = void (*)(const BlockArgs&);
using WeightsFn = void (*)(const WeightsArgs&);

template <int MR>
constexpr ForwardFn kForwardRow[3] = {Forward<MR, 1>, Forward<MR, 2>, Forward<MR, 3>};
constexpr const ForwardFn* kForward[8] = {kForwardRow<1>, kForwardRow<2>, kForwardRow<3>,
                                          kForwardRow<4>, kForwardRow<5>, kForwardRow<6>,
                                          kForwardRow<7>, kForwardRow<8>};
template <int MR>
constexpr WeightsFn kWeightsRow[3] = {Weights<MR, 1>, Weights<MR, 2>, Weights<MR, 3>};
constexpr const WeightsFn* kWeights[8] = {kWeightsRow<1>, kWeightsRow<2>, kWeightsRow<3>,
                                          kWeightsRow<4>, kWeightsRow<5>, kWeightsRow<6>,
                                          kWeightsRow<7>, kWeightsRow<8>};

}  // namespace

void ForwardBlockAvx512(const BlockArgs& a) { kForward[a.mr - 1][a.nv - 1](a); }
void WeightsBlockAvx512(const WeightsArgs& a) { kWeights[a.mr - 1][a.nt - 1](a); }

}  // namespace navfeat::nn::conv_kernels
