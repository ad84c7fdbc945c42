// Central finite-difference checks of every op's backward rule, plus hand-made values.
// Float tolerances: step h = 1e-2, |fd - analytic| <= 2e-4 + 1e-3 |analytic|; the loss
// sums are done in double so the float rounding of a loss stays near 1e-7.
// Inputs are drawn away from 0 where a ReLU kink would sit.
#include "nn/ops.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "common/random.h"

namespace navfeat::nn::ops {
namespace {

Tensor RandomTensor(Shape s, uint64_t seed, double lo = -1.0, double hi = 1.0) {
  common::Rng rng(seed);
  Tensor t(s);
  for (int64_t i = 0; i < t.size(); ++i) {
    double u = rng.Uniform(lo, hi);
    if (lo < 0 && std::fabs(u) < 0.1) u = u < 0 ? u - 0.1 : u + 0.1;  // away from kinks
    t[i] = static_cast<float>(u);
  }
  return t;
}

using Builder = std::function<Var(Tape&, const std::vector<Var>&)>;

// Checks d(loss)/d(input) of every input; loss = out if scalar else Mse(out, target).
void CheckGradients(const char* name, std::vector<Tensor> inputs, const Builder& build) {
  Tensor target;
  auto loss = [&](Tape& t, std::vector<Var>* vars) {
    t.Clear();
    vars->clear();
    for (const Tensor& in : inputs) vars->push_back(t.InputRef(in, true));
    Var out = build(t, *vars);
    if (t.value(out).size() == 1) return out;
    if (target.size() == 0) target = RandomTensor(t.value(out).shape(), 99);
    return Mse(t, out, target, nullptr);
  };
  Tape tape;
  std::vector<Var> vars;
  Var l = loss(tape, &vars);
  ops::Backward(tape, l);
  std::vector<Tensor> grads;
  for (Var v : vars) grads.push_back(tape.grad(v));
  const double h = 1e-2;
  double max_err = 0.0;
  for (size_t k = 0; k < inputs.size(); ++k) {
    common::Rng pick(k + 7);
    const int64_t n = inputs[k].size();
    for (int trial = 0; trial < std::min<int64_t>(n, 30); ++trial) {
      const int64_t i = n <= 30 ? trial : static_cast<int64_t>(pick.UniformInt(n));
      const float x0 = inputs[k][i];
      Tape tp;
      inputs[k][i] = static_cast<float>(x0 + h);
      const double lp = tp.value(loss(tp, &vars))[0];
      inputs[k][i] = static_cast<float>(x0 - h);
      const double lm = tp.value(loss(tp, &vars))[0];
      inputs[k][i] = x0;
      const double fd = (lp - lm) / (2 * h), an = grads[k][i];
      max_err = std::max(max_err, std::fabs(fd - an));
      EXPECT_NEAR(an, fd, 2e-4 + 1e-3 * std::fabs(an)) << name << " input " << k << " elem " << i;
    }
  }
  std::printf("%-14s max |fd - analytic| = %.2e\n", name, max_err);
}

TEST(OpsGradient, Conv2dStride1WithBias) {
  CheckGradients(
      "conv s1",
      {RandomTensor({2, 3, 5, 6}, 1), RandomTensor({4, 3, 3, 3}, 2), RandomTensor({1, 4, 1, 1}, 3)},
      [](Tape& t, const std::vector<Var>& v) { return Conv2d(t, v[0], v[1], v[2], 1, 1); });
}

TEST(OpsGradient, Conv2dStride2AndShortcut) {
  CheckGradients(
      "conv s2", {RandomTensor({2, 2, 7, 7}, 4), RandomTensor({3, 2, 3, 3}, 5)},
      [](Tape& t, const std::vector<Var>& v) { return Conv2d(t, v[0], v[1], {}, 2, 1); });
  CheckGradients(
      "conv 1x1 s2", {RandomTensor({2, 2, 7, 7}, 6), RandomTensor({3, 2, 1, 1}, 7)},
      [](Tape& t, const std::vector<Var>& v) { return Conv2d(t, v[0], v[1], {}, 2, 0); });
}

TEST(OpsGradient, BatchNormTrainAndEval) {
  for (bool training : {true, false}) {
    BatchNormState st;
    st.Reset(3);
    st.running_mean.Fill(0.2f);
    st.running_var.Fill(1.5f);
    CheckGradients(training ? "bn train" : "bn eval",
                   {RandomTensor({2, 3, 3, 4}, 8), RandomTensor({1, 3, 1, 1}, 9, 0.5, 1.5),
                    RandomTensor({1, 3, 1, 1}, 10)},
                   [&](Tape& t, const std::vector<Var>& v) {
                     return BatchNorm2d(t, v[0], v[1], v[2], st, training);
                   });
  }
}

TEST(OpsGradient, ElementWise) {
  const Shape s{2, 3, 2, 3};
  CheckGradients("relu", {RandomTensor(s, 11)},
                 [](Tape& t, const std::vector<Var>& v) { return Relu(t, v[0]); });
  CheckGradients("sigmoid", {RandomTensor(s, 12)},
                 [](Tape& t, const std::vector<Var>& v) { return Sigmoid(t, v[0]); });
  CheckGradients("add", {RandomTensor(s, 13), RandomTensor(s, 14)},
                 [](Tape& t, const std::vector<Var>& v) { return Add(t, v[0], v[1]); });
  CheckGradients("add self", {RandomTensor(s, 15)},  // gradients accumulate: d(x+x) = 2
                 [](Tape& t, const std::vector<Var>& v) { return Add(t, v[0], v[0]); });
  CheckGradients("scale", {RandomTensor(s, 16)},
                 [](Tape& t, const std::vector<Var>& v) { return Scale(t, v[0], -0.7f); });
}

TEST(OpsGradient, ChannelOps) {
  CheckGradients("concat", {RandomTensor({2, 2, 3, 3}, 17), RandomTensor({2, 3, 3, 3}, 18)},
                 [](Tape& t, const std::vector<Var>& v) { return Concat(t, v[0], v[1]); });
  CheckGradients("slice", {RandomTensor({2, 6, 2, 2}, 19)},
                 [](Tape& t, const std::vector<Var>& v) { return SliceChannels(t, v[0], 1, 3); });
  CheckGradients("softmax", {RandomTensor({2, 3, 2, 2}, 20)},
                 [](Tape& t, const std::vector<Var>& v) { return Softmax(t, v[0]); });
  CheckGradients("log_softmax", {RandomTensor({2, 3, 2, 2}, 21)},
                 [](Tape& t, const std::vector<Var>& v) { return LogSoftmax(t, v[0]); });
}

TEST(OpsGradient, Reductions) {
  const Tensor cls = [] {
    Tensor c(2, 1, 2, 2);
    const float k[8] = {0, 2, 1, 1, 2, 0, 0, 1};
    for (int i = 0; i < 8; ++i) c[i] = k[i];
    return c;
  }();
  const Tensor mask = [] {
    Tensor m(2, 1, 2, 2);
    const float k[8] = {1, 0, 1, 1, 0, 0, 1, 0};
    for (int i = 0; i < 8; ++i) m[i] = k[i];
    return m;
  }();
  const Tensor target = RandomTensor({2, 2, 2, 2}, 22);
  CheckGradients(
      "cross_entropy", {RandomTensor({2, 3, 2, 2}, 23)},
      [&](Tape& t, const std::vector<Var>& v) { return CrossEntropy(t, v[0], cls, mask); });
  CheckGradients("mse masked", {RandomTensor({2, 2, 2, 2}, 24)},
                 [&](Tape& t, const std::vector<Var>& v) { return Mse(t, v[0], target, &mask); });
  const Tensor weights = [] {
    Tensor w(2, 1, 2, 2);
    const float k[8] = {3, 0, 1, 0.5f, 1, 2, 0, 1};
    for (int i = 0; i < 8; ++i) w[i] = k[i];
    return w;
  }();
  CheckGradients(
      "mse weighted", {RandomTensor({2, 2, 2, 2}, 27)},
      [&](Tape& t, const std::vector<Var>& v) { return Mse(t, v[0], target, &weights); });
  CheckGradients("sum", {RandomTensor({2, 2, 2, 2}, 25)},
                 [](Tape& t, const std::vector<Var>& v) { return Sum(t, v[0]); });
  CheckGradients("mean", {RandomTensor({2, 2, 2, 2}, 26)},
                 [](Tape& t, const std::vector<Var>& v) { return Mean(t, v[0]); });
}

TEST(OpsHandMade, SoftmaxAndCrossEntropy) {
  // Scores (0, ln 3) -> softmax (1/4, 3/4); CE of class 1 = -ln(3/4).
  Tape t;
  Tensor x(1, 2, 1, 1);
  x[0] = 0.0f;
  x[1] = std::log(3.0f);
  Tensor cls(1, 1, 1, 1), mask(1, 1, 1, 1);
  cls[0] = 1.0f;
  mask[0] = 1.0f;
  Var v = t.InputRef(x, true);
  Var sm = Softmax(t, v);
  EXPECT_NEAR(t.value(sm)[0], 0.25f, 1e-7);
  EXPECT_NEAR(t.value(sm)[1], 0.75f, 1e-7);
  Var ce = CrossEntropy(t, v, cls, mask);
  EXPECT_NEAR(t.value(ce)[0], -std::log(0.75), 1e-6);
  ops::Backward(t, ce);  // d CE / d x = softmax - onehot = (1/4, -1/4)
  EXPECT_NEAR(t.grad(v)[0], 0.25f, 1e-6);
  EXPECT_NEAR(t.grad(v)[1], -0.25f, 1e-6);
}

TEST(OpsHandMade, BatchNormRunningStats) {
  // One channel, values 1, 2, 3, 6: mean 3, biased var 3.5, unbiased 14/3.
  Tape t;
  Tensor x(1, 1, 2, 2);
  const float v[4] = {1, 2, 3, 6};
  for (int i = 0; i < 4; ++i) x[i] = v[i];
  Tensor one(1, 1, 1, 1), zero(1, 1, 1, 1);
  one[0] = 1.0f;
  zero[0] = 0.0f;
  BatchNormState st;
  st.Reset(1);
  Var y = BatchNorm2d(t, t.InputRef(x), t.InputRef(one), t.InputRef(zero), st, true);
  EXPECT_NEAR(st.running_mean[0], 0.3f, 1e-7);
  EXPECT_NEAR(st.running_var[0], 0.9f + 0.1f * 14.0f / 3.0f, 1e-6);
  EXPECT_NEAR(t.value(y)[3], 3.0 / std::sqrt(3.5 + 1e-5), 1e-6);
}

TEST(OpsHandMade, WeightedMseIsTheWeightedMean) {
  // Cells weighted 3, 1, 0: (3 * 1^2 + 1 * 2^2 + 0 * 5^2) / (3 + 1 + 0) = 7 / 4.
  Tape t;
  Tensor x(1, 1, 1, 3), target(1, 1, 1, 3), w(1, 1, 1, 3);
  const float xs[3] = {1, 2, 5}, ws[3] = {3, 1, 0};
  for (int i = 0; i < 3; ++i) x[i] = xs[i], target[i] = 0.0f, w[i] = ws[i];
  Var v = t.InputRef(x, true);
  Var l = Mse(t, v, target, &w);
  EXPECT_FLOAT_EQ(t.value(l)[0], 7.0f / 4.0f);
  ops::Backward(t, l);
  EXPECT_FLOAT_EQ(t.grad(v)[0], 2.0f * 3.0f * 1.0f / 4.0f);
  EXPECT_FLOAT_EQ(t.grad(v)[1], 2.0f * 1.0f * 2.0f / 4.0f);
  EXPECT_FLOAT_EQ(t.grad(v)[2], 0.0f);
}

TEST(OpsHandMade, MaskedMeanOfNothingIsZero) {
  Tape t;
  Tensor x(1, 2, 1, 1), target(1, 2, 1, 1), mask(1, 1, 1, 1);
  x.Fill(1.0f);
  target.Fill(0.0f);
  mask.Fill(0.0f);
  Var v = t.InputRef(x, true);
  Var l = Mse(t, v, target, &mask);
  EXPECT_EQ(t.value(l)[0], 0.0f);
  ops::Backward(t, l);
  EXPECT_EQ(t.grad(v)[0], 0.0f);
}

}  // namespace
}  // namespace navfeat::nn::ops
