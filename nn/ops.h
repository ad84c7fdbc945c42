// The primitive ops of the engine, each a forward function here and a backward rule in
// ops.cc (all the gradient rules in one file, one switch). Shapes, NCHW:
//   Conv2d        x [N,Ci,H,W], w [Co,Ci,k,k], b [1,Co,1,1] or none -> [N,Co,Ho,Wo]
//   BatchNorm2d   x [N,C,H,W], gamma, beta [1,C,1,1] -> x's shape. Training: batch
//                 statistics (biased variance), running stats updated as torch does
//                 (r = (1-m) r + m s, with the unbiased variance); eval: running stats.
//   Relu, Sigmoid, Scale(x, f)                        -> x's shape
//   Add           a, b of one shape                   -> that shape
//   Concat        a [N,C1,H,W], b [N,C2,H,W]          -> [N,C1+C2,H,W]
//   Softmax, LogSoftmax over the channel axis         -> x's shape
//   SliceChannels x, [c0, c1)                          -> [N,c1-c0,H,W]
//   MaskedNll     logp [N,C,H,W], class [N,1,H,W] (class index as float),
//                 mask [N,1,H,W] (0/1) -> scalar -mean over masked cells of logp[class]
//   Mse           pred, target of one shape [N,C,H,W], mask [N,1,H,W] or null ->
//                 scalar mean over masked cells and all channels of (pred - target)^2
//   Sum, Mean     any -> scalar
// A masked mean over no cell is 0 (torch gives NaN) so a batch without features trains.
// Loss targets and masks are referenced, not copied: they must outlive Backward().
#ifndef NAVFEAT_NN_OPS_H_
#define NAVFEAT_NN_OPS_H_

#include "nn/tape.h"

namespace navfeat::nn::ops {

Var Conv2d(Tape& t, Var x, Var w, Var b, int stride, int pad);
Var BatchNorm2d(Tape& t, Var x, Var gamma, Var beta, BatchNormState& state, bool training);
Var Relu(Tape& t, Var x);
Var Add(Tape& t, Var a, Var b);
Var Concat(Tape& t, Var a, Var b);
Var Sigmoid(Tape& t, Var x);
Var Softmax(Tape& t, Var x);
Var LogSoftmax(Tape& t, Var x);
Var SliceChannels(Tape& t, Var x, int c0, int c1);
Var MaskedNll(Tape& t, Var logp, const Tensor& classes, const Tensor& mask);
Var Mse(Tape& t, Var pred, const Tensor& target, const Tensor* mask);
Var Sum(Tape& t, Var x);
Var Mean(Tape& t, Var x);
Var Scale(Tape& t, Var x, float f);

// Composite: cross-entropy of class scores over the masked cells.
inline Var CrossEntropy(Tape& t, Var scores, const Tensor& classes, const Tensor& mask) {
  return MaskedNll(t, LogSoftmax(t, scores), classes, mask);
}

// d(v)/d(every node) for a scalar v; parameter gradients accumulate.
void Backward(Tape& t, Var v);
// Backward from any node with a given upstream gradient (torch's y.backward(dy)).
void Backward(Tape& t, Var v, const Tensor& seed);

}  // namespace navfeat::nn::ops

#endif  // NAVFEAT_NN_OPS_H_
