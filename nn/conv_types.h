// The plain types the convolution kernels share: a layer's geometry, what the forward
// kernel adds after the sum (epilogue), the part of an output one thread computes, the fused
// shortcut of a downsampling block, and the scratch buffers reused across calls. Kept apart
// from nn/conv.h so the kernels (conv_small, conv_winograd, conv_layout) and the tape
// take their buffers without including the convolution they are part of.
//
// Weights are [cout][cin][k][k]; x is [batch][cin][h][w]; y is [batch][cout][ho][wo].
#ifndef NAVFEAT_NN_CONV_TYPES_H_
#define NAVFEAT_NN_CONV_TYPES_H_

#include <cstdint>
#include <vector>

#include "nn/tensor.h"

namespace navfeat::nn::conv {

struct ConvGeom {
  int cin = 1, cout = 1, k = 3, stride = 1, pad = 0, h = 1, w = 1;
  int ho() const { return (h + 2 * pad - k) / stride + 1; }
  int wo() const { return (w + 2 * pad - k) / stride + 1; }
  // Multiply-adds of one sample's forward pass.
  int64_t Macs() const { return int64_t{cout} * cin * k * k * ho() * wo(); }
};

// What the forward kernel adds after the convolution: per-channel bias, a residual
// tensor of the output's shape, then ReLU (the folded batch norm of inference).
struct Epilogue {
  const float* bias = nullptr;
  const float* residual = nullptr;
  bool relu = false;
};

// The part of a batch-1 convolution's output one thread computes on its own (ForwardPart):
// output rows [row0, row1) of output channels [c0, c1). Row parts of a Winograd layer start
// on an even row; channel parts start and end on multiples of 16 (or at cout).
struct Part {
  int row0 = 0, row1 = 0, c0 = 0, c1 = 0;
};

// A block of output pixels handled by one kernel call (internal, exposed for scratch).
struct Block {
  int64_t out_off, src_off, out_vstride, src_vstride;
  int nv;
  int lanes[3];
};

// Buffers reused across calls (and across layers): allocate once per model.
struct Scratch {
  Tensor q, d, dp, dext, packed, partial, zeros;
  std::vector<Block> blocks;
  std::vector<int> taps;
  // Input gradient: per stride phase, where its taps and weights start, its blocks.
  std::vector<int> phase_taps;
  std::vector<int64_t> phase_woff;
  std::vector<std::vector<Block>> phase_blocks;
  // Winograd forward (nn/conv_winograd.h): per-thread transform buffers.
  Tensor wino;
  // Small-plane forward (nn/conv_small.h): per-thread im2col and output slabs.
  Tensor small;
};

// A downsampling block's 1x1 pad-0 shortcut, computed with its first convolution (3x3,
// pad 1, same stride, input and channels) in the same pass over the input: the shortcut's
// pixel is the centre tap of the 3x3 window. Weights packed for the same kernel
// (nn/conv.h: FusesShortcut, ForwardWithShortcut).
struct Shortcut {
  const float* packed = nullptr;
  Epilogue e;
  float* y = nullptr;
};

}  // namespace navfeat::nn::conv

#endif  // NAVFEAT_NN_CONV_TYPES_H_
