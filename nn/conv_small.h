// Direct convolution for small output planes, vectorised over output channels.
//
// The tap kernel of nn/conv.cc puts output pixels of one row in its vector lanes; on
// a 10-wide plane a row fills 10 of 16 lanes, on a 5-wide plane 5 of 8, so the late
// layers of the 160 px network (128 channels on 10 x 10 and 5 x 5 planes) ran at about
// half the FMA rate of the early ones. Here the roles are swapped: for a block of up to 8
// output pixels (flattened row-major, across row ends), the input patches are gathered
// into an im2col slab P[cin * k * k][8] and multiplied by the weights packed as
// [cin * k * k][cout_pad], output channels in the vector lanes:
//   tmp[m][co] = sum_j P[j][m] * W[j][co]       (conv_kernels::ForwardBlock, one tap)
// then bias, residual and ReLU are applied while tmp is written back to NCHW.
// Any kernel size, stride and padding. Work items are (sample, pixel block); every output
// value is computed by the same operations in the same order whatever the thread count.
//
// Coordinates: NCHW as nn/conv.h; pixel p of an output plane is (p / wo, p % wo).
#ifndef NAVFEAT_NN_CONV_SMALL_H_
#define NAVFEAT_NN_CONV_SMALL_H_

#include "nn/conv_types.h"

namespace navfeat::nn::conv_small {

// Output rows that fill less than 70 % of the row kernel's vector lanes (10 or 5 wide
// with 8-float AVX2 vectors; not 8 or 20), and at least 16 output channels: measured
// faster there, slower on full rows (docs/nn.md).
bool Worthwhile(const conv::ConvGeom& g);

// W[(ci * k + ky) * k + kx][co] = w[co][ci][ky][kx], co padded with zeros to a multiple
// of 16 (a whole number of vectors on every kernel path).
void Pack(const conv::ConvGeom& g, const float* w, Tensor* packed);

// y = conv(x, w) with the epilogue of conv::Forward (bias, residual, ReLU); packed from
// Pack(). Scratch s holds per-thread slabs (reused across calls and layers). With sc (a
// 3x3 pad-1 g, conv::FusesShortcut), also its 1x1 shortcut, packed by Pack() for it.
void Forward(const conv::ConvGeom& g, int batch, const float* x, const float* packed,
             const conv::Epilogue& e, float* y, conv::Scratch& s,
             const conv::Shortcut* sc = nullptr);

// Forward at batch 1 for one part of the output (conv::ForwardPart), on the calling thread.
void ForwardPart(const conv::ConvGeom& g, const float* x, const float* packed,
                 const conv::Epilogue& e, float* y, const conv::Shortcut* sc,
                 const conv::Part& part, conv::Scratch& s);

}  // namespace navfeat::nn::conv_small

#endif  // NAVFEAT_NN_CONV_SMALL_H_
