// The paper's detector (Nikdel & Vaughan, Fig. 3) as in ../shared/reference/ANCHORS.md:
//   RB(cin, cout, s) = conv3x3(s, pad 1) -> BN -> ReLU -> conv3x3(1, pad 1) -> BN, plus a
//   shortcut (identity if cin == cout and s == 1, else conv1x1(s) -> BN), then ReLU.
//   Branch: RB(1, b0, 2) -> RB(b0, b1, 2) -> RB(b1, b2, 2)       (244 -> 122 -> 61 -> 31)
//   Trunk:  concat of the branches -> RB(C, t0, 2) -> RB(t0, t1, s1) -> conv kxk (t1 -> 6,
//           valid, with bias)                                    (31 -> 16 -> 8 -> 5)
//   s1 = trunk_last_stride: 2 (the paper's), or 1 for a finer output grid (the shipped
//   160 px models: 20 -> 10 -> 10 with a 1x1 head, 10 x 10 cells of 0.8 m; docs/training.md).
// Laser and Map models have one branch, Combined two. Convolutions have no bias except
// the head. Output [N, 6, G, G]: channel 0 confidence, 1-2 x, y, 3-5 class scores (all
// raw: the sigmoids / softmax are in the loss and the decoder).
// Parameter names follow torch's state_dict: "branch0.rb1.conv2.weight", "trunk.rb0.bn1.
// running_var", "head.bias", ...
#ifndef NAVFEAT_NN_NETWORK_H_
#define NAVFEAT_NN_NETWORK_H_

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nn/tape.h"

namespace navfeat::nn {

struct NetworkConfig {
  int branches = 2;
  int input_size = 244;
  std::array<int, 3> branch_widths = {16, 32, 64};
  std::array<int, 2> trunk_widths = {128, 128};
  int head_kernel = 4;
  int outputs = 6;
  int trunk_last_stride = 2;  // 1: the last trunk block keeps its plane (twice the grid)

  static NetworkConfig Reference(int branches);  // the widths above
  // The shipped models' variant: 160 px input (5 cm/px over 8 m) and a 1x1 head, so the
  // last 5x5 feature map has one cell per target cell (docs/training.md).
  static NetworkConfig Shipped(int branches);
  // Shipped with the last trunk block at stride 1: a 10 x 10 grid of 0.8 m cells.
  static NetworkConfig ShippedFine(int branches);
  // Shipped with lighter widths 8-24-48 / 96-96 (0.48x the FLOPs): the fast Combined model,
  // weights/combined-light.nvw (docs/runtime.md, "Speed").
  static NetworkConfig ShippedLight(int branches);
  // A small variant (40x40 input, widths 4-8-8 / 8-8, 1x1 head, 2x2 grid) for tests.
  static NetworkConfig Tiny(int branches);
  int grid() const;              // output cells per side
  std::string Describe() const;  // one line, stored in weights files
  bool operator==(const NetworkConfig&) const = default;
};

struct BatchNorm {
  Parameter weight, bias;
  BatchNormState state;
};

struct ResidualBlock {
  int cin = 0, cout = 0, stride = 1;
  bool projection = false;  // conv1x1 + BN shortcut
  Parameter conv1, conv2, shortcut_conv;
  BatchNorm bn1, bn2, shortcut_bn;
};

// A block named `prefix` ("branch0.rb1"): parameters "<prefix>.conv1.weight", ...
std::unique_ptr<ResidualBlock> MakeResidualBlock(const std::string& prefix, int cin, int cout,
                                                 int stride);
Var ResidualForward(Tape& t, ResidualBlock& b, Var x, bool training);
// The block's parameters, in torch's order.
void AppendParameters(ResidualBlock& b, std::vector<Parameter*>& out);
// Its parameters and running statistics, named and in torch's state_dict order.
void AppendState(ResidualBlock& b, std::vector<std::pair<std::string, Tensor*>>& out);

class Network {
 public:
  explicit Network(const NetworkConfig& config);
  Network(const Network&) = delete;
  Network& operator=(const Network&) = delete;

  // Kaiming-normal convolutions, BN weight 1 / bias 0, head bias 0; running stats reset.
  void Init(uint64_t seed);

  // inputs: one [N,1,S,S] per branch. Training uses batch statistics and updates the
  // running ones; eval uses the running ones.
  Var Forward(Tape& t, const std::vector<Var>& inputs, bool training);

  const NetworkConfig& config() const { return config_; }
  std::vector<Parameter*> Parameters();
  // Every stored tensor in a fixed order: parameters and BN running statistics.
  std::vector<std::pair<std::string, Tensor*>> StateTensors();
  int64_t ParameterCount();

  // The blocks, for the inference engine: branches[b][i], trunk[i].
  std::vector<std::vector<std::unique_ptr<ResidualBlock>>>& branch_blocks() { return branches_; }
  std::vector<std::unique_ptr<ResidualBlock>>& trunk_blocks() { return trunk_; }
  Parameter& head_weight() { return head_w_; }
  Parameter& head_bias() { return head_b_; }

 private:
  void Walk(const std::function<void(const std::string&, ResidualBlock&)>& f);

  NetworkConfig config_;
  std::vector<std::vector<std::unique_ptr<ResidualBlock>>> branches_;
  std::vector<std::unique_ptr<ResidualBlock>> trunk_;
  Parameter head_w_, head_b_;
};

}  // namespace navfeat::nn

#endif  // NAVFEAT_NN_NETWORK_H_
