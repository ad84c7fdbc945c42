// Experiments Two and Three(a) (Nikdel & Vaughan, Tables IV and V), simulated: for each
// seed, every labelled map is driven once along a trajectory that visits the whole map
// with few crossings (sim/plan `coverage`), with the online pipeline (infer/pipeline.h:
// SLAM, detector at every map update, tracker) — the "unexplored" pass — and the same
// detector frames a second time on the finished SLAM map — the "explored" pass. Each pass's
// tracked features are scored with map_score.h; the counts of all maps of one seed are
// summed into that seed's precision / recall / F1, and the seeds give mean ± std (report.h).
// A seed changes the doors (open / closed, angles), the sensor noise and the odometry.
// Map k of seed s runs with the simulator seed s * 1000 + k (recorded in the results).
//
// Cost: one simulation and SLAM per (seed, map) feeds every detector under test the same
// frames (infer::RunSimulation with several detectors, each its own tracker), and the
// (seed, map) runs are spread over worker threads (OpenMP). The results do not depend on
// the number of workers or on which detectors share a run (tested): only timings differ.
#ifndef NAVFEAT_INFER_EVAL_EXPERIMENT_H_
#define NAVFEAT_INFER_EVAL_EXPERIMENT_H_

#include <functional>
#include <string>
#include <vector>

#include "infer/detector.h"
#include "infer/eval/map_score.h"
#include "infer/eval/report.h"
#include "infer/eval/wall_score.h"
#include "infer/pipeline.h"

namespace navfeat::infer::eval {

struct MapExperimentOptions {
  int runs = 30;            // seeds, as the paper
  uint64_t first_seed = 1;  // seeds first_seed .. first_seed + runs - 1
  std::string trajectory = "coverage";
  bool explored = true;   // also score the explored pass
  MapScoreOptions score;  // split (default test), match radius
  PipelineOptions pipeline;
};

// One detector set per worker: sets[w][d] is detector d of worker w. Every set must hold
// the same detectors (equal options) in the same order; detectors are not shared between
// threads. A network detector should run with one OpenMP thread (NetworkDetectorOptions::
// threads = 1): the workers are the parallelism.
using DetectorSets = std::vector<std::vector<FeatureDetector*>>;

struct MapRunRecord {
  std::string labels_path;
  uint64_t seed = 0;      // the experiment's seed
  uint64_t sim_seed = 0;  // the simulator's
  ClassCounts unexplored{}, explored{};
  PlainWallCount unexplored_walls, explored_walls;  // closed rooms on plain walls
  PipelineStats stats;      // wall_s / cpu_s: the whole shared run (all detectors of it)
  std::string ended_early;  // the simulator's error if the robot got stuck (scored until then)
};

struct MapExperimentResult {
  std::vector<MapRunRecord> runs;                 // per seed and map
  std::vector<ClassCounts> unexplored, explored;  // per seed, summed over the maps
  std::array<ClassSummary, kNumClasses> unexplored_summary, explored_summary;
  PlainWallCount unexplored_walls, explored_walls;  // summed over every run
  std::vector<std::string> maps;                    // the labels files that took part
  std::vector<std::string> shared_with;             // every detector of the shared runs, in order
  int ended_early = 0;                              // runs the simulator ended early (robot stuck)
  int workers = 1;
  double wall_s = 0.0;  // the whole experiment (all detectors)
  double cpu_s = 0.0;   // summed CPU time of the runs (all detectors)
};

// Labels files with at least one label in the options' split (a map with none is skipped).
std::vector<std::string> MapsWithSplit(const std::vector<std::string>& labels_files,
                                       const MapScoreOptions& score);

// The map YAML a labels file names (its `map:`, relative to the labels file's folder).
std::string MapOfLabels(const std::string& labels_path);

using ExperimentProgress = std::function<void(int done, int total, const MapRunRecord& first)>;

// Runs the experiment for one detector, sequentially. `progress(done, total, record)`
// after each map run.
MapExperimentResult RunMapExperiment(const std::vector<std::string>& labels_files,
                                     FeatureDetector& detector, const MapExperimentOptions& options,
                                     const ExperimentProgress& progress = {});

// Runs it for every detector of the sets at once, sets.size() workers: one result per
// detector, in order. `progress` (serialised) gets the first detector's record of each run.
std::vector<MapExperimentResult> RunMapExperiments(const std::vector<std::string>& labels_files,
                                                   const DetectorSets& sets,
                                                   const MapExperimentOptions& options,
                                                   const ExperimentProgress& progress = {});

// Scores one finished run (both passes when the explored pass ran): the counts and the
// closed rooms on plain walls.
void ScoreRun(const RunResult& run, const MapScoreOptions& score, MapRunRecord& record);

// JSON of the whole result: options, maps, per-run counts, summaries.
nlohmann::json ExperimentJson(const MapExperimentResult& r, const MapExperimentOptions& o,
                              const std::string& detector);

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_EXPERIMENT_H_
