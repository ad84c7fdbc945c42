#include "nn/inference.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>

#include "common/random.h"
#include "nn/fixture.h"
#include "nn/ops.h"

namespace navfeat::nn {
namespace {

// The folded engine against the tape in eval mode, and against torch's eval output.
TEST(InferenceEngine, MatchesEvalModeAndTorch) {
  const Fixture f = Fixture::Load("testdata/net.nvfx");
  Network net(NetworkConfig::Tiny(2));
  for (auto& [name, t] : net.StateTensors()) *t = f.at("after1." + name);
  InferenceEngine engine(net, 3);
  const Tensor& out = engine.Run({&f.at("x0"), &f.at("x1")});
  const Diff d = Compare("engine vs torch eval", out, f.at("eval_out"), 2e-5, 1e-4);
  EXPECT_TRUE(d.within);
  // Batch 1 (written straight into the trunk input) gives the first sample's output.
  Tensor x0(1, 1, 40, 40), x1(1, 1, 40, 40);
  std::copy_n(f.at("x0").data(), 1600, x0.data());
  std::copy_n(f.at("x1").data(), 1600, x1.data());
  const Tensor first = engine.Run({&x0, &x1});
  for (int64_t i = 0; i < first.size(); ++i) EXPECT_NEAR(first[i], f.at("eval_out")[i], 2e-5);
}

TEST(InferenceEngine, OneBranchMatchesTapeAndRepeats) {
  for (int last_stride : {2, 1}) {
    SCOPED_TRACE("last stride " + std::to_string(last_stride));
    NetworkConfig c = NetworkConfig::Tiny(1);
    c.input_size = 72;
    c.trunk_last_stride = last_stride;
    Network net(c);
    net.Init(5);
    common::Rng rng(6);
    for (auto* b : {net.branch_blocks()[0][1].get(), net.trunk_blocks()[0].get()}) {
      for (int i = 0; i < b->cout; ++i) {
        b->bn2.state.running_mean[i] = static_cast<float>(rng.Uniform(-0.2, 0.2));
        b->bn2.state.running_var[i] = static_cast<float>(rng.Uniform(0.5, 2.0));
        b->bn2.weight.value[i] = static_cast<float>(rng.Uniform(0.5, 1.5));
      }
    }
    Tensor x(2, 1, 72, 72);
    for (int64_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(rng.Uniform());
    Tape t;
    Var y = net.Forward(t, {t.InputRef(x)}, false);
    InferenceEngine engine(net, 2);
    const Tensor a = engine.Run({&x});
    const Tensor b = engine.Run({&x});
    EXPECT_TRUE(Compare("engine vs tape", a, t.value(y), 1e-5, 1e-4).within);
    EXPECT_EQ(a.shape().h, c.grid());
    for (int64_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]);
  }
}

// The reference one-branch network (244 x 244): Winograd against the all-direct engine,
// and the same bytes at 1 and 2 threads.
TEST(InferenceEngine, WinogradMatchesDirectAndIsThreadInvariant) {
  Network net(NetworkConfig::Reference(1));
  net.Init(7);
  common::Rng rng(8);
  Tensor x(1, 1, 244, 244);
  for (int64_t i = 0; i < x.size(); ++i) x[i] = rng.Bernoulli(0.3) ? 1.0f : 0.0f;
  InferenceEngine direct(net, 1, /*winograd=*/false), wino(net, 1);
  const Tensor want = direct.Run({&x});
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const Tensor one = wino.Run({&x});
  omp_set_num_threads(2);
  const Tensor two = wino.Run({&x});
  omp_set_num_threads(threads);
  ASSERT_EQ(one.shape(), want.shape());
  EXPECT_EQ(std::memcmp(one.data(), two.data(), sizeof(float) * one.size()), 0);
  double scale = 0;
  for (int64_t i = 0; i < want.size(); ++i) scale = std::max(scale, double{std::fabs(want[i])});
  ASSERT_GT(scale, 0.0);
  EXPECT_TRUE(Compare("winograd vs direct", one, want, 1e-4 * scale, 1e-3).within);
}

// A batch-1 Combined model runs its branches side by side on 2 threads: the same bytes as
// on one thread and as sample 0 of a batch of 2 (branches one after the other), and the
// caller's thread count is left as it was.
TEST(InferenceEngine, BranchesSideBySideSameBytes) {
  Network net(NetworkConfig::Shipped(2));
  net.Init(9);
  common::Rng rng(10);
  const int s = net.config().input_size;
  Tensor a(1, 1, s, s), b(1, 1, s, s), a2(2, 1, s, s), b2(2, 1, s, s);
  for (int64_t i = 0; i < a.size(); ++i) {
    a[i] = a2[i] = a2[a.size() + i] = rng.Bernoulli(0.3) ? 1.0f : 0.0f;
    b[i] = b2[i] = b2[a.size() + i] = static_cast<float>(rng.Uniform());
  }
  InferenceEngine one_at_a_time(net, 2), side_by_side(net, 1);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const Tensor one = side_by_side.Run({&a, &b});
  omp_set_num_threads(2);
  const Tensor two = side_by_side.Run({&a, &b});
  EXPECT_EQ(omp_get_max_threads(), 2);
  const Tensor batch = one_at_a_time.Run({&a2, &b2});
  omp_set_num_threads(threads);
  ASSERT_EQ(one.shape(), two.shape());
  EXPECT_EQ(std::memcmp(one.data(), two.data(), sizeof(float) * one.size()), 0);
  EXPECT_EQ(std::memcmp(one.data(), batch.data(), sizeof(float) * one.size()), 0);
}

// One batch-1 binary image (30 % ones) per branch.
std::vector<Tensor> RandomImages(const NetworkConfig& c, uint64_t seed) {
  common::Rng rng(seed);
  std::vector<Tensor> x;
  for (int b = 0; b < c.branches; ++b) {
    x.emplace_back(1, 1, c.input_size, c.input_size);
    for (int64_t i = 0; i < x.back().size(); ++i) x.back()[i] = rng.Bernoulli(0.3) ? 1.0f : 0.0f;
  }
  return x;
}

std::vector<const Tensor*> Pointers(const std::vector<Tensor>& x) {
  std::vector<const Tensor*> p;
  for (const Tensor& t : x) p.push_back(&t);
  return p;
}

// Batch 1 at 2 threads runs each convolution as two parts, one per thread: the same bytes
// as the same engine and as one without parts on 1 thread, for both shipped widths and
// both model kinds, and for sample 0 of a batch-capable engine given one sample.
TEST(InferenceEngine, TwoThreadPartsSameBytes) {
  const int threads = omp_get_max_threads();
  // Tiny: planes too small to split run on thread 0 alone.
  for (const NetworkConfig& c :
       {NetworkConfig::Shipped(1), NetworkConfig::ShippedLight(1), NetworkConfig::Shipped(2),
        NetworkConfig::Reference(1), NetworkConfig::Tiny(1), NetworkConfig::Tiny(2)}) {
    Network net(c);
    net.Init(11);
    const std::vector<Tensor> x = RandomImages(c, 12);
    const std::vector<const Tensor*> in = Pointers(x);
    InferenceEngine whole(net, 1, true, /*parts=*/false), parts(net, 1), batch(net, 3);
    omp_set_num_threads(1);
    const Tensor want = whole.Run(in);
    // 2 threads first, on fresh (zeroed) buffers: a value no part wrote would show.
    omp_set_num_threads(2);
    const Tensor two = parts.Run(in);
    const Tensor again = parts.Run(in);
    const Tensor from_batch = batch.Run(in);
    EXPECT_EQ(omp_get_max_threads(), 2);
    omp_set_num_threads(1);
    const Tensor one = parts.Run(in);
    omp_set_num_threads(threads);
    const std::string what = c.Describe();
    for (const Tensor* got : {&one, &two, &again, &from_batch}) {
      ASSERT_EQ(got->shape(), want.shape()) << what;
      EXPECT_EQ(std::memcmp(got->data(), want.data(), sizeof(float) * want.size()), 0) << what;
    }
  }
}

// Called from inside another parallel region (two engines, one per outer thread), the
// 2-thread schedule gets a team of one: that thread runs both parts itself, same bytes.
TEST(InferenceEngine, InsideAnotherParallelRegionSameBytes) {
  const int threads = omp_get_max_threads();
  for (int branches : {1, 2}) {
    Network net(NetworkConfig::Shipped(branches));
    net.Init(13);
    const std::vector<Tensor> x = RandomImages(net.config(), 14);
    const std::vector<const Tensor*> in = Pointers(x);
    InferenceEngine whole(net, 1, true, /*parts=*/false), a(net, 1), b(net, 1);
    omp_set_num_threads(1);
    const Tensor want = whole.Run(in);
    omp_set_num_threads(2);
    Tensor got[2];
#pragma omp parallel num_threads(2)
    {
      omp_set_num_threads(2);  // each outer thread asks for 2: the nested team has 1
      const int t = omp_get_thread_num();
      got[t] = (t == 0 ? a : b).Run(in);
    }
    omp_set_num_threads(threads);
    for (const Tensor& g : got) {
      ASSERT_EQ(g.shape(), want.shape());
      EXPECT_EQ(std::memcmp(g.data(), want.data(), sizeof(float) * want.size()), 0)
          << branches << " branches";
    }
  }
}

}  // namespace
}  // namespace navfeat::nn
