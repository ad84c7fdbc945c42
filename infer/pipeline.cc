#include "infer/pipeline.h"

#include <chrono>

#include "infer/frame_input.h"
#include "sim/common/error.h"
#include "sim/log/carmen.h"
#include "sim/map/map_io.h"
#include "sim/run/recorder.h"
#include "sim/run/trajectory.h"
#include "sim/slam/log_input.h"

namespace navfeat::infer {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

Pipeline::Pipeline(FeatureDetector& detector, const PipelineOptions& options)
    : detector_(detector),
      options_(options),
      slam_(options.slam),
      tracker_(options.tracker),
      describer_(options.describe) {
  if (!(options.detect_interval_s >= 0)) {
    throw sim::common::Error("pipeline: detect_interval_s must be >= 0");
  }
  result_.detector = detector.Name();
}

const PipelineFrame* Pipeline::AddScan(const sim::slam::Scan& scan, const dataset::LaserScan& laser,
                                       const std::optional<Pose2>& true_pose) {
  PipelineStats& st = result_.stats;
  if (st.scans == 0) first_time_s_ = scan.time_s;
  last_time_s_ = scan.time_s;
  ++st.scans;
  const int index = scan_index_++;
  auto t0 = Clock::now();
  const sim::slam::AddScanResult r = slam_.AddScan(scan);
  st.slam_wall_s += SecondsSince(t0);

  // A graph optimisation moved the poses: move the stored detections with the latest
  // detection frame's pose.
  if (slam_.stats().optimizations != last_optimizations_) {
    last_optimizations_ = slam_.stats().optimizations;
    if (!result_.frames.empty()) {
      const PipelineFrame& last = result_.frames.back();
      const std::vector<sim::slam::TrajectoryPoint> traj = slam_.Trajectory();
      const Pose2 now = traj[last.scan_index].pose;
      tracker_.ApplyCorrection(now * last.slam_pose.Inverse());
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
  frame.slam_pose = slam_.pose();
  frame.true_pose = true_pose;
  frame.map_update = r.map_updated;

  t0 = Clock::now();
  DetectorInput in;
  in.time_s = scan.time_s;
  in.robot_pose = frame.slam_pose;
  in.scan = laser;
  in.gmap = LocalMapOf(slam_.Map(), frame.slam_pose, options_.local_map_m);
  st.input_wall_s += SecondsSince(t0);

  t0 = Clock::now();
  frame.detections = detector_.Detect(in);
  st.detect_wall_s += SecondsSince(t0);

  t0 = Clock::now();
  const std::vector<TrackedFeature>& features =
      tracker_.Update(scan.time_s, frame.slam_pose, ToDatasetDetections(frame.detections));
  frame.sentences = describer_.Update(scan.time_s, frame.slam_pose, features);
  st.track_wall_s += SecondsSince(t0);

  ++st.detector_frames;
  st.detections += static_cast<int>(frame.detections.size());
  st.sentences += static_cast<int>(frame.sentences.size());
  result_.sentences.insert(result_.sentences.end(), frame.sentences.begin(), frame.sentences.end());
  if (options_.explored) frame_scans_.push_back(laser);
  result_.frames.push_back(std::move(frame));
  if (callback_) callback_(result_.frames.back());
  return &result_.frames.back();
}

void Pipeline::RunExploredPass() {
  const std::vector<sim::slam::TrajectoryPoint> traj = slam_.Trajectory();
  const sim::map::OccupancyGrid& map = slam_.Map();
  Tracker tracker(options_.tracker);
  for (size_t i = 0; i < result_.frames.size(); ++i) {
    const PipelineFrame& f = result_.frames[i];
    DetectorInput in;
    in.time_s = f.time_s;
    in.robot_pose = traj[f.scan_index].pose;
    in.scan = frame_scans_[i];
    in.gmap = LocalMapOf(map, in.robot_pose, options_.local_map_m);
    tracker.Update(f.time_s, in.robot_pose, ToDatasetDetections(detector_.Detect(in)));
  }
  // The explored map is read after the robot has left: every feature is final.
  tracker.Update(last_time_s_, Pose2(1e9, 1e9, 0), {});
  result_.explored_features = tracker.Map();
}

RunResult Pipeline::Finish() {
  const auto t0 = Clock::now();
  slam_.Flush();
  result_.stats.slam_wall_s += SecondsSince(t0);
  result_.features = tracker_.Map();
  result_.trajectory = slam_.Trajectory();
  result_.slam_map = slam_.Map();
  result_.stats.duration_s = last_time_s_ - first_time_s_;
  if (options_.explored) RunExploredPass();
  return std::move(result_);
}

RunResult RunSimulation(const SimSource& source, FeatureDetector& detector,
                        const PipelineOptions& options, const FrameCallback& callback) {
  const auto start = Clock::now();
  source.sim.Validate();
  const sim::map::OccupancyGrid grid = sim::map::LoadMap(source.map_yaml);
  sim::map::MapLabels labels;
  if (!source.labels_path.empty()) labels = sim::map::LoadLabels(source.labels_path);
  sim::world::World world(grid, labels, source.world, source.seed);
  sim::run::RunOptions run_options;
  run_options.sim = source.sim;
  const sim::plan::PlannedPath path = sim::run::PlanTrajectory(
      world, source.trajectory, sim::run::EffectivePlanOptions(run_options), source.map_yaml,
      source.enter_rooms);
  const sim::map::MapLabels run_labels = world.labels();
  const Eigen::Vector3d mount = source.sim.lidar.mount_offset;
  sim::run::Simulator simulator(std::move(world), path.points_m, path.start_yaw_rad, source.sim,
                                source.seed);
  Pipeline pipeline(detector, options);
  pipeline.set_callback(callback);
  RunResult& partial = pipeline.result();
  partial.label_in_view.assign(run_labels.features.size(), false);
  Eigen::Vector3d first_true(0, 0, 0);
  double sim_wall_s = 0.0;
  do {
    auto t0 = Clock::now();
    const sim::run::Frame f = simulator.Step();
    sim_wall_s += SecondsSince(t0);
    if (f.index == 0) first_true = f.true_pose;
    if (options.max_time_s > 0 && f.time_s > options.max_time_s) break;
    partial.true_trajectory.push_back(f.true_pose);
    const sim::slam::Scan scan = SlamScanOf(f, mount);
    const Pose2 true_pose(f.true_pose);
    const PipelineFrame* frame =
        pipeline.AddScan(scan, LaserScanOf(scan, f.scan.max_range_m), true_pose);
    if (frame) {
      for (size_t i = 0; i < run_labels.features.size(); ++i) {
        if (!partial.label_in_view[i] &&
            InFieldOfView(options.tracker.view, true_pose, run_labels.features[i].position_m)) {
          partial.label_in_view[i] = true;
        }
      }
    }
  } while (!simulator.done());
  RunResult result = pipeline.Finish();
  result.world_from_map = pipeline.slam().WorldFromMap(Pose2(first_true));
  if (!source.labels_path.empty()) result.labels = run_labels;
  result.source = source.map_yaml;
  result.stats.sim_wall_s = sim_wall_s;
  result.stats.wall_s = SecondsSince(start);
  return result;
}

RunResult RunLog(const std::string& log_path, FeatureDetector& detector,
                 const PipelineOptions& options, const FrameCallback& callback) {
  const auto start = Clock::now();
  const sim::log::CarmenLog log = sim::log::ReadCarmenLog(log_path);
  const sim::slam::LogScans scans = sim::slam::ScansFromLog(log);
  if (scans.scans.empty()) {
    throw sim::common::FileError(log_path, "", "no FLASER or ROBOTLASER1 scans to replay");
  }
  // The sensor's no-return range, per scan, from the same records the scans came from.
  const std::vector<const sim::log::LaserRecord*> lasers = log.Lasers(scans.laser_type);
  Pipeline pipeline(detector, options);
  pipeline.set_callback(callback);
  const double t_first = scans.scans.front().time_s;
  for (size_t i = 0; i < scans.scans.size(); ++i) {
    const sim::slam::Scan& s = scans.scans[i];
    if (options.max_time_s > 0 && s.time_s - t_first > options.max_time_s) break;
    const double max_range_m = i < lasers.size() ? lasers[i]->max_range_m : 81.91;
    pipeline.AddScan(s, LaserScanOf(s, max_range_m));
  }
  RunResult result = pipeline.Finish();
  result.source = log_path;
  result.stats.wall_s = SecondsSince(start);
  return result;
}

}  // namespace navfeat::infer
