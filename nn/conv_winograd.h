// Winograd F(2x2, 3x3) convolution (Lavin & Gray, "Fast Algorithms for Convolutional
// Neural Networks", 2016) for the 3x3, stride-1, pad-1 layers of the forward pass:
//   Y = A^T [ (G g G^T) .* (B^T d B) ] A
// per 2x2 output tile (4x4 input patch d, 3x3 kernel g), with
//   B^T = [1 0 -1 0; 0 1 1 0; 0 -1 1 0; 0 1 0 -1],  G = [1 0 0; .5 .5 .5; .5 -.5 .5; 0 0 1],
//   A^T = [1 1 1 0; 0 1 -1 -1].
// 16 multiplies per tile and channel pair instead of 36 (2.25x fewer). The 16 products
// of all channels are 16 independent [cout x cin] x [cin x tiles] products, run through
// the tap kernel (nn/conv_kernels.h) with one tap; the transforms are AVX2 (or
// portable) passes over rows of tiles; bias, residual and ReLU are fused into the
// output transform. Work is cut into bands of tile rows (and groups of output
// channels) fixed by the geometry alone; every output value is computed by the same
// operations in the same order whatever the thread count: results are the same bytes.
//
// Coordinates: NCHW as nn/conv.h; tile (ty, tx) covers output rows 2ty, 2ty+1 and
// columns 2tx, 2tx+1 and reads input rows 2ty-1 .. 2ty+2 (zero outside the image).
// Float error: the transforms add at most 4 (input) / 9 (output) terms of the input
// or product magnitude; tests bound |Y - Y_direct| by 1e-5 * sum |w| |x| + 1e-6.
#ifndef NAVFEAT_NN_CONV_WINOGRAD_H_
#define NAVFEAT_NN_CONV_WINOGRAD_H_

#include <cstdint>

#include "nn/conv_types.h"

namespace navfeat::nn::conv_winograd {

// The layers this handles: 3x3 kernel, stride 1, padding 1.
bool Applies(const conv::ConvGeom& g);
// Applies and faster than the direct kernels (measured: on 10 x 10 planes, 128 channels,
// 1.4x the small-plane kernel; not on 8 x 8 or 5 x 5, where a plane's tiles fill only
// two or one vectors; docs/nn.md).
bool Worthwhile(const conv::ConvGeom& g);

// U = G g G^T for every (cout, cin) pair, packed as [16][cout / 8][cin][8] (channel
// blocks of 8 padded with zeros), computed in double.
void Pack(const conv::ConvGeom& g, const float* w, Tensor* packed);

// y = conv(x, w) with the epilogue of conv::Forward (bias, residual, ReLU); packed from
// Pack(). Scratch s holds per-thread buffers (reused across calls and layers).
void Forward(const conv::ConvGeom& g, int batch, const float* x, const float* packed,
             const conv::Epilogue& e, float* y, conv::Scratch& s);

// Forward at batch 1 for one part of the output (conv::ForwardPart), on the calling thread.
void ForwardPart(const conv::ConvGeom& g, const float* x, const float* packed,
                 const conv::Epilogue& e, float* y, const conv::Part& part, conv::Scratch& s);

// Row passes (internal; AVX2 in conv_winograd_avx2.cc, portable in conv_winograd.cc).
// Input: e[i] / o[i] are input row 2ty-1+i of the zero-padded input split into even /
// odd padded columns (e[i][k] = xpad[2k], o[i][k] = xpad[2k+1], xpad column c = input
// column c-1), readable up to index tw + 8. Writes the 16 transformed values of tiles
// tx < tw at v[f * fstride + tx] (may write up to 7 floats past tw of each f).
struct InputRowArgs {
  const float* e[4];
  const float* o[4];
  int tw;
  float* v;
  int64_t fstride;
};
// Output: m[f * fstride + tx] the 16 products of tiles tx < tw (readable up to tw + 8);
// writes output rows out0 (2ty) and, if not null, out1 (2ty+1), columns < width, with
// + bias, + resid0 / resid1 (same layout as the outputs, or null), then ReLU.
struct OutputRowArgs {
  const float* m;
  int64_t fstride;
  int tw, width;
  float bias;
  const float* resid0;
  const float* resid1;
  float* out0;
  float* out1;
  bool relu;
};
// The 16 products for one transformed value f: m[co][t] = sum_ci u[ci][co] v[ci][t] for
// mr <= 8 channels (u: [cin][8]) and nv <= 3 vectors of 8 tiles (v, m: rows cstride apart).
struct GemmArgs {
  const float* u;
  const float* v;
  int cin;
  int64_t v_cstride;
  float* m;
  int64_t m_cstride;
  int mr, nv;
};
void GemmAvx2(const GemmArgs& a);
// e / o rows of Deinterleave (see InputRowArgs) from input row xr of width w (null: a
// row outside the image), zero up to rowlen.
void DeinterleaveGeneric(const float* xr, int w, int rowlen, float* e, float* o);
void DeinterleaveAvx2(const float* xr, int w, int rowlen, float* e, float* o);
void InputRowGeneric(const InputRowArgs& a);
void OutputRowGeneric(const OutputRowArgs& a);
void InputRowAvx2(const InputRowArgs& a);
void OutputRowAvx2(const OutputRowArgs& a);

}  // namespace navfeat::nn::conv_winograd

#endif  // NAVFEAT_NN_CONV_WINOGRAD_H_
