// Cost of one Tracker::Update with the live points of a busy run: 30 s of detections at
// 10 Hz, 5 a frame (1,500 points) scattered ±0.3 m around 25 features of mixed classes
// 1.2 m apart along a corridor, under the paper's links and the default class-aware ones;
// and, for the mode split, every feature a corridor mouth scattered ±0.5 m, so that single
// linkage chains them all into one cluster that the mean shift has to split.
// Run: build/infer/tracker_benchmark (docs/runtime.md, "Tracker").
#include <benchmark/benchmark.h>

#include <cstdint>

#include "infer/tracker.h"

namespace navfeat::infer {
namespace {

// A fixed LCG in [0, 1): the same clouds on every machine.
double Uniform(uint64_t& state) {
  state = state * 6364136223846793005ULL + 1442695040888963407ULL;
  return static_cast<double>(state >> 11) / 9007199254740992.0;
}

void BM_Update(benchmark::State& state, const TrackLink& link, bool corridors_only,
               double scatter_m) {
  TrackerOptions o;
  o.link = link;
  o.view.half_extent_m = 100;  // nothing leaves the view: every point stays live
  Tracker tracker(o);
  uint64_t rng = 7;
  const auto frame = [&] {
    std::vector<dataset::Detection> dets(5);
    for (dataset::Detection& d : dets) {
      const int feature = static_cast<int>(Uniform(rng) * 25);
      const int cls = corridors_only ? 2 : feature % 3;
      d.cls = static_cast<FeatureClass>(cls);
      d.class_probability = {0.05f, 0.05f, 0.05f};
      d.class_probability[cls] = 0.9f;
      d.probability = 0.9f;
      d.position_m = {1.2 * feature + 2 * scatter_m * (Uniform(rng) - 0.5),
                      2 * scatter_m * (Uniform(rng) - 0.5)};
    }
    return dets;
  };
  double t_s = 0.0;
  for (int i = 0; i < 300; ++i, t_s += 0.1) tracker.Update(t_s, Pose2(), frame());
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.Update(t_s, Pose2(), frame()));
    t_s += 0.1;
  }
  state.counters["points"] = static_cast<double>(tracker.num_points());
}

BENCHMARK_CAPTURE(BM_Update, paper, TrackLink::Paper(), false, 0.3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Update, class_aware_default, TrackLink::Default(), false, 0.3)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Update, chained_corridors_no_split,
                  ParseTrackLink("closed=1+open=1+corridor=0.6+cross=0.5"), true, 0.5)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Update, chained_corridors_mode_split,
                  ParseTrackLink("closed=1+open=1+corridor=0.6+cross=0.5+corridor-modes=0.5"), true,
                  0.5)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace navfeat::infer

BENCHMARK_MAIN();
