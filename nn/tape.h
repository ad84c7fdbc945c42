// Tape-based reverse-mode automatic differentiation over NCHW tensors (nn/tensor.h),
// in the manner of micrograd / tinygrad: every primitive op (nn/ops.h) appends a node
// holding its output, its inputs and what its backward rule needs; ops::Backward() walks
// the nodes in reverse and each rule adds (+=) its input gradients, so a value used twice
// gets the sum of both gradients. Parameters live outside the tape and their gradients
// accumulate across ops::Backward() calls until zeroed (torch semantics). The tape holds the
// nodes; the rules, and the walk that calls them, are all in nn/ops.cc.
//
// The tape is rebuilt for every step, but Clear() keeps the nodes and their buffers:
// replaying the same network reuses every activation and gradient buffer, so the hot
// loop allocates no tensor memory after the first step.
#ifndef NAVFEAT_NN_TAPE_H_
#define NAVFEAT_NN_TAPE_H_

#include <deque>
#include <string>

#include "nn/conv_types.h"
#include "nn/tensor.h"

namespace navfeat::nn {

// A trainable tensor and its accumulated gradient.
struct Parameter {
  std::string name;
  Tensor value;
  Tensor grad;
};

// Batch norm running statistics ([1,C,1,1] each) and hyper-parameters (torch defaults).
struct BatchNormState {
  Tensor running_mean, running_var;
  float momentum = 0.1f;
  float eps = 1e-5f;
  void Reset(int channels);  // mean 0, var 1
};

enum class Op {
  kLeaf,
  kConv2d,
  kBatchNorm2d,
  kRelu,
  kAdd,
  kConcat,
  kSigmoid,
  kSoftmax,
  kLogSoftmax,
  kSliceChannels,
  kMaskedNll,
  kMse,
  kSum,
  kMean,
  kScale,
};

struct Node {
  Op op = Op::kLeaf;
  int in[3] = {-1, -1, -1};
  bool requires_grad = false;
  bool has_grad = false;
  Tensor value, grad;
  const Tensor* external = nullptr;  // an input leaf that is not copied
  Parameter* param = nullptr;        // a parameter leaf
  // Attributes: stride / pad, channel range, scale, batch norm state, loss targets.
  int i0 = 0, i1 = 0;
  float f0 = 0.0f;
  bool training = false;
  BatchNormState* bn = nullptr;
  const Tensor* t0 = nullptr;
  const Tensor* t1 = nullptr;
  Tensor saved;  // what the backward rule keeps (batch norm mean / inverse std)
  double count = 0.0;
};

// A handle to a tape node.
struct Var {
  int id = -1;
  bool valid() const { return id >= 0; }
};

class Tape {
 public:
  Tape() = default;
  Tape(const Tape&) = delete;
  Tape& operator=(const Tape&) = delete;

  // Starts a new graph, keeping every node's buffers for reuse.
  void Clear() { count_ = 0; }

  // Leaves. Input copies t; InputRef refers to t, which must outlive ops::Backward().
  Var Input(const Tensor& t, bool requires_grad = false);
  Var InputRef(const Tensor& t, bool requires_grad = false);
  Var Param(Parameter& p);

  const Tensor& value(Var v) const;
  // The gradient of a non-parameter node after ops::Backward() (a zero tensor if none flowed).
  const Tensor& grad(Var v);

  // For the ops: a new node, node access, and the buffer an op adds an input's
  // gradient into (*accumulate false: the buffer is fresh, overwrite it).
  Node& NewNode(Op op, Var* out, std::initializer_list<Var> inputs);
  Node& node(int id) { return nodes_[id]; }
  const Node& node(int id) const { return nodes_[id]; }
  float* GradBuffer(int id, bool* accumulate);
  bool NeedsGrad(int id) const { return id >= 0 && nodes_[id].requires_grad; }
  conv::Scratch& scratch() { return scratch_; }
  int size() const { return count_; }

 private:
  std::deque<Node> nodes_;
  int count_ = 0;
  conv::Scratch scratch_;
};

}  // namespace navfeat::nn

#endif  // NAVFEAT_NN_TAPE_H_
