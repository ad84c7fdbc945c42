// Benchmarks of the engine on the reference networks (../shared/reference/ANCHORS.md):
// a training step (forward + loss + backward + Adadelta) at batch 60 and batch-1 folded
// inference (Winograd on the stride-1 3x3 layers; BM_InferenceDirect: all direct), for the
// one-branch (Laser / Map) and Combined models. Threads come from
// OMP_NUM_THREADS. Counter "GFLOPs" = 2 x multiply-adds (training: 3 x forward) / time.
// scripts/bench-nn runs this beside PyTorch and prints the ratios.
#include <benchmark/benchmark.h>
#include <immintrin.h>

#include <cstdio>
#include <vector>

#include "common/random.h"
#include "nn/adadelta.h"
#include "nn/conv.h"
#include "nn/conv_kernels.h"
#include "nn/conv_small.h"
#include "nn/conv_winograd.h"
#include "nn/inference.h"
#include "nn/loss.h"
#include "nn/network.h"
#include "nn/ops.h"

namespace navfeat::nn {
namespace {

// Every convolution of one forward pass, in order (each branch, trunk, head).
std::vector<conv::ConvGeom> ForwardConvs(Network& net) {
  const NetworkConfig& c = net.config();
  std::vector<conv::ConvGeom> convs;
  auto block = [&](const ResidualBlock& b, int& s) {
    convs.push_back({b.cin, b.cout, 3, b.stride, 1, s, s});
    const int o = convs.back().ho();
    convs.push_back({b.cout, b.cout, 3, 1, 1, o, o});
    if (b.projection) convs.push_back({b.cin, b.cout, 1, b.stride, 0, s, s});
    s = o;
  };
  int s = 0;
  for (auto& br : net.branch_blocks()) {
    s = c.input_size;
    for (auto& b : br) block(*b, s);
  }
  for (auto& b : net.trunk_blocks()) block(*b, s);
  convs.push_back({c.trunk_widths[1], c.outputs, c.head_kernel, 1, 0, s, s});
  return convs;
}

// Multiply-adds of one forward sample.
double ForwardMacs(Network& net) {
  double macs = 0;
  for (const conv::ConvGeom& g : ForwardConvs(net)) macs += g.Macs();
  return macs;
}

Tensor RandomInput(int n, int size, uint64_t seed) {
  common::Rng rng(seed);
  Tensor t(n, 1, size, size);
  for (int64_t i = 0; i < t.size(); ++i) t[i] = rng.Bernoulli(0.3) ? 1.0f : 0.0f;
  return t;
}

// "cin->cout kK sS size what" and the layer's GFLOP/s over `batch` samples.
void LabelLayer(benchmark::State& state, const conv::ConvGeom& g, const char* what, int batch) {
  char label[64];
  std::snprintf(label, sizeof(label), "%d->%d k%d s%d %d %s", g.cin, g.cout, g.k, g.stride, g.h,
                what);
  state.SetLabel(label);
  state.counters["GFLOPs"] = benchmark::Counter(2.0 * g.Macs() * batch * 1e-9,
                                                benchmark::Counter::kIsIterationInvariantRate);
}

// The reference network's convolutions (one branch + trunk + head): cin, cout, k, stride,
// pad, input size. Per-layer cases show where a training step's time goes.
constexpr int kLayers[][6] = {
    {1, 16, 3, 2, 1, 244},   {16, 16, 3, 1, 1, 122},  {1, 16, 1, 2, 0, 244},
    {16, 32, 3, 2, 1, 122},  {32, 32, 3, 1, 1, 61},   {16, 32, 1, 2, 0, 122},
    {32, 64, 3, 2, 1, 61},   {64, 64, 3, 1, 1, 31},   {32, 64, 1, 2, 0, 61},
    {128, 128, 3, 2, 1, 31}, {128, 128, 3, 1, 1, 16}, {128, 128, 1, 2, 0, 31},
    {128, 128, 3, 2, 1, 16}, {128, 128, 3, 1, 1, 8},  {128, 128, 1, 2, 0, 16},
    {128, 6, 4, 1, 0, 8}};

// range(0): layer, range(1): 0 forward, 1 input gradient, 2 weight gradient, 3 Winograd
// forward (stride-1 3x3 layers only); range(2): batch.
void BM_ConvLayer(benchmark::State& state) {
  const int* l = kLayers[state.range(0)];
  const conv::ConvGeom g{l[0], l[1], l[2], l[3], l[4], l[5], l[5]};
  const int pass = static_cast<int>(state.range(1)), batch = static_cast<int>(state.range(2));
  if (pass == 3 && !conv_winograd::Applies(g)) {
    state.SkipWithError("not a 3x3 stride-1 layer");
    return;
  }
  common::Rng rng(5);
  Tensor x(batch, g.cin, g.h, g.w), w(g.cout, g.cin, g.k, g.k), y(batch, g.cout, g.ho(), g.wo());
  for (int64_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(rng.Uniform());
  for (int64_t i = 0; i < w.size(); ++i) w[i] = static_cast<float>(rng.Uniform());
  for (int64_t i = 0; i < y.size(); ++i) y[i] = static_cast<float>(rng.Uniform());
  Tensor dw(w.shape()), packed;
  conv::Scratch s;
  if (pass == 3) conv_winograd::Pack(g, w.data(), &packed);
  auto run = [&] {
    if (pass == 0) conv::Forward(g, batch, x.data(), w.data(), {}, y.data(), s);
    if (pass == 1) conv::BackwardData(g, batch, y.data(), w.data(), x.data(), false, s);
    if (pass == 2) conv::BackwardWeights(g, batch, x.data(), y.data(), dw.data(), nullptr, s);
    if (pass == 3) conv_winograd::Forward(g, batch, x.data(), packed.data(), {}, y.data(), s);
  };
  run();
  for (auto _ : state) run();
  const char* const kPasses[] = {"fwd", "bwd-data", "bwd-w", "fwd-winograd"};
  LabelLayer(state, g, kPasses[pass], batch);
}

// The machine's FMA ceiling on one core: independent FMA chains (10 x 8 floats with
// AVX2, enough to cover the FMA latency), the "% of ceiling" reference of bench-nn.
__attribute__((target("avx2,fma"), noinline)) double FmaLoopAvx2(int64_t iters, float scale) {
  __m256 a[10];
  for (int i = 0; i < 10; ++i) a[i] = _mm256_set1_ps(0.001f * static_cast<float>(i));
  const __m256 b = _mm256_set1_ps(scale), c = _mm256_set1_ps(1.0f - scale);
  for (int64_t k = 0; k < iters; ++k)
#pragma GCC unroll 10
    for (int i = 0; i < 10; ++i) a[i] = _mm256_fmadd_ps(a[i], b, c);
  float sum = 0.0f;
  for (int i = 0; i < 10; ++i) sum += _mm256_cvtss_f32(a[i]);
  return sum;
}

void BM_FmaPeak(benchmark::State& state) {
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) {
    state.SkipWithError("no AVX2 + FMA");
    return;
  }
  constexpr int64_t kIters = 10'000'000;
  volatile float scale = 0.9999f;  // not a constant the compiler could fold
  for (auto _ : state) benchmark::DoNotOptimize(FmaLoopAvx2(kIters, scale));
  state.counters["GFLOPs"] =
      benchmark::Counter(kIters * 10 * 16 * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

// Args (branches, shipped): the paper's reference network or the shipped 160 px variant.
NetworkConfig BenchConfig(const benchmark::State& state) {
  const int branches = static_cast<int>(state.range(0));
  if (state.range(1) == 0) return NetworkConfig::Reference(branches);
  return state.range(1) == 1 ? NetworkConfig::Shipped(branches)
                             : NetworkConfig::ShippedLight(branches);
}

// A training step; RunTrainStep(state, false): every forward convolution direct
// (BM_TrainStepDirect), as before Winograd.
void RunTrainStep(benchmark::State& state, bool winograd) {
  conv::UseWinograd(winograd);
  const int branches = static_cast<int>(state.range(0)), batch = 60;
  Network net(BenchConfig(state));
  net.Init(1);
  const int s = net.config().input_size, g = net.config().grid();
  std::vector<Tensor> x;
  for (int b = 0; b < branches; ++b) x.push_back(RandomInput(batch, s, 10 + b));
  common::Rng rng(3);
  DetectionTargets tg{Tensor(batch, 1, g, g), Tensor(batch, 2, g, g), Tensor(batch, 1, g, g)};
  for (int64_t i = 0; i < tg.conf.size(); ++i) tg.conf[i] = rng.Bernoulli(0.2) ? 1.0f : 0.0f;
  for (int64_t i = 0; i < tg.xy.size(); ++i) tg.xy[i] = static_cast<float>(rng.Uniform());
  for (int64_t i = 0; i < tg.cls.size(); ++i) tg.cls[i] = static_cast<float>(rng.UniformInt(3));
  Tape tape;
  Adadelta opt(net.Parameters());
  auto step = [&] {
    tape.Clear();
    opt.ZeroGrad();
    std::vector<Var> in;
    for (auto& t : x) in.push_back(tape.InputRef(t));
    Var out = net.Forward(tape, in, true);
    ops::Backward(tape, DetectionLoss(tape, out, tg).total);
    opt.Step();
  };
  step();  // first touch of every buffer
  for (auto _ : state) step();
  state.counters["GFLOPs"] = benchmark::Counter(3 * 2 * ForwardMacs(net) * batch * 1e-9,
                                                benchmark::Counter::kIsIterationInvariantRate);
  conv::UseWinograd(true);
}

void BM_TrainStep(benchmark::State& state) { RunTrainStep(state, true); }
void BM_TrainStepDirect(benchmark::State& state) { RunTrainStep(state, false); }

// Batch-1 inference; winograd = false: the all-direct engine (BM_InferenceDirect).
void RunInference(benchmark::State& state, const NetworkConfig& config, bool winograd, bool parts) {
  Network net(config);
  net.Init(1);
  InferenceEngine engine(net, 1, winograd, parts);
  std::vector<Tensor> x;
  std::vector<const Tensor*> in;
  for (int b = 0; b < config.branches; ++b) x.push_back(RandomInput(1, config.input_size, 20 + b));
  for (auto& t : x) in.push_back(&t);
  engine.Run(in);
  for (auto _ : state) benchmark::DoNotOptimize(engine.Run(in).data());
  state.counters["GFLOPs"] = benchmark::Counter(2 * ForwardMacs(net) * 1e-9,
                                                benchmark::Counter::kIsIterationInvariantRate);
}

// Batch-1 inference of the shipped one-branch network (range(0) = 1) or Combined (2), with
// range(1) = 1 the 2-thread schedule of parts (InferenceEngine's default), 0 without it:
// every convolution's work items split between the threads.
void BM_InferenceParts(benchmark::State& state) {
  RunInference(state, NetworkConfig::Shipped(static_cast<int>(state.range(0))), true,
               state.range(1) == 1);
}

// One convolution of the shipped one-branch network at batch 1: where a batch-1
// inference's time goes. range(0): the layer's index in ForwardConvs() order; range(1):
// 0 the row-vector direct kernel, 1 Winograd, 2 the small-plane kernel (nn/conv_small.h).
void BM_ShippedLayer(benchmark::State& state) {
  Network net(NetworkConfig::Shipped(1));
  const std::vector<conv::ConvGeom> convs = ForwardConvs(net);
  if (state.range(0) >= static_cast<int64_t>(convs.size())) {
    state.SkipWithError("no such layer");
    return;
  }
  const conv::ConvGeom g = convs[state.range(0)];
  const int mode = static_cast<int>(state.range(1));
  if (mode == 1 && !conv_winograd::Applies(g)) {
    state.SkipWithError("not a 3x3 stride-1 layer");
    return;
  }
  common::Rng rng(5);
  Tensor x(1, g.cin, g.h, g.w), w(g.cout, g.cin, g.k, g.k), y(1, g.cout, g.ho(), g.wo());
  Tensor bias(1, g.cout, 1, 1), packed;
  for (int64_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(rng.Uniform());
  for (int64_t i = 0; i < w.size(); ++i) w[i] = static_cast<float>(rng.Uniform());
  conv::Scratch s;
  if (mode == 0) conv::PackForward(g, w.data(), &packed, s);
  if (mode == 1) conv_winograd::Pack(g, w.data(), &packed);
  if (mode == 2) conv_small::Pack(g, w.data(), &packed);
  const conv::Epilogue e{bias.data(), nullptr, true};
  auto run = [&] {
    if (mode == 0) conv::ForwardPacked(g, 1, x.data(), packed.data(), e, y.data(), s);
    if (mode == 1) conv_winograd::Forward(g, 1, x.data(), packed.data(), e, y.data(), s);
    if (mode == 2) conv_small::Forward(g, 1, x.data(), packed.data(), e, y.data(), s);
  };
  run();
  for (auto _ : state) run();
  const char* const kModes[] = {"rows", "winograd", "small"};
  LabelLayer(state, g, kModes[mode], 1);
}

// A downsampling block's first convolution and its 1x1 shortcut at batch 1, the shipped
// one-branch network's blocks: range(0) block, range(1) 0 rows / 2 small kernel,
// range(2) 0 one after the other, 1 in one pass (conv::ForwardWithShortcut).
void BM_ShippedShortcut(benchmark::State& state) {
  Network net(NetworkConfig::Shipped(1));
  const std::vector<conv::ConvGeom> convs = ForwardConvs(net);
  std::vector<int> firsts;  // index of each block's conv1 in convs
  for (size_t i = 0; i + 2 < convs.size(); ++i)
    if (convs[i].k == 3 && convs[i].stride == 2 && convs[i + 2].k == 1) firsts.push_back(i);
  if (state.range(0) >= static_cast<int64_t>(firsts.size())) {
    state.SkipWithError("no such block");
    return;
  }
  const conv::ConvGeom g = convs[firsts[state.range(0)]], gs = convs[firsts[state.range(0)] + 2];
  const auto kernel =
      state.range(1) == 2 ? conv::ForwardKernel::kSmall : conv::ForwardKernel::kRows;
  common::Rng rng(5);
  Tensor x(1, g.cin, g.h, g.w), w(g.cout, g.cin, 3, 3), ws(g.cout, g.cin, 1, 1);
  Tensor y(1, g.cout, g.ho(), g.wo()), ys(y.shape()), bias(1, g.cout, 1, 1), packed, packed_s;
  for (int64_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(rng.Uniform());
  for (int64_t i = 0; i < w.size(); ++i) w[i] = static_cast<float>(rng.Uniform());
  for (int64_t i = 0; i < ws.size(); ++i) ws[i] = static_cast<float>(rng.Uniform());
  conv::Scratch s;
  conv::PackFor(kernel, g, w.data(), &packed, s);
  conv::PackFor(kernel, gs, ws.data(), &packed_s, s);
  const conv::Epilogue e{bias.data(), nullptr, true}, es{bias.data(), nullptr, false};
  auto run = [&] {
    if (state.range(2) == 1) {
      conv::ForwardWithShortcut(kernel, g, 1, x.data(), packed.data(), e, y.data(),
                                {packed_s.data(), es, ys.data()}, s);
    } else {
      conv::ForwardWith(kernel, g, 1, x.data(), packed.data(), e, y.data(), s);
      conv::ForwardWith(kernel, gs, 1, x.data(), packed_s.data(), es, ys.data(), s);
    }
  };
  run();
  for (auto _ : state) run();
  LabelLayer(state, g, state.range(2) == 1 ? "+ shortcut, one pass" : "+ shortcut", 1);
}

void BM_Inference(benchmark::State& state) { RunInference(state, BenchConfig(state), true, true); }
void BM_InferenceDirect(benchmark::State& state) {
  RunInference(state, BenchConfig(state), false, true);
}

BENCHMARK(BM_FmaPeak)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ConvLayer)
    ->ArgNames({"layer", "pass", "batch"})
    ->ArgsProduct({benchmark::CreateDenseRange(0, 15, 1), {0, 1, 2}, {60}})
    ->ArgsProduct({benchmark::CreateDenseRange(0, 15, 1), {0}, {1}})
    ->ArgsProduct({{1, 4, 7, 10, 13}, {3}, {1, 60}})
    ->Unit(benchmark::kMillisecond);
// Both networks (the paper's reference and the shipped variant), one and two branches.
void BothNetworks(benchmark::internal::Benchmark* b) {
  b->ArgNames({"branches", "shipped"})->ArgsProduct({{1, 2}, {0, 1, 2}});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_TrainStep)->Apply(BothNetworks)->MinTime(3.0);
BENCHMARK(BM_TrainStepDirect)->Apply(BothNetworks)->MinTime(3.0);
BENCHMARK(BM_Inference)->Apply(BothNetworks)->MinTime(2.0);
BENCHMARK(BM_ShippedLayer)
    ->ArgNames({"layer", "winograd"})
    ->ArgsProduct({benchmark::CreateDenseRange(0, 15, 1), {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(0.3);
BENCHMARK(BM_ShippedShortcut)
    ->ArgNames({"block", "kernel", "fused"})
    ->ArgsProduct({benchmark::CreateDenseRange(0, 4, 1), {0, 2}, {0, 1}})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(0.3);
BENCHMARK(BM_InferenceDirect)->Apply(BothNetworks)->MinTime(2.0);
BENCHMARK(BM_InferenceParts)
    ->ArgNames({"branches", "parts"})
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace navfeat::nn

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::AddCustomContext("kernels", navfeat::nn::conv_kernels::PathName());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
