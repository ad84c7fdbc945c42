// Dataset generation (issue 5 §1, the paper's "Dataset"): for every labelled map and run,
// the simulator (sim/run) drives the robot along a planned trajectory with this run's door
// panels, the SLAM (slam) builds its map online, and a Frame (dataset/frame.h) is
// recorded at every SLAM map update and at least every record_interval_s: the raw scan,
// the 16 x 16 m robot-centred, robot-aligned local map of the SLAM map around the estimated
// pose (slam/local_map.h already uses frame.h's image layout, so no conversion), the
// true and estimated poses, and the run's labels (door classes follow its door states)
// within the local map, relative to the TRUE pose, split by MapLabels::SplitAt.
//
// One shard per (map, run), named <map>-run<k>.nvfd; each run's randomness is
// Rng::ForStream(seed, run index over all maps), so the bytes do not depend on the thread
// count, and an interrupted generation resumes by skipping the shards already complete
// (a shard exists only once fully written: atomic rename) and ends with the same bytes.
// `<out>/generation.json` records the options and the inputs' CRC-32s; resuming with other
// options or changed inputs is an error naming the key, never a silent mix.
//
// Validation maps (val_maps > 0): instead of --labels, `val_maps` buildings are generated
// (sim/gen, seeds val_map_seed, val_map_seed + 1, ..., not the shipped maps' seeds) into
// `<out>/val-maps/`, each labelled wholly split val (dataset/presets.h).
#ifndef NAVFEAT_DATASET_GENERATE_H_
#define NAVFEAT_DATASET_GENERATE_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/map/labels.h"
#include "dataset/frame.h"
#include "dataset/manifest.h"
#include "sim/run/simulator.h"

namespace navfeat::dataset {

struct GenerateOptions {
  std::string labels_dir;  // *.yaml labels; each names its map relative to itself
                           // (empty with val_maps > 0: <out_dir>/val-maps)
  std::string maps_dir;    // "" = the map each labels file names; else <maps_dir>/<its name>
  std::string out_dir;
  uint64_t seed = 1;
  int runs_per_map = 1;             // door variants: each run draws its own door states
  double record_interval_s = 1.0;   // besides every SLAM map update
  std::string trajectory = "auto";  // see sim/run/trajectory.h
  int max_frames_per_run = 0;       // 0 = the whole trajectory (small presets use a cap)
  double local_map_m = 16.0;
  int val_maps = 0;                    // > 0: generate this many validation maps first
  uint64_t val_map_seed = 1000;        // seed of the first validation map
  std::string val_map_size = "50x40";  // building size WxH (m), as `map generate --size`
  sim::run::SimConfig sim;
  // Failed runs (a stuck robot) do not stop the manifest: it lists them under
  // `failed_runs` and the complete shards only. Off: no manifest while any run fails.
  bool keep_going = false;
};

// Progress of a generation, reported after every run and every few frames.
struct GenerateProgress {
  size_t runs_done = 0, runs_total = 0, runs_resumed = 0;
  size_t frames = 0;      // frames in finished shards (resumed ones included)
  size_t new_frames = 0;  // frames recorded by this process so far (finished or not)
  double work_done = 0;   // runs of this process done, in runs (fractions of runs in flight)
  double work_total = 0;  // runs this process has to do
};

struct RunJob {
  std::string map_yaml;
  std::string labels_path;
  std::string name;  // map name (labels file stem)
  uint32_t run_id = 0;
  int run_in_map = 0;
  std::string shard;  // file name in out_dir
};

// Every (labels file, run) in a stable order (labels files sorted by name).
std::vector<RunJob> ListJobs(const GenerateOptions& options);

// The frames of one run. `on_frame(fraction of the run done, frames so far)` (may be empty)
// after every recorded frame.
std::vector<Frame> GenerateRun(const RunJob& job, const GenerateOptions& options,
                               const std::function<void(double, size_t)>& on_frame = {});

// The labels folder of the generation: options.labels_dir, or <out>/val-maps/labels when
// validation maps are generated.
std::string LabelsDir(const GenerateOptions& options);

struct GenerateSummary {
  size_t runs = 0, resumed = 0, frames = 0;
  double seconds = 0.0;
  std::vector<FailedRun> failed;  // with keep_going only (else Generate throws)
};

// Validation maps first (if any), then all runs in parallel (OpenMP), skipping complete
// shards, then the manifest. `progress` (may be empty) is called from one thread at a time.
GenerateSummary Generate(const GenerateOptions& options,
                         const std::function<void(const GenerateProgress&)>& progress = {});

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_GENERATE_H_
