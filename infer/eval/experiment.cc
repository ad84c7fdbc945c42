#include "infer/eval/experiment.h"

#include <chrono>
#include <filesystem>

#include "sim/common/error.h"

namespace navfeat::infer::eval {

std::string MapOfLabels(const std::string& labels_path) {
  const sim::map::MapLabels l = sim::map::LoadLabels(labels_path);
  if (l.map.empty()) {
    throw sim::common::FileError(labels_path, "map", "the labels name no map");
  }
  return (std::filesystem::path(labels_path).parent_path() / l.map).lexically_normal().string();
}

std::vector<std::string> MapsWithSplit(const std::vector<std::string>& labels_files,
                                       const MapScoreOptions& score) {
  std::vector<std::string> out;
  for (const std::string& f : labels_files) {
    const sim::map::MapLabels l = sim::map::LoadLabels(f);
    for (const sim::map::Feature& x : l.features) {
      if (!score.split || l.SplitAt(x.position_m) == score.split) {
        out.push_back(f);
        break;
      }
    }
  }
  return out;
}

void ScoreRun(const RunResult& run, const MapScoreOptions& score, MapRunRecord& record) {
  if (!run.labels || !run.world_from_map) {
    throw sim::common::Error(run.source + ": the run has no labels or no world frame to score");
  }
  record.unexplored = ScoreMap(TrackedToWorld(run.features, *run.world_from_map, score.only_final),
                               *run.labels, run.label_in_view, score)
                          .counts;
  if (!run.explored_features.empty()) {
    record.explored =
        ScoreMap(TrackedToWorld(run.explored_features, *run.world_from_map, score.only_final),
                 *run.labels, run.label_in_view, score)
            .counts;
  }
}

MapExperimentResult RunMapExperiment(
    const std::vector<std::string>& labels_files, FeatureDetector& detector,
    const MapExperimentOptions& options,
    const std::function<void(int, int, const MapRunRecord&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  MapExperimentResult r;
  r.maps = MapsWithSplit(labels_files, options.score);
  if (r.maps.empty()) throw sim::common::Error("eval map: no labels file has labels in the split");
  PipelineOptions po = options.pipeline;
  po.explored = options.explored;
  const int total = options.runs * static_cast<int>(r.maps.size());
  int done = 0;
  for (int s = 0; s < options.runs; ++s) {
    ClassCounts sum_u{}, sum_e{};
    for (size_t k = 0; k < r.maps.size(); ++k) {
      MapRunRecord rec;
      rec.labels_path = r.maps[k];
      rec.seed = options.first_seed + s;
      rec.sim_seed = rec.seed * 1000 + k;
      SimSource src;
      src.map_yaml = MapOfLabels(r.maps[k]);
      src.labels_path = r.maps[k];
      src.trajectory = options.trajectory;
      src.seed = rec.sim_seed;
      const RunResult run = RunSimulation(src, detector, po);
      ScoreRun(run, options.score, rec);
      rec.stats = run.stats;
      for (int c = 0; c < kNumClasses; ++c) {
        sum_u[c] += rec.unexplored[c];
        sum_e[c] += rec.explored[c];
      }
      r.runs.push_back(rec);
      if (progress) progress(++done, total, rec);
    }
    r.unexplored.push_back(sum_u);
    r.explored.push_back(sum_e);
  }
  r.unexplored_summary = SummariseRuns(r.unexplored);
  r.explored_summary = SummariseRuns(r.explored);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

nlohmann::json ExperimentJson(const MapExperimentResult& r, const MapExperimentOptions& o,
                              const std::string& detector) {
  nlohmann::json runs = nlohmann::json::array();
  for (const MapRunRecord& x : r.runs) {
    nlohmann::json u, e;
    for (int c = 0; c < kNumClasses; ++c) {
      const char* name = sim::map::ToString(static_cast<FeatureClass>(c));
      u[name] = CountsJson(x.unexplored[c]);
      e[name] = CountsJson(x.explored[c]);
    }
    runs.push_back({{"labels", x.labels_path},
                    {"seed", x.seed},
                    {"sim_seed", x.sim_seed},
                    {"unexplored", u},
                    {"explored", e},
                    {"detector_frames", x.stats.detector_frames},
                    {"duration_s", x.stats.duration_s},
                    {"wall_s", x.stats.wall_s}});
  }
  return {{"experiment", "map"},
          {"detector", detector},
          {"runs", o.runs},
          {"first_seed", o.first_seed},
          {"trajectory", o.trajectory},
          {"split", o.score.split ? sim::map::ToString(*o.score.split) : "all"},
          {"match_radius_m", o.score.match.radius_m},
          {"only_final", o.score.only_final},
          {"maps", r.maps},
          {"unexplored", SummaryJson(r.unexplored_summary)},
          {"explored", o.explored ? SummaryJson(r.explored_summary) : nlohmann::json()},
          {"per_run", runs},
          {"wall_s", r.wall_s}};
}

}  // namespace navfeat::infer::eval
