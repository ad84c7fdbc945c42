#include "infer/eval/experiment.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>

#include "common/error.h"
#include "infer/feature_map.h"

namespace navfeat::infer::eval {

std::string MapOfLabels(const std::string& labels_path) {
  const common::map::MapLabels l = common::map::LoadLabels(labels_path);
  if (l.map.empty()) {
    throw common::FileError(labels_path, "map", "the labels name no map");
  }
  return (std::filesystem::path(labels_path).parent_path() / l.map).lexically_normal().string();
}

std::vector<std::string> MapsWithSplit(const std::vector<std::string>& labels_files,
                                       const MapScoreOptions& score) {
  std::vector<std::string> out;
  for (const std::string& f : labels_files) {
    const common::map::MapLabels l = common::map::LoadLabels(f);
    for (const common::map::Feature& x : l.features) {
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
    throw common::Error(run.source + ": the run has no labels or no world frame to score");
  }
  std::function<Pose2(const Eigen::Vector2d&)> world_from_map_at =
      [w = *run.world_from_map](const Eigen::Vector2d&) { return w; };
  if (score.alignment == Alignment::kLocal) {
    world_from_map_at = [local = LocalAlignmentOf(run)](const Eigen::Vector2d& p) {
      return local.WorldFromMapAt(p);
    };
  }
  const MapScore u = ScoreMap(TrackedToWorld(run.features, world_from_map_at, score.only_final),
                              *run.labels, run.label_in_view, score);
  record.unexplored = u.counts;
  record.unexplored_walls = ScorePlainWalls(run.seen_wall, u, *run.labels, score);
  // An explored pass that found nothing still misses every label it saw.
  if (run.explored_pass) {
    const MapScore e =
        ScoreMap(TrackedToWorld(run.explored_features, world_from_map_at, score.only_final),
                 *run.labels, run.label_in_view, score);
    record.explored = e.counts;
    record.explored_walls = ScorePlainWalls(run.seen_wall, e, *run.labels, score);
  }
}

MapExperimentResult RunMapExperiment(const std::vector<std::string>& labels_files,
                                     FeatureDetector& detector, const MapExperimentOptions& options,
                                     const ExperimentProgress& progress) {
  return std::move(RunMapExperiments(labels_files, {{&detector}}, options, progress).front());
}

std::vector<MapExperimentResult> RunMapExperiments(const std::vector<std::string>& labels_files,
                                                   const DetectorSets& sets,
                                                   const MapExperimentOptions& options,
                                                   const ExperimentProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  if (sets.empty() || sets[0].empty()) throw common::Error("eval map: no detector");
  const size_t num_det = sets[0].size();
  for (const std::vector<FeatureDetector*>& set : sets) {
    if (set.size() != num_det) throw common::Error("eval map: unequal detector sets");
  }
  const std::vector<std::string> maps = MapsWithSplit(labels_files, options.score);
  if (maps.empty()) throw common::Error("eval map: no labels file has labels in the split");
  PipelineOptions po = options.pipeline;
  po.explored = options.explored;
  // A robot stuck in one run must not throw away the others: that run is scored on what
  // it saw until then, and counted.
  po.end_on_sim_error = true;
  const int num_maps = static_cast<int>(maps.size());
  const int total = options.runs * num_maps;
  // records[j][d]: job j = seed index * maps + map index, detector d. Filled in any order,
  // read in job order: the results do not depend on the schedule.
  std::vector<std::vector<MapRunRecord>> records(total);
  std::vector<std::string> errors(total);
  std::mutex mu;
  int done = 0;
  const int workers = static_cast<int>(sets.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(workers)
  for (int j = 0; j < total; ++j) {
    const int s = j / num_maps, k = j % num_maps;
    try {
      int w = omp_get_thread_num();
      if (w >= workers) w = 0;  // never: num_threads bounds the team
      SimSource src;
      src.map_yaml = MapOfLabels(maps[k]);
      src.labels_path = maps[k];
      src.trajectory = options.trajectory;
      src.seed = (options.first_seed + s) * 1000 + k;
      const std::vector<RunResult> runs = RunSimulation(src, sets[w], po);
      std::vector<MapRunRecord>& recs = records[j];
      recs.resize(num_det);
      for (size_t d = 0; d < num_det; ++d) {
        recs[d].labels_path = maps[k];
        recs[d].seed = options.first_seed + s;
        recs[d].sim_seed = src.seed;
        ScoreRun(runs[d], options.score, recs[d]);
        recs[d].stats = runs[d].stats;
        recs[d].ended_early = runs[d].ended_early;
      }
    } catch (const std::exception& e) {
      errors[j] = e.what();
    }
    std::lock_guard<std::mutex> lock(mu);
    ++done;
    if (progress && errors[j].empty()) progress(done, total, records[j][0]);
  }
  for (int j = 0; j < total; ++j) {
    if (!errors[j].empty()) {
      throw common::Error("eval map: " + maps[j % num_maps] + " seed " +
                          std::to_string(options.first_seed + j / num_maps) + ": " + errors[j]);
    }
  }
  std::vector<std::string> names;
  for (const FeatureDetector* d : sets[0]) names.push_back(d->Name());
  std::vector<MapExperimentResult> out(num_det);
  for (size_t d = 0; d < num_det; ++d) {
    MapExperimentResult& r = out[d];
    r.maps = maps;
    r.shared_with = names;
    r.workers = workers;
    for (int s = 0; s < options.runs; ++s) {
      ClassCounts sum_u{}, sum_e{};
      for (int k = 0; k < num_maps; ++k) {
        const MapRunRecord& rec = records[s * num_maps + k][d];
        for (int c = 0; c < kNumClasses; ++c) {
          sum_u[c] += rec.unexplored[c];
          sum_e[c] += rec.explored[c];
        }
        r.unexplored_walls += rec.unexplored_walls;
        r.explored_walls += rec.explored_walls;
        r.runs.push_back(rec);
        r.cpu_s += rec.stats.cpu_s;
        r.ended_early += !rec.ended_early.empty();
      }
      r.unexplored.push_back(sum_u);
      r.explored.push_back(sum_e);
    }
    r.unexplored_summary = SummariseRuns(r.unexplored);
    r.explored_summary = SummariseRuns(r.explored);
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (MapExperimentResult& r : out) r.wall_s = wall_s;
  return out;
}

namespace {

nlohmann::json PlainWallJson(const PlainWallCount& c) {
  const double rate = c.per_20m();
  return {{"closed_rooms", c.closed_rooms},
          {"plain_wall_m", c.plain_wall_m},
          {"per_20m", std::isnan(rate) ? nlohmann::json() : nlohmann::json(rate)}};
}

}  // namespace

nlohmann::json ExperimentJson(const MapExperimentResult& r, const MapExperimentOptions& o,
                              const std::string& detector) {
  nlohmann::json runs = nlohmann::json::array();
  for (const MapRunRecord& x : r.runs) {
    nlohmann::json u, e;
    for (int c = 0; c < kNumClasses; ++c) {
      const char* name = common::map::ToString(static_cast<FeatureClass>(c));
      u[name] = CountsJson(x.unexplored[c]);
      e[name] = CountsJson(x.explored[c]);
    }
    const nlohmann::json explored_walls =
        o.explored ? PlainWallJson(x.explored_walls) : nlohmann::json();
    runs.push_back(
        {{"labels", x.labels_path},
         {"seed", x.seed},
         {"sim_seed", x.sim_seed},
         {"unexplored", u},
         {"explored", e},
         {"detector_frames", x.stats.detector_frames},
         {"duration_s", x.stats.duration_s},
         {"wall_s", x.stats.wall_s},
         {"cpu_s", x.stats.cpu_s},
         {"detect_wall_s", x.stats.detect_wall_s},
         {"ended_early", x.ended_early.empty() ? nlohmann::json() : nlohmann::json(x.ended_early)},
         {"unexplored_plain_walls", PlainWallJson(x.unexplored_walls)},
         {"explored_plain_walls", explored_walls},
         {"seen_wall_wall_s", x.stats.seen_wall_wall_s}});
  }
  return {{"experiment", "map"},
          {"detector", detector},
          {"runs", o.runs},
          {"first_seed", o.first_seed},
          {"trajectory", o.trajectory},
          {"split", o.score.split ? common::map::ToString(*o.score.split) : "all"},
          {"match_radius_m", o.score.match.radius_m},
          {"only_final", o.score.only_final},
          {"alignment", ToString(o.score.alignment)},
          {"track_support", TrackSupportName(o.pipeline.tracker.support)},
          {"anchor", AnchorName(o.pipeline.anchor)},
          {"min_frames", o.pipeline.tracker.support.min_frames},
          {"min_support", o.pipeline.tracker.support.min_support},
          {"maps", r.maps},
          {"unexplored", SummaryJson(r.unexplored_summary)},
          {"explored", o.explored ? SummaryJson(r.explored_summary) : nlohmann::json()},
          {"plain_wall_margin_m", o.score.plain_wall_margin_m},
          {"unexplored_plain_walls", PlainWallJson(r.unexplored_walls)},
          {"explored_plain_walls", o.explored ? PlainWallJson(r.explored_walls) : nlohmann::json()},
          {"per_run", runs},
          {"ended_early", r.ended_early},
          {"shared_with", r.shared_with},
          {"workers", r.workers},
          {"wall_s", r.wall_s},
          {"cpu_s", r.cpu_s}};
}

}  // namespace navfeat::infer::eval
