#include "infer/pipeline.h"

#include <time.h>

#include <chrono>

#include "common/error.h"
#include "common/map/map_io.h"
#include "dataset/frame_input.h"
#include "sim/run/drive.h"
#include "slam/log/carmen.h"
#include "slam/log_input.h"

namespace navfeat::infer {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// This thread's CPU time: a run's cost on a loaded machine, where wall time mostly measures
// the other processes.
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

bool InSight(const sim::world::World& world, const Pose2& sensor, const Eigen::Vector2d& p_m,
             double tolerance_m) {
  return InSight(world.caster(), sensor, p_m, tolerance_m);
}

bool InSight(const sim::world::RayCaster& caster, const Pose2& sensor, const Eigen::Vector2d& p_m,
             double tolerance_m) {
  const Eigen::Vector2d d = p_m - sensor.translation();
  const double dist_m = d.norm();
  if (dist_m <= tolerance_m) return true;
  const double hit_m = caster.Cast(sensor.translation(), std::atan2(d.y(), d.x()), dist_m);
  return hit_m >= dist_m - tolerance_m;
}

Pipeline::Pipeline(FeatureDetector& detector, const PipelineOptions& options)
    : Pipeline(std::vector<FeatureDetector*>{&detector}, options) {}

Pipeline::Pipeline(const std::vector<FeatureDetector*>& detectors, const PipelineOptions& options)
    : options_(options), slam_(options.slam) {
  if (!(options.detect_interval_s >= 0)) {
    throw common::Error("pipeline: detect_interval_s must be >= 0");
  }
  if (detectors.empty()) throw common::Error("pipeline: no detector");
  const std::vector<TrackerOptions>& own = options.detector_trackers;
  if (!own.empty() && own.size() != detectors.size()) {
    throw common::Error("pipeline: detector_trackers holds " + std::to_string(own.size()) +
                        " tracker options, expected one per detector (" +
                        std::to_string(detectors.size()) + ") or none");
  }
  lanes_.reserve(detectors.size());
  for (size_t k = 0; k < detectors.size(); ++k) {
    FeatureDetector* d = detectors[k];
    if (!d) throw common::Error("pipeline: null detector");
    lanes_.emplace_back(d, own.empty() ? options.tracker : own[k], options.describe);
    lanes_.back().result.detector = d->Name();
    lanes_.back().result.tracker = lanes_.back().tracker.options();
  }
}

const PipelineFrame* Pipeline::AddScan(const slam::Scan& scan, const dataset::LaserScan& laser,
                                       const std::optional<Pose2>& true_pose) {
  PipelineStats& st = shared_;
  if (st.scans == 0) first_time_s_ = scan.time_s;
  last_time_s_ = scan.time_s;
  ++st.scans;
  const int index = scan_index_++;
  auto t0 = Clock::now();
  const slam::AddScanResult r = slam_.AddScan(scan);
  st.slam_wall_s += SecondsSince(t0);

  // A graph optimisation moved the poses: move the stored detections with the latest
  // detection frame's pose (the same frame, so the same correction, for every detector).
  std::vector<PipelineFrame>& frames0 = lanes_[0].result.frames;
  if (slam_.stats().optimizations != last_optimizations_) {
    last_optimizations_ = slam_.stats().optimizations;
    if (!frames0.empty()) {
      const PipelineFrame& last = frames0.back();
      const std::vector<slam::TrajectoryPoint> traj = slam_.Trajectory();
      const Pose2 now = traj[last.scan_index].pose;
      const Pose2 correction = now * last.slam_pose.Inverse();
      for (Lane& lane : lanes_) lane.tracker.ApplyCorrection(correction);
      ++st.corrections;
    }
  }

  const bool due =
      options_.detect_interval_s > 0 && scan.time_s - last_detect_s_ >= options_.detect_interval_s;
  if (!r.map_updated && !due) return nullptr;
  last_detect_s_ = scan.time_s;

  PipelineFrame frame;
  frame.scan_index = index;
  frame.time_s = scan.time_s;
  frame.start_time_s = first_time_s_;
  frame.slam_pose = slam_.pose();
  frame.true_pose = true_pose;
  frame.map_update = r.map_updated;

  // The input is the same for every detector: built once.
  t0 = Clock::now();
  DetectorInput in;
  in.time_s = scan.time_s;
  in.robot_pose = frame.slam_pose;
  in.scan = laser;
  in.gmap = dataset::LocalMapOf(slam_.Map(), frame.slam_pose, options_.local_map_m);
  st.input_wall_s += SecondsSince(t0);
  ++st.detector_frames;
  if (options_.explored) frame_scans_.push_back(laser);

  for (Lane& lane : lanes_) {
    PipelineStats& ls = lane.result.stats;
    PipelineFrame f = frame;
    t0 = Clock::now();
    f.detections = lane.detector->Detect(in);
    ls.detect_wall_s += SecondsSince(t0);

    t0 = Clock::now();
    const std::vector<TrackedFeature>& features =
        lane.tracker.Update(scan.time_s, f.slam_pose, ToDatasetDetections(f.detections));
    f.sentences = lane.describer.Update(scan.time_s, f.slam_pose, features);
    ls.track_wall_s += SecondsSince(t0);

    ls.detections += static_cast<int>(f.detections.size());
    ls.sentences += static_cast<int>(f.sentences.size());
    lane.result.sentences.insert(lane.result.sentences.end(), f.sentences.begin(),
                                 f.sentences.end());
    lane.result.frames.push_back(std::move(f));
  }
  if (callback_) callback_(frames0.back());
  return &frames0.back();
}

void Pipeline::RunExploredPass() {
  const std::vector<slam::TrajectoryPoint> traj = slam_.Trajectory();
  const common::map::OccupancyGrid& map = slam_.Map();
  std::vector<Tracker> trackers;
  for (const Lane& lane : lanes_) trackers.emplace_back(lane.tracker.options());
  const std::vector<PipelineFrame>& frames0 = lanes_[0].result.frames;
  for (size_t i = 0; i < frames0.size(); ++i) {
    const PipelineFrame& f = frames0[i];
    auto t0 = Clock::now();
    DetectorInput in;
    in.time_s = f.time_s;
    in.robot_pose = traj[f.scan_index].pose;
    in.scan = frame_scans_[i];
    in.gmap = dataset::LocalMapOf(map, in.robot_pose, options_.local_map_m);
    shared_.input_wall_s += SecondsSince(t0);
    for (size_t k = 0; k < lanes_.size(); ++k) {
      PipelineStats& ls = lanes_[k].result.stats;
      t0 = Clock::now();
      const std::vector<Detection> d = lanes_[k].detector->Detect(in);
      ls.detect_wall_s += SecondsSince(t0);
      t0 = Clock::now();
      trackers[k].Update(f.time_s, in.robot_pose, ToDatasetDetections(d));
      ls.track_wall_s += SecondsSince(t0);
    }
  }
  for (size_t k = 0; k < lanes_.size(); ++k) {
    // The explored map is read after the robot has left: every feature is final.
    trackers[k].Update(last_time_s_, Pose2(1e9, 1e9, 0), {});
    lanes_[k].result.explored_features = trackers[k].Map();
    lanes_[k].result.explored_pass = true;
  }
}

// The lane's frames again, through a fresh tracker at their final SLAM poses (the detections
// are in the robot frame, so only the poses change).
std::vector<TrackedFeature> Pipeline::Retrack(
    Lane& lane, const std::vector<slam::TrajectoryPoint>& trajectory) {
  const auto t0 = Clock::now();
  Tracker tracker(lane.tracker.options());
  for (const PipelineFrame& f : lane.result.frames) {
    tracker.Update(f.time_s, trajectory.at(f.scan_index).pose, ToDatasetDetections(f.detections));
  }
  lane.result.stats.track_wall_s += SecondsSince(t0);
  return tracker.Map();
}

std::vector<RunResult> Pipeline::FinishAll() {
  const auto t0 = Clock::now();
  slam_.Flush();
  shared_.slam_wall_s += SecondsSince(t0);
  shared_.duration_s = last_time_s_ - first_time_s_;
  if (options_.explored) RunExploredPass();
  const std::vector<slam::TrajectoryPoint> trajectory = slam_.Trajectory();
  std::vector<RunResult> out;
  out.reserve(lanes_.size());
  for (Lane& lane : lanes_) {
    RunResult& r = lane.result;
    r.anchor = options_.anchor;
    r.online_features = lane.tracker.Map();
    r.features = options_.anchor == Anchor::kFinal ? Retrack(lane, trajectory) : r.online_features;
    r.trajectory = trajectory;
    r.slam_map = slam_.Map();
    // The shared counts and times, with this detector's own.
    PipelineStats st = shared_;
    st.detections = r.stats.detections;
    st.sentences = r.stats.sentences;
    st.detect_wall_s = r.stats.detect_wall_s;
    st.track_wall_s = r.stats.track_wall_s;
    r.stats = st;
    out.push_back(std::move(r));
  }
  lanes_.clear();
  return out;
}

RunResult Pipeline::Finish() {
  if (lanes_.size() != 1) {
    throw common::Error("pipeline: Finish() is for one detector, use FinishAll()");
  }
  return std::move(FinishAll().front());
}

RunResult RunSimulation(const SimSource& source, FeatureDetector& detector,
                        const PipelineOptions& options, const FrameCallback& callback) {
  return std::move(
      RunSimulation(source, std::vector<FeatureDetector*>{&detector}, options, callback).front());
}

std::vector<RunResult> RunSimulation(const SimSource& source,
                                     const std::vector<FeatureDetector*>& detectors,
                                     const PipelineOptions& options,
                                     const FrameCallback& callback) {
  const auto start = Clock::now();
  const double cpu_start_s = ThreadCpuSeconds();
  sim::run::RunOptions run_options;
  run_options.map_path = source.map_yaml;
  run_options.labels_path = source.labels_path;
  run_options.trajectory = source.trajectory;
  run_options.seed = source.seed;
  run_options.enter_rooms = source.enter_rooms;
  run_options.sim = source.sim;
  run_options.world = source.world;
  sim::run::Drive drive = sim::run::StartDrive(run_options);
  sim::run::Simulator& simulator = *drive.simulator;
  const common::map::MapLabels& run_labels = simulator.world().labels();
  const Eigen::Vector3d mount = source.sim.lidar.mount_offset;
  Pipeline pipeline(detectors, options);
  pipeline.set_callback(callback);
  std::vector<bool> label_in_view(run_labels.features.size(), false);
  auto t_walls = Clock::now();
  SeenWalls seen_walls(simulator.world(), source.world.unknown, options.tracker.view);
  double seen_wall_wall_s = SecondsSince(t_walls);
  std::vector<Eigen::Vector3d> true_trajectory;
  Eigen::Vector3d first_true(0, 0, 0);
  double sim_wall_s = 0.0;
  std::string ended_early;
  do {
    auto t0 = Clock::now();
    sim::run::Frame f;
    try {
      f = simulator.Step();
    } catch (const common::Error& e) {
      if (!options.end_on_sim_error) throw;
      ended_early = e.what();
      break;
    }
    sim_wall_s += SecondsSince(t0);
    if (f.index == 0) first_true = f.true_pose;
    if (options.max_time_s > 0 && f.time_s > options.max_time_s) break;
    true_trajectory.push_back(f.true_pose);
    const slam::Scan scan = dataset::SlamScanOf(f, mount);
    const Pose2 true_pose(f.true_pose);
    const PipelineFrame* frame =
        pipeline.AddScan(scan, dataset::LaserScanOf(scan, f.scan.max_range_m), true_pose);
    if (frame) {
      const Pose2 sensor = true_pose * Pose2(mount);
      for (size_t i = 0; i < run_labels.features.size(); ++i) {
        const Eigen::Vector2d& p = run_labels.features[i].position_m;
        if (!label_in_view[i] && InFieldOfView(options.tracker.view, true_pose, p) &&
            LabelInSight(simulator.world(), sensor, p)) {
          label_in_view[i] = true;
        }
      }
      t_walls = Clock::now();
      seen_walls.Mark(true_pose, sensor);
      seen_wall_wall_s += SecondsSince(t_walls);
    }
  } while (!simulator.done());
  std::vector<RunResult> results = pipeline.FinishAll();
  const std::vector<WallSample> seen_wall = seen_walls.Seen();
  const Pose2 world_from_map = pipeline.slam().WorldFromMap(Pose2(first_true));
  const double wall_s = SecondsSince(start), cpu_s = ThreadCpuSeconds() - cpu_start_s;
  for (RunResult& result : results) {
    result.true_trajectory = true_trajectory;
    result.label_in_view = label_in_view;
    result.seen_wall = seen_wall;
    result.stats.seen_wall_wall_s = seen_wall_wall_s;
    result.world_from_map = world_from_map;
    if (!source.labels_path.empty()) result.labels = run_labels;
    result.source = source.map_yaml;
    result.ended_early = ended_early;
    result.stats.sim_wall_s = sim_wall_s;
    result.stats.wall_s = wall_s;
    result.stats.cpu_s = cpu_s;
  }
  return results;
}

RunResult RunLog(const std::string& log_path, FeatureDetector& detector,
                 const PipelineOptions& options, const FrameCallback& callback) {
  const auto start = Clock::now();
  const double cpu_start_s = ThreadCpuSeconds();
  const slam::log::CarmenLog log = slam::log::ReadCarmenLog(log_path);
  const slam::LogScans scans = slam::ScansFromLog(log);
  if (scans.scans.empty()) {
    throw common::FileError(log_path, "", "no FLASER or ROBOTLASER1 scans to replay");
  }
  // The sensor's no-return range, per scan, from the same records the scans came from.
  const std::vector<const slam::log::LaserRecord*> lasers = log.Lasers(scans.laser_type);
  Pipeline pipeline(detector, options);
  pipeline.set_callback(callback);
  const double t_first = scans.scans.front().time_s;
  for (size_t i = 0; i < scans.scans.size(); ++i) {
    const slam::Scan& s = scans.scans[i];
    if (options.max_time_s > 0 && s.time_s - t_first > options.max_time_s) break;
    const double max_range_m = i < lasers.size() ? lasers[i]->max_range_m : 81.91;
    pipeline.AddScan(s, dataset::LaserScanOf(s, max_range_m));
  }
  RunResult result = pipeline.Finish();
  result.source = log_path;
  result.stats.wall_s = SecondsSince(start);
  result.stats.cpu_s = ThreadCpuSeconds() - cpu_start_s;
  return result;
}

Anchor ParseAnchor(const std::string& text) {
  if (text == "final") return Anchor::kFinal;
  if (text == "online") return Anchor::kOnline;
  throw common::Error("anchor \"" + text + "\": expected final or online");
}

const char* AnchorName(Anchor anchor) { return anchor == Anchor::kFinal ? "final" : "online"; }

}  // namespace navfeat::infer
