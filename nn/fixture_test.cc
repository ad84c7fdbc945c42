// Every primitive op, the loss and Adadelta against PyTorch, value by value
// (nn/testdata/ops.nvfx from scripts/write-nn-fixtures).
#include "nn/fixture.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "common/error.h"
#include "nn/adadelta.h"
#include "nn/loss.h"
#include "nn/ops.h"

namespace navfeat::nn {
namespace {

const Fixture& Ops() {
  static const Fixture f = Fixture::Load("testdata/ops.nvfx");
  return f;
}

void ExpectClose(const std::string& label, const Tensor& got, const Tensor& want,
                 double atol = 1e-5, double rtol = 1e-4) {
  const Diff d = Compare(label, got, want, atol, rtol);
  EXPECT_TRUE(d.within) << label << ": max abs " << d.max_abs << " rel " << d.max_rel;
}

// Runs op on the fixture's inputs "<name>.in<i>", backpropagates "<name>.dout" and
// compares the output and every input gradient.
void CheckCase(const std::string& name, int inputs,
               const std::function<Var(Tape&, std::vector<Var>&)>& op) {
  const Fixture& f = Ops();
  Tape t;
  std::vector<Var> v;
  for (int i = 0; i < inputs; ++i)
    v.push_back(t.InputRef(f.at(name + ".in" + std::to_string(i)), true));
  Var y = op(t, v);
  ExpectClose(name + ".out", t.value(y), f.at(name + ".out"));
  ops::Backward(t, y, f.at(name + ".dout"));
  for (int i = 0; i < inputs; ++i) {
    const std::string g = name + ".grad" + std::to_string(i);
    ExpectClose(g, t.grad(v[i]), f.at(g), 2e-5, 1e-4);
  }
}

TEST(TorchOps, Conv2d) {
  CheckCase("conv_s1", 3, [](Tape& t, auto& v) { return ops::Conv2d(t, v[0], v[1], v[2], 1, 1); });
  CheckCase("conv_s2", 2, [](Tape& t, auto& v) { return ops::Conv2d(t, v[0], v[1], {}, 2, 1); });
  CheckCase("conv_1x1s2", 2, [](Tape& t, auto& v) { return ops::Conv2d(t, v[0], v[1], {}, 2, 0); });
  CheckCase("conv_head", 3,
            [](Tape& t, auto& v) { return ops::Conv2d(t, v[0], v[1], v[2], 1, 0); });
}

TEST(TorchOps, ElementWiseAndChannel) {
  CheckCase("relu", 1, [](Tape& t, auto& v) { return ops::Relu(t, v[0]); });
  CheckCase("sigmoid", 1, [](Tape& t, auto& v) { return ops::Sigmoid(t, v[0]); });
  CheckCase("softmax", 1, [](Tape& t, auto& v) { return ops::Softmax(t, v[0]); });
  CheckCase("log_softmax", 1, [](Tape& t, auto& v) { return ops::LogSoftmax(t, v[0]); });
  CheckCase("concat", 2, [](Tape& t, auto& v) { return ops::Concat(t, v[0], v[1]); });
  CheckCase("add", 2, [](Tape& t, auto& v) { return ops::Add(t, v[0], v[1]); });
}

TEST(TorchOps, BatchNorm) {
  for (std::string mode : {"train", "eval"}) {
    const std::string name = "bn_" + mode;
    BatchNormState st;
    st.running_mean = Ops().at(name + ".running_mean0");
    st.running_var = Ops().at(name + ".running_var0");
    CheckCase(name, 3, [&](Tape& t, auto& v) {
      return ops::BatchNorm2d(t, v[0], v[1], v[2], st, mode == "train");
    });
    ExpectClose(name + ".running_mean", st.running_mean, Ops().at(name + ".running_mean"));
    ExpectClose(name + ".running_var", st.running_var, Ops().at(name + ".running_var"));
  }
}

TEST(TorchOps, DetectionLoss) {
  const Fixture& f = Ops();
  DetectionTargets tg{f.at("loss.conf"), f.at("loss.xy"), f.at("loss.cls")};
  Tape t;
  Var out = t.InputRef(f.at("loss.out"), true);
  LossTerms l = DetectionLoss(t, out, tg);
  ExpectClose("loss.total", t.value(l.total), f.at("loss.total"));
  ExpectClose("loss.ce", t.value(l.ce), f.at("loss.ce"));
  ExpectClose("loss.lxy", t.value(l.xy), f.at("loss.lxy"));
  ExpectClose("loss.lconf", t.value(l.conf), f.at("loss.lconf"));
  ops::Backward(t, l.total);
  ExpectClose("loss.dout", t.grad(out), f.at("loss.dout"));
}

TEST(TorchOps, AdadeltaWithWeightDecay) {
  Parameter p{"p", Ops().at("adadelta.p0"), {}};
  Adadelta opt({&p}, AdadeltaOptions{1.0f, 0.9f, 1e-6f, 0.01f});
  for (int i = 0; i < 5; ++i) {
    p.grad = Ops().at("adadelta.g" + std::to_string(i));
    opt.Step();
    ExpectClose("adadelta.p" + std::to_string(i + 1), p.value,
                Ops().at("adadelta.p" + std::to_string(i + 1)), 1e-6, 1e-5);
  }
}

TEST(FixtureFile, BadFilesAreNamed) {
  const std::string path = ::testing::TempDir() + "/bad.nvfx";
  { std::ofstream(path, std::ios::binary) << "NVFX\x02"; }
  try {
    Fixture::Load(path);
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": header"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Ops().at("no.such.tensor"), common::Error);
}

}  // namespace
}  // namespace navfeat::nn
