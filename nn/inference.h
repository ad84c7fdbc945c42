// Batch-norm-folded inference of a trained Network: no tape, every buffer allocated in
// the constructor and reused by every Run(). Each convolution followed by a batch norm
// (running statistics, eval mode) becomes one convolution with
//   w' = w * gamma / sqrt(var + eps)   (per output channel),  b' = beta - mean * that,
// and the bias, the residual add and the ReLUs run in the convolution kernel's epilogue:
//   h = relu(conv1'(x) + b1'),  out = relu(conv2'(h) + b2' + shortcut'(x) or x).
// Weights are packed for the kernel once. The stride-1 3x3 convolutions (the second of
// every block, ~2/3 of the multiply-adds) run as Winograd F(2x2, 3x3)
// (nn/conv_winograd.h) unless disabled; the others as direct tap convolutions, those
// with narrow output planes (the 10 x 10 and 5 x 5 layers of the 160 px network)
// vectorised over output channels (nn/conv_small.h).
// Batch 1 on exactly 2 OpenMP threads (the detector's case; nn/inference_parts.cc):
// each convolution is cut into two parts, one per thread, of its output rows where the
// plane is tall enough, else of its output channels, with one barrier per convolution. A
// thread's rows are mostly those it computed the layer before, so they stay in its cache:
// when both threads shared every layer's data, each core kept invalidating the other's
// lines (measured: 2.90 -> 2.54 ms on the shipped one-branch network). A two-branch model
// first runs each branch on its own thread. Other thread counts and batches split each
// convolution's work items between all threads. Same bytes either way.
// Output [N,6,G,G], raw (no sigmoid / softmax). Re-create the engine after the
// network's weights change.
#ifndef NAVFEAT_NN_INFERENCE_H_
#define NAVFEAT_NN_INFERENCE_H_

#include <exception>
#include <vector>

#include "nn/conv.h"
#include "nn/network.h"

namespace navfeat::nn {

class InferenceEngine {
 public:
  // winograd = false: every convolution direct (the reference of the tests and benchmarks).
  // parts = false: no 2-thread schedule of parts (the benchmarks' comparison).
  InferenceEngine(Network& net, int max_batch = 1, bool winograd = true, bool parts = true);
  InferenceEngine(const InferenceEngine&) = delete;
  InferenceEngine& operator=(const InferenceEngine&) = delete;

  // inputs: one [n,1,S,S] tensor per branch, n <= max_batch. The result stays valid
  // until the next Run().
  const Tensor& Run(const std::vector<const Tensor*>& inputs);

 private:
  struct FoldedConv {
    conv::ConvGeom geom;
    Tensor packed, bias;
    conv::ForwardKernel kernel = conv::ForwardKernel::kRows;  // its packing
  };
  struct Block {
    FoldedConv conv1, conv2, shortcut;
    bool projection = false;
    bool fused = false;  // shortcut computed with conv1 (conv::ForwardWithShortcut)
    Tensor h, s, out;    // conv1 output, shortcut output, block output
  };
  // A convolution of the batch-1 schedule on 2 threads: each thread computes its part
  // (conv::ForwardPart) on its own, then both wait at a barrier.
  struct Step {
    FoldedConv* conv = nullptr;
    const float* x = nullptr;
    conv::Epilogue e;
    float* y = nullptr;
    bool with_shortcut = false;
    conv::Shortcut sc;
    conv::Part part[2];
    bool x_is_input = false, residual_is_input = false;  // the model's input, set by Run
  };
  // like: run with its kernel (and packed for it).
  FoldedConv Fold(const Parameter& w, const BatchNorm* bn, const Parameter* bias, int stride,
                  int pad, int h, int win, const FoldedConv* like = nullptr);
  Block MakeBlock(const ResidualBlock& b, int size);
  void RunBlock(Block& b, int n, const float* x, float* out, conv::Scratch& s);
  void RunBranch(int br, int n, const float* x, conv::Scratch& s);
  // Called by each thread of a parallel region of 2: its branch of a batch-1 two-branch
  // model (a team of one runs both). An exception is kept in error[thread], not thrown.
  void RunOwnBranches(const std::vector<const Tensor*>& inputs, std::exception_ptr* error);

  // The 2-thread schedule (nn/inference_parts.cc): the steps of every convolution, in
  // order, after the branches of a two-branch model; part t is run by thread t of 2.
  void MakeSteps();
  void AddSteps(Block& b, const float* x, float* out);
  void AddStep(FoldedConv& c, const float* x, const conv::Epilogue& e, float* y);
  void RunPart(Step& st, int part);
  void RunTwoThreads(const std::vector<const Tensor*>& inputs);

  void RunConv(FoldedConv& c, int n, const float* x, const conv::Epilogue& e, float* y,
               conv::Scratch& s);

  NetworkConfig config_;
  int max_batch_;
  bool winograd_;
  std::vector<std::vector<Block>> branches_;
  std::vector<Block> trunk_;
  FoldedConv head_;
  Tensor concat_, output_;
  conv::Scratch scratch_;
  // One per branch: a batch-1 Combined model runs its two branches side by side.
  std::vector<conv::Scratch> branch_scratch_;
  std::vector<Step> steps_;  // empty: no 2-thread schedule
  conv::Scratch step_scratch_[2];
};

}  // namespace navfeat::nn

#endif  // NAVFEAT_NN_INFERENCE_H_
