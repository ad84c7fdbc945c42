// 2D convolution (cross-correlation, as torch.nn.functional.conv2d) on NCHW float32
// tensors: forward, gradient with respect to the input, gradient with respect to the
// weights — all three through the direct "tap" kernels of nn/conv_kernels.h.
//
// Method. The input is zero padded and split into its stride phases once per call
// (Q[ci][py][px][u][v] = Xpad[ci][u*s+py][v*s+px]), so every kernel tap (ky, kx) of
// every output row is a contiguous run of Q and the kernel needs no im2col matrix.
// The input gradient is computed phase by phase for exactly the input's pixels: phase
// (py, px) of the input (pixels (s*u + py, s*v + px)) is a stride-1 correlation of the
// output gradient with the taps of that phase; stride 1 writes (or adds into) dx
// directly, larger strides interleave the phases back. The weight gradient is a set of
// dot products over pixels, summed over a fixed split of the batch into groups whose
// partial sums are added in group order: results do not depend on the thread count.
//
// Weights are [cout][cin][k][k]; x is [batch][cin][h][w]; y is [batch][cout][ho][wo].
#ifndef NAVFEAT_NN_CONV_H_
#define NAVFEAT_NN_CONV_H_

#include "nn/conv_types.h"
#include "nn/tensor.h"

namespace navfeat::nn::conv {

// Weights packed for the forward kernel, for callers that reuse them (inference).
void PackForward(const ConvGeom& g, const float* w, Tensor* packed, Scratch& s);

// The forward kernel a layer runs with, and its weight packing: Winograd when allowed and
// worthwhile, else the small-plane kernel when worthwhile, else the row kernel.
enum class ForwardKernel { kRows, kWinograd, kSmall };
ForwardKernel ChooseForwardKernel(const ConvGeom& g, bool allow_winograd);
void PackFor(ForwardKernel k, const ConvGeom& g, const float* w, Tensor* packed, Scratch& s);
void ForwardWith(ForwardKernel k, const ConvGeom& g, int batch, const float* x, const float* packed,
                 const Epilogue& e, float* y, Scratch& s);

// A downsampling block's 1x1 shortcut fused with its first convolution: conv::Shortcut
// (nn/conv_types.h).
bool FusesShortcut(ForwardKernel k, const ConvGeom& g, const ConvGeom& shortcut);
// As ForwardWith(k, g, ...), plus sc.y = the shortcut's output: the same values as
// ForwardWith(k, shortcut geometry, ...) would give.
void ForwardWithShortcut(ForwardKernel k, const ConvGeom& g, int batch, const float* x,
                         const float* packed, const Epilogue& e, float* y, const Shortcut& sc,
                         Scratch& s);

// ForwardWith / ForwardWithShortcut (sc not null) at batch 1 for one part of the output,
// on the calling thread alone (no OpenMP), with its own scratch: the same values as the
// whole call gives there. The row kernel takes row parts only (whole channels).
void ForwardPart(ForwardKernel k, const ConvGeom& g, const float* x, const float* packed,
                 const Epilogue& e, float* y, const Shortcut* sc, const Part& part, Scratch& s);
// Throws unless part is one kernel k can compute alone: inside the output; Winograd rows
// from an even row, channels on blocks of 8; small-plane channels on multiples of 16; the
// row kernel all channels (or an empty part). Two parts that pass write disjoint values.
void CheckPart(ForwardKernel k, const ConvGeom& g, const Part& part);

// Stride-1 3x3 pad-1 layers on planes of at least 10 x 10 run as Winograd F(2x2, 3x3)
// (nn/conv_winograd.h), those whose output rows fill few vector lanes direct with output
// channels in the vector lanes (nn/conv_small.h), the others direct by rows.
void Forward(const ConvGeom& g, int batch, const float* x, const float* w, const Epilogue& e,
             float* y, Scratch& s);
// Process-wide switch of Forward's Winograd path (default on), for benchmarks and tests
// that compare it with the direct kernel.
void UseWinograd(bool on);
// As Forward, direct, with weights from PackForward.
void ForwardPacked(const ConvGeom& g, int batch, const float* x, const float* packed,
                   const Epilogue& e, float* y, Scratch& s);
// dx (=, or += when accumulate) the gradient with respect to x.
void BackwardData(const ConvGeom& g, int batch, const float* dy, const float* w, float* dx,
                  bool accumulate, Scratch& s);
// dw += the weight gradient; db += the bias gradient when db is not null.
void BackwardWeights(const ConvGeom& g, int batch, const float* x, const float* dy, float* dw,
                     float* db, Scratch& s);

// A plain six-loop convolution, the reference of the tests.
void ForwardReference(const ConvGeom& g, int batch, const float* x, const float* w,
                      const float* bias, float* y);

}  // namespace navfeat::nn::conv

#endif  // NAVFEAT_NN_CONV_H_
