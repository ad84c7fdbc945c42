// The two inner kernels of the convolution engine (nn/conv.h), with the register
// blocking that makes them fast; everything else (padding, strides, transposition,
// threading) is done by the caller through pointers, strides and tap lists.
//
// ForwardBlock, a direct "tap" convolution: for up to 8 output channels m and up to 3
// vectors j of 16 output pixels,
//   out[m][j] = sum_{ci < cin} sum_{t < ntaps} w[(ci*ntaps + t)*8 + m] *
//               src[ci*src_cstride + tap_off[t] + j*src_vstride + lane]
// then + out (accumulate), + bias[m], + resid, max(0, .) (relu), stored on the first
// lanes[j] lanes. The caller lays the source out (zero padded, split into stride phases)
// so that every tap is a contiguous run of 16 floats.
//
// WeightsBlock, the weight-gradient dot products: for up to 8 channels m and 3 sources t,
//   out[m*out_ld + t] += sum_{y < rows, x < wo} dy[m][y*dy_rstride + x] * src[t][y*src_rstride + x]
//
// Three implementations, chosen at run time from the CPU whatever the compiler flags:
// AVX-512 (16-float vectors), AVX2 + FMA (8-float vectors) and a portable one that is
// also the reference in the tests. VectorWidth() is the lanes per vector the caller
// must block by (16 for AVX-512 and the portable path, 8 for AVX2).
#ifndef NAVFEAT_NN_CONV_KERNELS_H_
#define NAVFEAT_NN_CONV_KERNELS_H_

#include <cstdint>

namespace navfeat::nn::conv_kernels {

struct BlockArgs {
  const float* w = nullptr;
  const float* src = nullptr;
  int64_t src_cstride = 0;
  const int* tap_off = nullptr;
  int cin = 0;
  int ntaps = 0;
  int64_t src_vstride = 16;
  float* out = nullptr;
  int64_t out_cstride = 0;
  int64_t out_vstride = 16;
  int mr = 8;                    // output channels, 1..8
  int nv = 1;                    // vectors, 1..3
  int lanes[3] = {16, 16, 16};   // valid lanes of each vector, <= VectorWidth()
  const float* bias = nullptr;   // bias[m], or null
  const float* resid = nullptr;  // same offsets as out, or null
  bool relu = false;
  bool accumulate = false;
};

struct WeightsArgs {
  const float* dy[8] = {};
  const float* src[3] = {};
  int mr = 8;  // 1..8
  int nt = 3;  // 1..3
  int rows = 0;
  int wo = 0;
  int64_t dy_rstride = 0;
  int64_t src_rstride = 0;
  float* out = nullptr;
  int64_t out_ld = 0;
};

void ForwardBlock(const BlockArgs& a);
void WeightsBlock(const WeightsArgs& a);

enum class Path { kGeneric = 0, kAvx2 = 1, kAvx512 = 2 };
// The implementation in use: the best the CPU supports, unless forced to the portable
// one (tests compare both; NAVFEAT_NN_GENERIC=1 in the environment also forces it).
Path ActivePath();
const char* PathName();
int VectorWidth();
void ForceGeneric(bool generic);

// Portable implementations, always available.
void ForwardBlockGeneric(const BlockArgs& a);
void WeightsBlockGeneric(const WeightsArgs& a);
// AVX-512 implementations (nn/conv_kernels_avx512.cc); call only if the CPU has it.
void ForwardBlockAvx512(const BlockArgs& a);
void WeightsBlockAvx512(const WeightsArgs& a);
// AVX2 + FMA implementations (nn/conv_kernels_avx2.cc); lanes[j] <= 8.
void ForwardBlockAvx2(const BlockArgs& a);
void WeightsBlockAvx2(const WeightsArgs& a);

}  // namespace navfeat::nn::conv_kernels

#endif  // NAVFEAT_NN_CONV_KERNELS_H_
