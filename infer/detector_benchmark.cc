// Latency of the runtime detector per model (the shipped networks' architectures, 160 px,
// and the light Combined one; randomly initialised: the cost does not depend on the
// weights) at 1 and 2 OpenMP threads: one Detect() = input images from a frame (laser
// rasterised, GMap resampled, as in training; the Combined model's two on two threads)
// + the folded network + decoding. BM_Inputs is the input part alone, on one thread.
// Run: build/infer/detector_benchmark; the paper's figure is 83 ms (12 Hz) on an
// i7-7700, the goal > 300 Hz for Combined on 2 cores.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>

#include "infer/detector.h"
#include "nn/network.h"

namespace navfeat::infer {
namespace {

// A frame like the simulator's: 541 beams over 270° hitting a 4 m x 3 m box, and a 16 x 16 m
// GMap at 0.05 m with walls.
DetectorInput Frame() {
  DetectorInput in;
  in.scan.range_max_m = 20.0f;
  for (int i = 0; i < 541; ++i) {
    const double a = -0.75 * M_PI + i * (1.5 * M_PI / 540);
    const double rx = std::abs(std::cos(a)) > 1e-9 ? 4.0 / std::abs(std::cos(a)) : 1e9;
    const double ry = std::abs(std::sin(a)) > 1e-9 ? 3.0 / std::abs(std::sin(a)) : 1e9;
    in.scan.angles_rad.push_back(static_cast<float>(a));
    in.scan.ranges_m.push_back(static_cast<float>(std::min(rx, ry)));
  }
  in.gmap.height_px = in.gmap.width_px = 320;
  in.gmap.resolution_m = 0.05;
  in.gmap.cells.assign(320 * 320, -1);
  for (int r = 100; r < 220; ++r) {
    for (int c = 80; c < 240; ++c) in.gmap.at(r, c) = (r == 100 || r == 219 || c == 80) ? 100 : 0;
  }
  return in;
}

// light: the widths of weights/combined-light.nvw (nn::NetworkConfig::ShippedLight);
// fine: the 10 x 10 grid (last trunk stride 1) of the session 12 files.
NetworkDetector Make(ModelKind kind, int threads, bool light = false, bool fine = false) {
  const int branches = BranchesOf(kind);
  nn::NetworkConfig c =
      light ? nn::NetworkConfig::ShippedLight(branches) : nn::NetworkConfig::Shipped(branches);
  if (fine) c.trunk_last_stride = 1;
  auto net = std::make_unique<nn::Network>(c);
  net->Init(1);
  NetworkDetectorOptions o;
  o.kind = kind;
  o.threads = threads;
  return NetworkDetector(std::move(net), o);
}

void BM_Detect(benchmark::State& state) {
  const ModelKind kind = static_cast<ModelKind>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const bool light = state.range(2) != 0, fine = state.range(3) != 0;
  NetworkDetector det = Make(kind, threads, light, fine);
  const DetectorInput in = Frame();
  for (auto _ : state) benchmark::DoNotOptimize(det.Detect(in));
  state.SetLabel(std::string(ModelKindName(kind)) + (light ? "-light " : " ") +
                 (fine ? "10x10 " : "5x5 ") + std::to_string(threads) + " thr");
  state.counters["Hz"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Detect)
    ->ArgsProduct({{0, 1, 2}, {1, 2}, {0}, {0, 1}})
    ->ArgsProduct({{2}, {1, 2}, {1}, {0, 1}})
    ->ArgNames({"model", "threads", "light", "fine"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Inputs(benchmark::State& state) {
  NetworkDetector det = Make(ModelKind::kCombined, 1);
  const DetectorInput in = Frame();
  for (auto _ : state) benchmark::DoNotOptimize(det.BuildInputs(in));
}
BENCHMARK(BM_Inputs)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace navfeat::infer
BENCHMARK_MAIN();
