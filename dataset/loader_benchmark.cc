// Loader throughput: samples/s of BatchLoader (read + CRC + decode + augment + raster +
// targets), by thread count, and the parts of one sample on one thread. On a synthetic
// dataset (30 m corridor, 541 beams, 320 x 320 maps), or on the dataset folder named by
// NAVFEAT_LOADER_BENCH_DATA (e.g. a generated one: real SLAM maps, real scans).
// Run: build-<name>/dataset/loader_benchmark; beside the training step:
// scripts/bench-loader-vs-train.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "dataset/loader.h"
#include "dataset/synthetic.h"

namespace navfeat::dataset {
namespace {

const std::string& BenchData() {
  static const std::string dir = []() -> std::string {
    if (const char* env = std::getenv("NAVFEAT_LOADER_BENCH_DATA")) return env;
    const std::string d = (std::filesystem::temp_directory_path() /
                           ("navfeat_loader_bench_" + std::to_string(::getpid())))
                              .string();
    common::Rng rng(1);
    const SyntheticWorld w = MakeCorridorWorld(rng, 30.0, 1.0);
    std::vector<Frame> frames;
    for (const Eigen::Vector3d& p : w.trajectory) frames.push_back(MakeSyntheticFrame(w, p));
    WriteShard(d + "/s.nvfd", frames);
    WriteManifest(d, {{"s.nvfd", frames.size()}});
    std::atexit([] { std::filesystem::remove_all(BenchData()); });
    return d;
  }();
  return dir;
}

void BM_Loader(benchmark::State& state) {
  const Dataset data(BenchData());
  LoaderOptions o;
  o.threads = static_cast<int>(state.range(0));
  BatchLoader loader(data, FramesOfSplit(data, std::nullopt), o);
  size_t samples = 0;
  uint64_t epoch = 0;
  loader.StartEpoch(epoch);
  for (auto _ : state) {
    std::optional<Batch> b = loader.Next();
    if (!b) {
      loader.StartEpoch(++epoch);
      b = loader.Next();
    }
    benchmark::DoNotOptimize(b->laser.data());
    samples += b->size;
  }
  state.counters["samples/s"] = benchmark::Counter(samples, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Loader)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_MakeSample(benchmark::State& state) {
  const Dataset data(BenchData());
  const Frame f = data.Read(data.size() / 3);
  common::Rng rng(2);
  const InputOptions in;
  for (auto _ : state) {
    const Sample s = MakeSample(f, SampleAugmentation(AugmentOptions{}, rng), in);
    benchmark::DoNotOptimize(s.laser.data());
  }
  state.counters["samples/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MakeSample)->Unit(benchmark::kMicrosecond);

void BM_RasterizeScan(benchmark::State& state) {
  const Dataset data(BenchData());
  const Frame f = data.Read(data.size() / 3);
  common::Rng rng(2);
  const InputOptions in;
  std::vector<float> out(in.size_px * in.size_px);
  for (auto _ : state) {
    RasterizeScan(f.scan, SampleAugmentation(AugmentOptions{}, rng), in, out.data());
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_RasterizeScan)->Unit(benchmark::kMicrosecond);

void BM_ResampleLocalMap(benchmark::State& state) {
  const Dataset data(BenchData());
  const Frame f = data.Read(data.size() / 3);
  common::Rng rng(2);
  const InputOptions in;
  std::vector<float> out(in.size_px * in.size_px);
  for (auto _ : state) {
    ResampleLocalMap(f.gmap, SampleAugmentation(AugmentOptions{}, rng), in, out.data());
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_ResampleLocalMap)->Unit(benchmark::kMicrosecond);

void BM_ReadFrame(benchmark::State& state) {
  const Dataset data(BenchData());
  size_t i = 0;
  for (auto _ : state) {
    const Frame f = data.Read(i++ % data.size());
    benchmark::DoNotOptimize(f.gmap.cells.data());
  }
  state.counters["frames/s"] = benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReadFrame)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace navfeat::dataset

BENCHMARK_MAIN();
