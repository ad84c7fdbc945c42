// Benchmarks of the SLAM on the raw mit-csail log (../shared/real-logs/mit-csail): the
// whole run per iteration, with the Kümmerle et al. relation errors as counters. Peer:
// GMapping's figures in ../shared/reference/ANCHORS.md (55.7 s default, 4 min 43 s every scan).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "slam/local_map.h"
#include "slam/log/carmen.h"
#include "slam/log_input.h"
#include "slam/slam.h"
#include "slam/trajectory_io.h"
#include "slam/tuning.h"

namespace navfeat::slam {
namespace {

const std::string kDir = std::string(NAVFEAT_SHARED_DIR) + "/real-logs/mit-csail/";

void RunMit(benchmark::State& state, double update_m, double update_rad, bool loops = true) {
  if (!std::filesystem::exists(kDir + "mit-csail.clf")) {
    state.SkipWithError("../shared/real-logs/mit-csail is absent");
    return;
  }
  const LogScans input = ScansFromLog(log::ReadCarmenLog(kDir + "mit-csail.clf"));
  const std::vector<Relation> rel = ReadRelations(kDir + "mit-csail.relations");
  RelationStats r;
  SlamStats st;
  for (auto _ : state) {
    Options o;
    o.update_distance_m = update_m;
    o.update_angle_rad = update_rad;
    o.loop_closure = loops;
    // NAVFEAT_SLAM_SET="name=value,...": the knobs of `navfeat slam --set` (tuning.h).
    if (const char* sets = std::getenv("NAVFEAT_SLAM_SET")) ApplySets(SplitSets(sets), &o);
    Slam slam(o);
    for (const Scan& s : input.scans) slam.AddScan(s);
    benchmark::DoNotOptimize(slam.Map().width());
    slam.Flush();
    const std::vector<TrajectoryPoint> traj = slam.Trajectory();
    r = EvaluateRelations(traj, rel);
    // NAVFEAT_SLAM_TRAJ=path: keep the trajectory for a closer look.
    if (const char* out = std::getenv("NAVFEAT_SLAM_TRAJ")) WriteTrajectory(out, traj);
    st = slam.stats();
    // NAVFEAT_SLAM_PNG=path: the final map as an image.
    if (const char* png = std::getenv("NAVFEAT_SLAM_PNG")) cv::imwrite(png, RenderMap(slam.Map()));
    if (std::getenv("NAVFEAT_SLAM_WARN")) {
      for (const std::string& w : slam.warnings()) std::fprintf(stderr, "warning: %s\n", w.c_str());
    }
  }
  state.counters["trans_m"] = r.trans_mean_m;
  state.counters["trans_sd_m"] = r.trans_std_m;
  state.counters["rot_deg"] = r.rot_mean_rad * 180 / M_PI;
  state.counters["rot_sd_deg"] = r.rot_std_rad * 180 / M_PI;
  state.counters["trans_med_m"] = r.trans_median_m;
  state.counters["trans_p90_m"] = r.trans_p90_m;
  state.counters["rot_med_deg"] = r.rot_median_rad * 180 / M_PI;
  state.counters["short_m"] = r.short_trans_mean_m;
  state.counters["long_m"] = r.long_trans_mean_m;
  state.counters["down"] = st.closures_downweighted;
  state.counters["closures"] = st.loop_closures;
  state.counters["failed"] = st.failed_matches;
  state.counters["degenerate"] = st.degenerate_matches;
  state.counters["keyframes"] = st.keyframes;
  state.counters["match_s"] = st.match_s;
  state.counters["insert_s"] = st.insert_s;
  state.counters["loop_s"] = st.loop_s;
  state.counters["opt_s"] = st.optimize_s;
  state.counters["map_s"] = st.map_s;
}

// Memory on the largest log (outdoor, 2008 scans, 1450 keyframes): what the SLAM holds
// (Slam::MemoryBytes) and the process's peak resident set so far.
void BM_FreiburgCampusMemory(benchmark::State& state) {
  const std::string log =
      std::string(NAVFEAT_SHARED_DIR) + "/real-logs/fr-campus/freiburg-campus-corrected.log";
  if (!std::filesystem::exists(log)) {
    state.SkipWithError("../shared/real-logs/fr-campus is absent");
    return;
  }
  const LogScans input = ScansFromLog(log::ReadCarmenLog(log));
  for (auto _ : state) {
    Options o;
    if (const char* sets = std::getenv("NAVFEAT_SLAM_SET")) ApplySets(SplitSets(sets), &o);
    Slam slam(o);
    for (const Scan& s : input.scans) slam.AddScan(s);
    benchmark::DoNotOptimize(slam.Map().width());
    state.counters["slam_mib"] = slam.MemoryBytes() / 1048576.0;
    state.counters["keyframes"] = slam.stats().keyframes;
    state.counters["submaps"] = slam.stats().submaps;
  }
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  state.counters["peak_rss_mib"] = u.ru_maxrss / 1024.0;
}

void BM_MitCsailDefault(benchmark::State& state) { RunMit(state, 1.0, 0.5); }
void BM_MitCsailFine(benchmark::State& state) { RunMit(state, 0.25, 0.15); }
void BM_MitCsailNoLoop(benchmark::State& state) { RunMit(state, 1.0, 0.5, false); }
BENCHMARK(BM_MitCsailNoLoop)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_MitCsailDefault)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_MitCsailFine)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_FreiburgCampusMemory)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace navfeat::slam

BENCHMARK_MAIN();
