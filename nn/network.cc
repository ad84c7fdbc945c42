#include "nn/network.h"

#include "common/error.h"
#include "nn/init.h"
#include "nn/ops.h"

namespace navfeat::nn {

NetworkConfig NetworkConfig::Reference(int branches) {
  NetworkConfig c;
  c.branches = branches;
  return c;
}

NetworkConfig NetworkConfig::Shipped(int branches) {
  NetworkConfig c = Reference(branches);
  c.input_size = 160;
  c.head_kernel = 1;
  return c;
}

NetworkConfig NetworkConfig::ShippedFine(int branches) {
  NetworkConfig c = Shipped(branches);
  c.trunk_last_stride = 1;
  return c;
}

NetworkConfig NetworkConfig::ShippedLight(int branches) {
  NetworkConfig c = Shipped(branches);
  c.branch_widths = {8, 24, 48};
  c.trunk_widths = {96, 96};
  return c;
}

NetworkConfig NetworkConfig::Tiny(int branches) {
  NetworkConfig c;
  c.branches = branches;
  c.input_size = 40;
  c.branch_widths = {4, 8, 8};
  c.trunk_widths = {8, 8};
  c.head_kernel = 1;
  return c;
}

int NetworkConfig::grid() const {
  int s = input_size;
  for (int i = 0; i < 4; ++i) s = (s + 1) / 2;  // four stride-2 blocks, pad 1, 3x3
  if (trunk_last_stride == 2) s = (s + 1) / 2;
  return s - head_kernel + 1;
}

std::string NetworkConfig::Describe() const {
  return "navfeat-rbnet branches=" + std::to_string(branches) +
         " input=" + std::to_string(input_size) + " branch=" + std::to_string(branch_widths[0]) +
         "," + std::to_string(branch_widths[1]) + "," + std::to_string(branch_widths[2]) +
         " trunk=" + std::to_string(trunk_widths[0]) + "," + std::to_string(trunk_widths[1]) +
         " head=" + std::to_string(head_kernel) + " outputs=" + std::to_string(outputs) +
         // Only when not the paper's, so that every earlier weights file keeps its text.
         (trunk_last_stride == 2 ? "" : " last-stride=" + std::to_string(trunk_last_stride));
}

namespace {

void Shape4(Parameter& p, const std::string& name, Shape s) {
  p.name = name;
  p.value.Resize(s);
  p.value.SetZero();
  p.grad.Resize(s);
  p.grad.SetZero();
}

void MakeBn(BatchNorm& bn, const std::string& name, int c) {
  Shape4(bn.weight, name + ".weight", {1, c, 1, 1});
  Shape4(bn.bias, name + ".bias", {1, c, 1, 1});
  bn.weight.value.Fill(1.0f);
  bn.state.Reset(c);
}

}  // namespace

std::unique_ptr<ResidualBlock> MakeResidualBlock(const std::string& name, int cin, int cout,
                                                 int s) {
  auto b = std::make_unique<ResidualBlock>();
  b->cin = cin;
  b->cout = cout;
  b->stride = s;
  b->projection = cin != cout || s != 1;
  Shape4(b->conv1, name + ".conv1.weight", {cout, cin, 3, 3});
  MakeBn(b->bn1, name + ".bn1", cout);
  Shape4(b->conv2, name + ".conv2.weight", {cout, cout, 3, 3});
  MakeBn(b->bn2, name + ".bn2", cout);
  if (b->projection) {
    Shape4(b->shortcut_conv, name + ".shortcut.0.weight", {cout, cin, 1, 1});
    MakeBn(b->shortcut_bn, name + ".shortcut.1", cout);
  }
  return b;
}

Network::Network(const NetworkConfig& config) : config_(config) {
  if (config.branches < 1 || config.branches > 2 || config.grid() < 1 ||
      (config.trunk_last_stride != 1 && config.trunk_last_stride != 2)) {
    throw common::Error("Network: unsupported architecture: " + config.Describe());
  }
  const auto& bw = config.branch_widths;
  for (int b = 0; b < config.branches; ++b) {
    const std::string p = "branch" + std::to_string(b);
    branches_.emplace_back();
    branches_[b].push_back(MakeResidualBlock(p + ".rb0", 1, bw[0], 2));
    branches_[b].push_back(MakeResidualBlock(p + ".rb1", bw[0], bw[1], 2));
    branches_[b].push_back(MakeResidualBlock(p + ".rb2", bw[1], bw[2], 2));
  }
  const auto& tw = config.trunk_widths;
  trunk_.push_back(MakeResidualBlock("trunk.rb0", bw[2] * config.branches, tw[0], 2));
  trunk_.push_back(MakeResidualBlock("trunk.rb1", tw[0], tw[1], config.trunk_last_stride));
  Shape4(head_w_, "head.weight", {config.outputs, tw[1], config.head_kernel, config.head_kernel});
  Shape4(head_b_, "head.bias", {1, config.outputs, 1, 1});
}

void Network::Walk(const std::function<void(const std::string&, ResidualBlock&)>& f) {
  for (auto& br : branches_)
    for (auto& b : br) f(b->conv1.name, *b);
  for (auto& b : trunk_) f(b->conv1.name, *b);
}

void Network::Init(uint64_t seed) {
  uint64_t stream = 0;
  auto kaiming = [&](Parameter& p) {
    common::Rng rng = common::Rng::ForStream(seed, stream++);
    KaimingNormal(p.value, rng);
  };
  auto bn = [](BatchNorm& b) {
    b.weight.value.Fill(1.0f);
    b.bias.value.Fill(0.0f);
    b.state.Reset(b.weight.value.size());
  };
  Walk([&](const std::string&, ResidualBlock& b) {
    kaiming(b.conv1);
    kaiming(b.conv2);
    bn(b.bn1);
    bn(b.bn2);
    if (b.projection) {
      kaiming(b.shortcut_conv);
      bn(b.shortcut_bn);
    }
  });
  kaiming(head_w_);
  head_b_.value.Fill(0.0f);
}

Var ResidualForward(Tape& t, ResidualBlock& b, Var x, bool training) {
  auto bn = [&](Var v, BatchNorm& n) {
    return ops::BatchNorm2d(t, v, t.Param(n.weight), t.Param(n.bias), n.state, training);
  };
  Var h = ops::Conv2d(t, x, t.Param(b.conv1), {}, b.stride, 1);
  h = ops::Relu(t, bn(h, b.bn1));
  h = bn(ops::Conv2d(t, h, t.Param(b.conv2), {}, 1, 1), b.bn2);
  Var s = x;
  if (b.projection)
    s = bn(ops::Conv2d(t, x, t.Param(b.shortcut_conv), {}, b.stride, 0), b.shortcut_bn);
  return ops::Relu(t, ops::Add(t, h, s));
}

Var Network::Forward(Tape& t, const std::vector<Var>& inputs, bool training) {
  if (static_cast<int>(inputs.size()) != config_.branches) {
    throw common::Error("Network::Forward: " + std::to_string(inputs.size()) + " inputs for " +
                        std::to_string(config_.branches) + " branches");
  }
  std::vector<Var> feats;
  for (int b = 0; b < config_.branches; ++b) {
    Var x = inputs[b];
    for (auto& blk : branches_[b]) x = ResidualForward(t, *blk, x, training);
    feats.push_back(x);
  }
  Var x = feats.size() == 2 ? ops::Concat(t, feats[0], feats[1]) : feats[0];
  for (auto& blk : trunk_) x = ResidualForward(t, *blk, x, training);
  return ops::Conv2d(t, x, t.Param(head_w_), t.Param(head_b_), 1, 0);
}

void AppendParameters(ResidualBlock& b, std::vector<Parameter*>& out) {
  for (Parameter* p : {&b.conv1, &b.bn1.weight, &b.bn1.bias, &b.conv2, &b.bn2.weight, &b.bn2.bias})
    out.push_back(p);
  if (b.projection)
    for (Parameter* p : {&b.shortcut_conv, &b.shortcut_bn.weight, &b.shortcut_bn.bias})
      out.push_back(p);
}

void AppendState(ResidualBlock& b, std::vector<std::pair<std::string, Tensor*>>& out) {
  auto conv = [&](Parameter& p) { out.emplace_back(p.name, &p.value); };
  auto bn = [&](BatchNorm& n) {
    const std::string base = n.weight.name.substr(0, n.weight.name.size() - 7);  // ".weight"
    out.emplace_back(n.weight.name, &n.weight.value);
    out.emplace_back(n.bias.name, &n.bias.value);
    out.emplace_back(base + ".running_mean", &n.state.running_mean);
    out.emplace_back(base + ".running_var", &n.state.running_var);
  };
  conv(b.conv1);
  bn(b.bn1);
  conv(b.conv2);
  bn(b.bn2);
  if (b.projection) {
    conv(b.shortcut_conv);
    bn(b.shortcut_bn);
  }
}

std::vector<Parameter*> Network::Parameters() {
  std::vector<Parameter*> out;
  Walk([&](const std::string&, ResidualBlock& b) { AppendParameters(b, out); });
  out.push_back(&head_w_);
  out.push_back(&head_b_);
  return out;
}

std::vector<std::pair<std::string, Tensor*>> Network::StateTensors() {
  std::vector<std::pair<std::string, Tensor*>> out;
  Walk([&](const std::string&, ResidualBlock& b) { AppendState(b, out); });
  out.emplace_back(head_w_.name, &head_w_.value);
  out.emplace_back(head_b_.name, &head_b_.value);
  return out;
}

int64_t Network::ParameterCount() {
  int64_t n = 0;
  for (Parameter* p : Parameters()) n += p->value.size();
  return n;
}

}  // namespace navfeat::nn
