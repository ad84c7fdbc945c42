// The residual blocks and the tiny two-branch network against PyTorch (block.nvfx,
// net.nvfx from scripts/write-nn-fixtures): forward, loss, every gradient, running
// statistics, and the parameters after 5 Adadelta steps. Also the reference sizes and
// determinism across thread counts.
#include "nn/network.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "common/random.h"
#include "nn/adadelta.h"
#include "nn/fixture.h"
#include "nn/loss.h"
#include "nn/ops.h"

namespace navfeat::nn {
namespace {

using State = std::vector<std::pair<std::string, Tensor*>>;

void Expect(const std::string& label, const Tensor& got, const Tensor& want, double atol,
            double rtol) {
  const Diff d = Compare(label, got, want, atol, rtol);
  EXPECT_TRUE(d.within) << label << ": max abs " << d.max_abs << " rel " << d.max_rel;
}

// Fixture key of a state tensor: prefix + name without its first `strip` characters.
void Load(const State& s, const Fixture& f, const std::string& prefix, size_t strip) {
  for (auto& [name, t] : s) *t = f.at(prefix + name.substr(strip));
}
void ExpectState(const State& s, const Fixture& f, const std::string& prefix, size_t strip,
                 double atol, double rtol) {
  for (auto& [name, t] : s)
    Expect(prefix + name.substr(strip), *t, f.at(prefix + name.substr(strip)), atol, rtol);
}

class BlockTest : public ::testing::TestWithParam<std::tuple<const char*, int, int, int>> {};

TEST_P(BlockTest, MatchesTorch) {
  const auto [tag, cin, cout, stride] = GetParam();
  const std::string p = tag;
  const Fixture f = Fixture::Load("testdata/block.nvfx");
  auto b = MakeResidualBlock("b", cin, cout, stride);
  State state;
  AppendState(*b, state);
  std::vector<Parameter*> params;
  AppendParameters(*b, params);
  Load(state, f, p + ".init.", 2);
  Tape t;
  Var x = t.InputRef(f.at(p + ".x"), true);
  Var y = ResidualForward(t, *b, x, true);
  Var loss = ops::Mse(t, y, f.at(p + ".target"), nullptr);
  Expect(p + ".y", t.value(y), f.at(p + ".y"), 1e-5, 1e-4);
  Expect(p + ".loss", t.value(loss), f.at(p + ".loss"), 1e-6, 1e-5);
  ops::Backward(t, loss);
  Expect(p + ".grad.x", t.grad(x), f.at(p + ".grad.x"), 1e-6, 1e-4);
  for (Parameter* q : params) {
    const std::string key = p + ".grad." + q->name.substr(2);
    Expect(key, q->grad, f.at(key), 1e-6, 1e-4);
  }
  ExpectState(state, f, p + ".after1.", 2, 1e-6, 1e-5);
  Adadelta opt(params);
  for (int step = 0; step < 5; ++step) {
    opt.ZeroGrad();
    t.Clear();
    Var xi = t.InputRef(f.at(p + ".x"));
    ops::Backward(t, ops::Mse(t, ResidualForward(t, *b, xi, true), f.at(p + ".target"), nullptr));
    opt.Step();
  }
  ExpectState(state, f, p + ".step5.", 2, 5e-6, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Torch, BlockTest,
                         ::testing::Values(std::make_tuple("proj", 3, 5, 2),
                                           std::make_tuple("ident", 4, 4, 1)));

TEST(NetworkTest, TinyTwoBranchMatchesTorch) {
  const Fixture f = Fixture::Load("testdata/net.nvfx");
  Network net(NetworkConfig::Tiny(2));
  const State state = net.StateTensors();
  Load(state, f, "init.", 0);
  DetectionTargets tg{f.at("conf"), f.at("xy"), f.at("cls")};
  Tape t;
  Var x0 = t.InputRef(f.at("x0"), true), x1 = t.InputRef(f.at("x1"), true);
  Var out = net.Forward(t, {x0, x1}, true);
  LossTerms l = DetectionLoss(t, out, tg);
  Expect("out", t.value(out), f.at("out"), 2e-5, 1e-4);
  Expect("total", t.value(l.total), f.at("total"), 1e-6, 1e-5);
  Expect("ce", t.value(l.ce), f.at("ce"), 1e-6, 1e-5);
  Expect("lxy", t.value(l.xy), f.at("lxy"), 1e-6, 1e-5);
  Expect("lconf", t.value(l.conf), f.at("lconf"), 1e-6, 1e-5);
  ops::Backward(t, l.total);
  Expect("grad.x0", t.grad(x0), f.at("grad.x0"), 1e-6, 1e-3);
  Expect("grad.x1", t.grad(x1), f.at("grad.x1"), 1e-6, 1e-3);
  for (Parameter* p : net.Parameters())
    Expect("grad." + p->name, p->grad, f.at("grad." + p->name), 1e-6, 1e-3);
  ExpectState(state, f, "after1.", 0, 1e-6, 1e-5);
  t.Clear();
  Var e = net.Forward(t, {t.InputRef(f.at("x0")), t.InputRef(f.at("x1"))}, false);
  Expect("eval_out", t.value(e), f.at("eval_out"), 2e-5, 1e-4);
  Adadelta opt(net.Parameters());
  for (int step = 0; step < 5; ++step) {
    opt.ZeroGrad();
    t.Clear();
    Var o = net.Forward(t, {t.InputRef(f.at("x0")), t.InputRef(f.at("x1"))}, true);
    ops::Backward(t, DetectionLoss(t, o, tg).total);
    opt.Step();
  }
  ExpectState(state, f, "step5.", 0, 5e-6, 1e-4);
}

TEST(NetworkTest, ReferenceParameterCounts) {
  Network one(NetworkConfig::Reference(1)), two(NetworkConfig::Reference(2));
  EXPECT_EQ(one.ParameterCount(), 629318);
  EXPECT_EQ(two.ParameterCount(), 786054);
  EXPECT_EQ(NetworkConfig::Reference(2).grid(), 5);
  EXPECT_EQ(NetworkConfig::Tiny(2).grid(), 2);
}

// The finer grid: the last trunk block at stride 1 doubles the cells per side and, its
// input and output widths being equal, takes the identity shortcut (no projection).
TEST(NetworkTest, LastStrideOneDoublesTheGrid) {
  EXPECT_EQ(NetworkConfig::Shipped(2).grid(), 5);
  EXPECT_EQ(NetworkConfig::ShippedFine(2).grid(), 10);
  NetworkConfig c = NetworkConfig::Tiny(1);
  c.trunk_last_stride = 1;
  EXPECT_EQ(c.grid(), 3);  // 40 -> 20 -> 10 -> 5 -> 3 -> 3 (2 at stride 2)
  Network coarse(NetworkConfig::Tiny(1)), fine(c);
  EXPECT_TRUE(coarse.trunk_blocks()[1]->projection);
  EXPECT_FALSE(fine.trunk_blocks()[1]->projection);
  EXPECT_EQ(coarse.StateTensors().size(), fine.StateTensors().size() + 5);
  Tensor x(2, 1, 40, 40);
  x.Fill(0.5f);
  fine.Init(3);
  Tape t;
  const Tensor& y = t.value(fine.Forward(t, {t.InputRef(x)}, false));
  EXPECT_EQ(y.shape().ToString(), Shape({2, 6, 3, 3}).ToString());
}

// One training step's output, loss gradients and updated parameters as raw bytes.
std::string StepBytes(int threads) {
  omp_set_num_threads(threads);
  NetworkConfig c = NetworkConfig::Tiny(2);
  c.input_size = 64;
  Network net(c);
  net.Init(7);
  common::Rng rng(8);
  const int n = 11;  // more samples than the weight-gradient groups
  Tensor x0(n, 1, 64, 64), x1(n, 1, 64, 64);
  for (int64_t i = 0; i < x0.size(); ++i) x0[i] = static_cast<float>(rng.Uniform());
  for (int64_t i = 0; i < x1.size(); ++i) x1[i] = static_cast<float>(rng.Uniform());
  const int g = c.grid();
  DetectionTargets tg{Tensor(n, 1, g, g), Tensor(n, 2, g, g), Tensor(n, 1, g, g)};
  for (int64_t i = 0; i < tg.conf.size(); ++i) tg.conf[i] = rng.Bernoulli(0.5) ? 1.0f : 0.0f;
  for (int64_t i = 0; i < tg.xy.size(); ++i) tg.xy[i] = static_cast<float>(rng.Uniform());
  for (int64_t i = 0; i < tg.cls.size(); ++i) tg.cls[i] = static_cast<float>(rng.UniformInt(3));
  Tape t;
  Adadelta opt(net.Parameters());
  Var out = net.Forward(t, {t.InputRef(x0), t.InputRef(x1)}, true);
  ops::Backward(t, DetectionLoss(t, out, tg).total);
  std::string bytes(reinterpret_cast<const char*>(t.value(out).data()), 4 * t.value(out).size());
  for (Parameter* p : net.Parameters())
    bytes.append(reinterpret_cast<const char*>(p->grad.data()), 4 * p->grad.size());
  opt.Step();
  for (auto& [name, v] : net.StateTensors())
    bytes.append(reinterpret_cast<const char*>(v->data()), 4 * v->size());
  omp_set_num_threads(omp_get_num_procs());
  return bytes;
}

TEST(NetworkTest, SameBytesWhateverTheThreadCount) {
  const std::string one = StepBytes(1), two = StepBytes(2), three = StepBytes(3);
  EXPECT_TRUE(one == two);
  EXPECT_TRUE(one == three);
}

TEST(NetworkTest, InitIsSeeded) {
  Network a(NetworkConfig::Tiny(1)), b(NetworkConfig::Tiny(1)), c(NetworkConfig::Tiny(1));
  a.Init(1);
  b.Init(1);
  c.Init(2);
  const Tensor& wa = a.head_weight().value;
  EXPECT_EQ(std::memcmp(wa.data(), b.head_weight().value.data(), 4 * wa.size()), 0);
  EXPECT_NE(std::memcmp(wa.data(), c.head_weight().value.data(), 4 * wa.size()), 0);
}

}  // namespace
}  // namespace navfeat::nn
