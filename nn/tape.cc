#include "nn/tape.h"

#include "common/error.h"

namespace navfeat::nn {

using common::Error;

void BatchNormState::Reset(int channels) {
  running_mean.Resize({1, channels, 1, 1});
  running_mean.Fill(0.0f);
  running_var.Resize({1, channels, 1, 1});
  running_var.Fill(1.0f);
}

Node& Tape::NewNode(Op op, Var* out, std::initializer_list<Var> inputs) {
  if (count_ == static_cast<int>(nodes_.size())) nodes_.emplace_back();
  Node& n = nodes_[count_];
  out->id = count_++;
  n.op = op;
  n.in[0] = n.in[1] = n.in[2] = -1;
  n.requires_grad = false;
  n.has_grad = false;
  n.external = nullptr;
  n.param = nullptr;
  n.bn = nullptr;
  n.t0 = n.t1 = nullptr;
  int k = 0;
  for (Var v : inputs) {
    n.in[k++] = v.id;
    if (v.id >= 0 && nodes_[v.id].requires_grad) n.requires_grad = true;
  }
  return n;
}

Var Tape::Input(const Tensor& t, bool requires_grad) {
  Var v;
  Node& n = NewNode(Op::kLeaf, &v, {});
  n.value = t;
  n.requires_grad = requires_grad;
  return v;
}

Var Tape::InputRef(const Tensor& t, bool requires_grad) {
  Var v;
  Node& n = NewNode(Op::kLeaf, &v, {});
  n.external = &t;
  n.requires_grad = requires_grad;
  return v;
}

Var Tape::Param(Parameter& p) {
  Var v;
  Node& n = NewNode(Op::kLeaf, &v, {});
  n.param = &p;
  n.requires_grad = true;
  if (!(p.grad.shape() == p.value.shape())) {
    p.grad.Resize(p.value.shape());
    p.grad.SetZero();
  }
  return v;
}

const Tensor& Tape::value(Var v) const {
  const Node& n = nodes_[v.id];
  if (n.param) return n.param->value;
  if (n.external) return *n.external;
  return n.value;
}

const Tensor& Tape::grad(Var v) {
  Node& n = nodes_[v.id];
  if (n.param) return n.param->grad;
  if (!n.has_grad) {
    n.grad.Resize(value(v).shape());
    n.grad.SetZero();
    n.has_grad = true;
  }
  return n.grad;
}

float* Tape::GradBuffer(int id, bool* accumulate) {
  Node& n = nodes_[id];
  if (n.param) {
    *accumulate = true;
    return n.param->grad.data();
  }
  *accumulate = n.has_grad;
  if (!n.has_grad) {
    n.grad.Resize(value(Var{id}).shape());
    n.has_grad = true;
  }
  return n.grad.data();
}

}  // namespace navfeat::nn
