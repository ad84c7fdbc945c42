// Batch-norm-folded inference of a trained Network: no tape, every buffer allocated in
// the constructor and reused by every Run(). Each convolution followed by a batch norm
// (running statistics, eval mode) becomes one convolution with
//   w' = w * gamma / sqrt(var + eps)   (per output channel),  b' = beta - mean * that,
// and the bias, the residual add and the ReLUs run in the convolution kernel's epilogue:
//   h = relu(conv1'(x) + b1'),  out = relu(conv2'(h) + b2' + shortcut'(x) or x).
// Weights are packed for the kernel once. The stride-1 3x3 convolutions (the second of
// every block, ~2/3 of the multiply-adds) run as Winograd F(2x2, 3x3)
// (train/conv_winograd.h) unless disabled; the others as direct tap convolutions, those
// with narrow output planes (the 10 x 10 and 5 x 5 layers of the 160 px network)
// vectorised over output channels (train/conv_small.h).
// A batch-1 two-branch model with 2+ OpenMP threads runs each branch on its own thread
// (one thread per convolution inside), then the trunk on all: the small late layers of a
// branch give two threads little to share. A batch-1 one-branch model at exactly 2 threads
// runs the branch's leading blocks as two row bands, one per thread (train/row_bands.h):
// no synchronisation inside them, ~11 % of their rows computed twice. Same bytes either way.
// Output [N,6,G,G], raw (no sigmoid / softmax). Re-create the engine after the
// network's weights change.
#ifndef NAVFEAT_TRAIN_INFERENCE_H_
#define NAVFEAT_TRAIN_INFERENCE_H_

#include <memory>
#include <vector>

#include "train/conv.h"
#include "train/network.h"

namespace navfeat::train {

class InferenceEngine {
 public:
  // winograd = false: every convolution direct (the reference of the tests and benchmarks).
  // band_blocks: how many leading blocks of a one-branch model run as row bands; -1 those
  // whose output has at least kMinBandRows rows, 0 none.
  static constexpr int kMinBandRows = 32;
  InferenceEngine(Network& net, int max_batch = 1, bool winograd = true, int band_blocks = -1);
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
  // One thread's row band of the leading blocks: input rows from first_row, and the rows
  // [copy_from, copy_from + copy_rows) of its last output that go to row copy_to.
  struct Band {
    int first_row = 0, copy_from = 0, copy_rows = 0, copy_to = 0;
    std::vector<Block> blocks;
    conv::Scratch scratch;
  };
  // like: run with its kernel (a band's convolution, whatever its plane's height).
  FoldedConv Fold(const Parameter& w, const BatchNorm* bn, const Parameter* bias, int stride,
                  int pad, int h, int win, const FoldedConv* like = nullptr);
  Block MakeBlock(const ResidualBlock& b, int batch, int h, int w, const Block* like = nullptr);
  void MakeBands(const std::vector<std::unique_ptr<ResidualBlock>>& branch, int band_blocks);
  void RunBlock(Block& b, int n, const float* x, float* out, conv::Scratch& s);
  // Blocks first.. of branch br, x their input.
  void RunBranch(int br, int n, const float* x, conv::Scratch& s, size_t first = 0);
  // The bands side by side; returns the input of the first block after them.
  const float* RunBands(const float* x);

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
  std::vector<Band> bands_;  // empty or 2
};

}  // namespace navfeat::train

#endif  // NAVFEAT_TRAIN_INFERENCE_H_
