#include "dataset/generate.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/crc32.h"
#include "common/error.h"
#include "common/map/map_io.h"
#include "common/random.h"
#include "dataset/frame_input.h"
#include "dataset/manifest.h"
#include "dataset/presets.h"
#include "dataset/shard.h"
#include "sim/run/drive.h"
#include "sim/world/world.h"
#include "slam/slam.h"

namespace navfeat::dataset {
namespace fs = std::filesystem;

std::string LabelsDir(const GenerateOptions& o) {
  if (o.val_maps > 0) return (fs::path(o.out_dir) / "val-maps" / "labels").string();
  return o.labels_dir;
}

std::vector<RunJob> ListJobs(const GenerateOptions& o) {
  const std::string labels_dir = LabelsDir(o);
  if (labels_dir.empty()) throw common::Error("dataset generate: no labels folder given");
  if (!fs::is_directory(labels_dir)) {
    throw common::FileError(labels_dir, "", "is not a folder of labels files");
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(labels_dir)) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<RunJob> jobs;
  for (const fs::path& f : files) {
    const common::map::MapLabels labels = common::map::LoadLabels(f.string());
    const fs::path map = o.maps_dir.empty()
                             ? f.parent_path() / labels.map
                             : fs::path(o.maps_dir) / fs::path(labels.map).filename();
    for (int r = 0; r < o.runs_per_map; ++r) {
      RunJob j;
      j.map_yaml = map.lexically_normal().string();
      j.labels_path = f.string();
      j.name = f.stem().string();
      j.run_id = static_cast<uint32_t>(jobs.size());
      j.run_in_map = r;
      j.shard = j.name + "-run" + std::to_string(r) + ".nvfd";
      jobs.push_back(j);
    }
  }
  return jobs;
}

std::vector<Frame> GenerateRun(const RunJob& job, const GenerateOptions& o,
                               const std::function<void(double, size_t)>& on_frame) {
  const uint64_t seed = common::Rng::ForStream(o.seed, job.run_id).NextU64();
  sim::run::RunOptions run_options;
  run_options.map_path = job.map_yaml;
  run_options.labels_path = job.labels_path;
  run_options.trajectory = o.trajectory;
  run_options.seed = seed;
  run_options.sim = o.sim;
  sim::run::Drive drive = sim::run::StartDrive(run_options);
  sim::run::Simulator& simulator = *drive.simulator;
  // The run's labels (door classes follow its doors) and panel angles per feature.
  const common::map::MapLabels& labels = simulator.world().labels();
  std::vector<float> panel_deg(labels.features.size(), 0.0f);
  for (const sim::world::DoorState& d : simulator.world().doors()) {
    for (size_t i = 0; i < labels.features.size(); ++i) {
      if (labels.features[i].id == d.feature_id) panel_deg[i] = static_cast<float>(d.angle_deg);
    }
  }
  const Eigen::Vector3d mount = o.sim.lidar.mount_offset;
  slam::Slam slam;
  std::vector<Frame> frames;
  double last_record_s = -1e9;
  Eigen::Vector3d first_true(0, 0, 0);  // set by frame 0
  do {
    const sim::run::Frame f = simulator.Step();
    if (f.index == 0) first_true = f.true_pose;
    const slam::Scan scan = SlamScanOf(f, mount);
    const slam::AddScanResult r = slam.AddScan(scan);
    if (!r.map_updated && f.time_s - last_record_s < o.record_interval_s) continue;
    last_record_s = f.time_s;
    Frame out;
    out.map = job.name;
    out.run_id = job.run_id;
    out.step = static_cast<uint32_t>(frames.size());
    out.time_s = f.time_s;
    out.true_pose = f.true_pose;
    // The SLAM estimate in the world frame (its map frame starts at the first true pose).
    const slam::Pose2 est = slam.WorldFromMap(slam::Pose2(first_true)) * slam.pose();
    out.estimated_pose = est.vector();
    out.split = FrameSplit(labels, f.true_pose);
    // The network's inputs exactly as the runtime builds them (dataset/frame_input.h).
    out.scan = LaserScanOf(scan, f.scan.max_range_m);
    out.gmap = LocalMapOf(slam.Map(), slam.pose(), o.local_map_m);
    out.features = FeaturesAround(labels, f.true_pose, o.local_map_m, panel_deg);
    frames.push_back(std::move(out));
    if (on_frame) {
      double fraction =
          simulator.path_length_m() > 0 ? simulator.distance_m() / simulator.path_length_m() : 0.0;
      if (o.max_frames_per_run > 0) {
        fraction = std::max(fraction, static_cast<double>(frames.size()) / o.max_frames_per_run);
      }
      on_frame(std::clamp(fraction, 0.0, 1.0), frames.size());
    }
    if (o.max_frames_per_run > 0 && static_cast<int>(frames.size()) >= o.max_frames_per_run) break;
  } while (!simulator.done());
  return frames;
}

namespace {

// The options and inputs that decide the bytes: what a resumed generation must match.
nlohmann::ordered_json GenerationRecord(const GenerateOptions& o, const std::vector<RunJob>& jobs) {
  nlohmann::ordered_json j;
  j["format"] = "navfeat-generation";
  j["version"] = 1;
  j["seed"] = o.seed;
  j["runs_per_map"] = o.runs_per_map;
  j["record_interval_s"] = o.record_interval_s;
  j["trajectory"] = o.trajectory;
  j["max_frames_per_run"] = o.max_frames_per_run;
  j["local_map_m"] = o.local_map_m;
  j["val_maps"] = o.val_maps;
  if (o.val_maps > 0) {
    j["val_map_seed"] = o.val_map_seed;
    j["val_map_size"] = o.val_map_size;
  }
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const RunJob& r : jobs) {
    char crc[32];
    std::snprintf(crc, sizeof(crc), "%08x %08x", common::Crc32(common::ReadFile(r.labels_path)),
                  common::Crc32(common::ReadFile(r.map_yaml)));
    runs.push_back({{"shard", r.shard}, {"map", r.name}, {"crc32_labels_map", crc}});
  }
  j["runs"] = runs;
  return j;
}

// Refuses to resume into a folder generated with other options or inputs; with
// `options_only` (before the validation maps are written) the runs are not compared yet.
void CheckOrWriteRecord(const GenerateOptions& o, const std::vector<RunJob>& jobs,
                        bool options_only) {
  const std::string path = (fs::path(o.out_dir) / "generation.json").string();
  nlohmann::ordered_json now = GenerationRecord(o, jobs);
  if (options_only) now.erase("runs");
  if (fs::exists(path)) {
    nlohmann::ordered_json before;
    try {
      before = nlohmann::ordered_json::parse(common::ReadFile(path));
    } catch (const nlohmann::json::exception& e) {
      throw common::FileError(path, "", std::string("invalid JSON: ") + e.what());
    }
    for (const auto& [key, value] : now.items()) {
      if (!before.contains(key) || before[key] != value) {
        throw common::FileError(path, key,
                                "this folder was generated with " +
                                    (before.contains(key) ? before[key].dump() : "none") +
                                    ", now " + value.dump() +
                                    ": resuming would mix two datasets (use another --out)");
      }
    }
  }
  if (!options_only) common::WriteFileAtomically(path, now.dump(2) + "\n");
}

// Temporary files of an interrupted process (atomic_file.h names them <path>.tmp.<pid>).
void RemoveStaleTemporaries(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() &&
        e.path().filename().string().find(".nvfd.tmp.") != std::string::npos) {
      fs::remove(e.path());
    }
  }
}

}  // namespace

GenerateSummary Generate(const GenerateOptions& o,
                         const std::function<void(const GenerateProgress&)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  fs::create_directories(o.out_dir);
  CheckOrWriteRecord(o, {}, true);
  if (o.val_maps > 0) WriteValidationMaps(o);
  const std::vector<RunJob> jobs = ListJobs(o);
  CheckOrWriteRecord(o, jobs, false);
  RemoveStaleTemporaries(o.out_dir);
  std::vector<ShardInfo> shards(jobs.size());
  std::vector<std::string> errors(jobs.size());
  std::vector<bool> exists(jobs.size());
  std::vector<double> fraction(jobs.size(), 0.0);  // of the runs this process makes
  std::vector<size_t> in_flight(jobs.size(), 0);   // their frames so far
  GenerateProgress p;
  p.runs_total = jobs.size();
  for (size_t i = 0; i < jobs.size(); ++i) {
    exists[i] = fs::exists(fs::path(o.out_dir) / jobs[i].shard);
    p.work_total += !exists[i];
  }
  GenerateSummary summary;
  summary.runs = jobs.size();
  std::mutex mu;
  auto report = [&] {
    p.work_done = 0;
    p.new_frames = 0;
    for (size_t i = 0; i < jobs.size(); ++i) {
      p.work_done += fraction[i];
      p.new_frames += in_flight[i];
    }
    if (progress) progress(p);
  };
#pragma omp parallel for schedule(dynamic)
  for (size_t i = 0; i < jobs.size(); ++i) {
    const std::string path = (fs::path(o.out_dir) / jobs[i].shard).string();
    size_t n = 0;
    try {
      if (exists[i]) {
        // Complete by construction (atomic rename); a damaged one is an error, not redone.
        n = ShardReader(path).num_frames();
      } else {
        const std::vector<Frame> frames = GenerateRun(jobs[i], o, [&](double f, size_t k) {
          std::lock_guard<std::mutex> lock(mu);
          fraction[i] = f;
          in_flight[i] = k;
          if (k % 25 == 0) report();
        });
        WriteShard(path, frames);
        n = frames.size();
      }
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
    std::lock_guard<std::mutex> lock(mu);
    shards[i] = {jobs[i].shard, n};
    if (!exists[i]) {
      fraction[i] = 1.0;
      in_flight[i] = n;
    }
    p.frames += n;
    p.runs_resumed += exists[i];
    ++p.runs_done;
    report();
  }
  // Every failed run is named (not only the first): the complete shards stay and a rerun
  // resumes, so the user needs the whole list to decide what to fix.
  std::string failed;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (errors[i].empty()) continue;
    failed += "\n  run " + std::to_string(i) + " (" + jobs[i].labels_path + ", " + jobs[i].shard +
              "): " + errors[i];
    summary.failed.push_back({jobs[i].shard, errors[i]});
  }
  const size_t num_failed = summary.failed.size();
  if (num_failed > 0 && o.keep_going) {
    std::vector<ShardInfo> complete;
    for (size_t i = 0; i < jobs.size(); ++i) {
      if (errors[i].empty()) complete.push_back(shards[i]);
    }
    shards = std::move(complete);
  } else if (num_failed > 0) {
    throw common::Error(std::to_string(num_failed) + " of " + std::to_string(jobs.size()) +
                        " runs failed (their shards were not written; the " +
                        std::to_string(jobs.size() - num_failed) +
                        " others are complete and a rerun keeps them; no manifest "
                        "written):" +
                        failed);
  }
  WriteManifest(o.out_dir, shards, summary.failed);
  summary.frames = p.frames;
  summary.resumed = p.runs_resumed;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace navfeat::dataset
