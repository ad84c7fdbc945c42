#include "dataset/generate.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <opencv2/core.hpp>

#include "dataset/manifest.h"
#include "dataset/shard.h"
#include "sim/common/error.h"
#include "sim/common/random.h"
#include "sim/map/map_io.h"
#include "sim/run/recorder.h"
#include "sim/run/trajectory.h"
#include "sim/slam/local_map.h"
#include "sim/slam/slam.h"
#include "sim/world/world.h"

namespace navfeat::dataset {
namespace fs = std::filesystem;

std::vector<RunJob> ListJobs(const GenerateOptions& o) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(o.labels_dir)) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<RunJob> jobs;
  for (const fs::path& f : files) {
    const sim::map::MapLabels labels = sim::map::LoadLabels(f.string());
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

std::vector<Frame> GenerateRun(const RunJob& job, const GenerateOptions& o) {
  const uint64_t seed = sim::common::Rng::ForStream(o.seed, job.run_id).NextU64();
  const sim::map::OccupancyGrid grid = sim::map::LoadMap(job.map_yaml);
  const sim::map::MapLabels map_labels = sim::map::LoadLabels(job.labels_path);
  sim::world::World world(grid, map_labels, sim::world::WorldConfig{}, seed);
  sim::run::RunOptions run_options;
  run_options.sim = o.sim;
  const sim::plan::PlannedPath path = sim::run::PlanTrajectory(
      world, o.trajectory, sim::run::EffectivePlanOptions(run_options), job.map_yaml);
  // The run's labels (door classes follow its doors) and panel angles per feature.
  const sim::map::MapLabels labels = world.labels();
  std::vector<float> panel_deg(labels.features.size(), 0.0f);
  for (const sim::world::DoorState& d : world.doors()) {
    for (size_t i = 0; i < labels.features.size(); ++i) {
      if (labels.features[i].id == d.feature_id) panel_deg[i] = static_cast<float>(d.angle_deg);
    }
  }
  const Eigen::Vector3d mount = o.sim.lidar.mount_offset;
  sim::run::Simulator simulator(std::move(world), path.points_m, path.start_yaw_rad, o.sim, seed);
  sim::slam::Slam slam;
  sim::slam::LocalMapOptions lm;
  lm.size_m = o.local_map_m;
  std::vector<Frame> frames;
  double last_record_s = -1e9;
  Eigen::Vector3d first_true(0, 0, 0);  // set by frame 0
  do {
    const sim::run::Frame f = simulator.Step();
    if (f.index == 0) first_true = f.true_pose;
    sim::slam::Scan scan;
    scan.time_s = f.time_s;
    scan.odometry = sim::slam::Pose2(f.odom_pose);
    scan.sensor_offset = sim::slam::Pose2(mount);
    scan.ranges_m = f.scan.ranges_m;
    for (size_t i = 0; i < f.scan.ranges_m.size(); ++i) {
      scan.angles_rad.push_back(f.scan.BeamAngle(static_cast<int>(i)));
    }
    const sim::slam::AddScanResult r = slam.AddScan(scan);
    if (!r.map_updated && f.time_s - last_record_s < o.record_interval_s) continue;
    last_record_s = f.time_s;
    Frame out;
    out.map = job.name;
    out.run_id = job.run_id;
    out.step = static_cast<uint32_t>(frames.size());
    out.time_s = f.time_s;
    out.true_pose = f.true_pose;
    // The SLAM estimate in the world frame (its map frame starts at the first true pose).
    const sim::slam::Pose2 est = slam.WorldFromMap(sim::slam::Pose2(first_true)) * slam.pose();
    out.estimated_pose = est.vector();
    out.split = FrameSplit(labels, f.true_pose);
    out.scan.range_max_m = static_cast<float>(f.scan.max_range_m);
    out.scan.sensor_pose = mount;
    for (size_t i = 0; i < f.scan.ranges_m.size(); ++i) {
      out.scan.ranges_m.push_back(static_cast<float>(f.scan.ranges_m[i]));
      out.scan.angles_rad.push_back(static_cast<float>(scan.angles_rad[i]));
    }
    const cv::Mat local = sim::slam::LocalMap(slam.Map(), slam.pose(), lm);
    out.gmap.height_px = local.rows;
    out.gmap.width_px = local.cols;
    out.gmap.resolution_m = lm.resolution_m;
    out.gmap.cells.resize(static_cast<size_t>(local.rows) * local.cols);
    for (int row = 0; row < local.rows; ++row) {
      const int8_t* p = local.ptr<int8_t>(row);
      std::copy(p, p + local.cols, out.gmap.cells.begin() + static_cast<size_t>(row) * local.cols);
    }
    out.features = FeaturesAround(labels, f.true_pose, o.local_map_m, panel_deg);
    frames.push_back(std::move(out));
    if (o.max_frames_per_run > 0 && static_cast<int>(frames.size()) >= o.max_frames_per_run) break;
  } while (!simulator.done());
  return frames;
}

GenerateSummary Generate(
    const GenerateOptions& o,
    const std::function<void(size_t done, size_t total, size_t frames)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<RunJob> jobs = ListJobs(o);
  fs::create_directories(o.out_dir);
  std::vector<ShardInfo> shards(jobs.size());
  std::vector<std::string> errors(jobs.size());
  GenerateSummary summary;
  summary.runs = jobs.size();
  std::mutex mu;
  size_t done = 0;
#pragma omp parallel for schedule(dynamic)
  for (size_t i = 0; i < jobs.size(); ++i) {
    const std::string path = (fs::path(o.out_dir) / jobs[i].shard).string();
    size_t n = 0;
    bool resumed = false;
    try {
      if (fs::exists(path)) {
        // Complete by construction (atomic rename); a damaged one is an error, not redone.
        n = ShardReader(path).num_frames();
        resumed = true;
      } else {
        const std::vector<Frame> frames = GenerateRun(jobs[i], o);
        WriteShard(path, frames);
        n = frames.size();
      }
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
    std::lock_guard<std::mutex> lock(mu);
    shards[i] = {jobs[i].shard, n};
    summary.frames += n;
    summary.resumed += resumed;
    ++done;
    if (progress) progress(done, jobs.size(), summary.frames);
  }
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!errors[i].empty()) {
      throw sim::common::Error("run " + std::to_string(i) + " (" + jobs[i].labels_path +
                               "): " + errors[i]);
    }
  }
  WriteManifest(o.out_dir, shards);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace navfeat::dataset
