// The online runtime (paper: the network runs at every SLAM map update while the robot
// drives; detections go to the tracking module, the tracked features to the describe
// module): a scan source — the simulator driving a planned trajectory, or a CARMEN log
// replayed — feeds the SLAM (slam); at every SLAM map update, and at least every
// detect_interval_s besides, a detector frame is built exactly as the dataset records one
// (dataset/frame_input.h: the raw scan and the 16 x 16 m local map of the SLAM map around the
// SLAM pose), the detector runs, the tracker (infer/tracker.h) stores the detections in the
// SLAM map frame, and the describer (infer/describe.h) turns them into sentences.
//
// Loop closures: when the SLAM optimises its graph, the pose of the latest detection frame
// moves; the online tracker gets that one rigid correction (Tracker::ApplyCorrection), which
// is right near the robot (what the describer speaks of) but not for features seen long
// before, whose own frames moved by other amounts. So the feature map of the run
// (RunResult::features) is re-anchored at the end (Anchor::kFinal): every frame's detections,
// kept in the robot frame, go through a fresh tracker again at that frame's final
// (optimised) SLAM pose, and the features sit where the final SLAM map shows their doors.
// Anchor::kOnline keeps the online tracker's map (the behaviour before session 10).
//
// Explored mode (the paper's Experiment Two, "explored"): after the run, a second pass over
// the same detection frames, with the final (optimised) SLAM poses and local maps cut from
// the final SLAM map, into a fresh tracker: what the detector finds on an already built map.
//
// Several detectors on one run (Experiment Two scores four): the scan source, the SLAM and
// the detector frames (where and when) do not depend on the detector, so one Pipeline can
// feed every detector the same frames, each with its own tracker and describer. Each
// detector's result is exactly what a run with that detector alone gives (tested).
//
// Frames: all tracked positions and poses are in the SLAM map frame (its origin is the
// first odometry pose, slam/slam.h). Simulated runs also give world_from_map, the
// transform to the world (labels') frame: p_world = world_from_map.Apply(p_map).
#ifndef NAVFEAT_INFER_PIPELINE_H_
#define NAVFEAT_INFER_PIPELINE_H_

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/map/grid.h"
#include "common/map/labels.h"
#include "infer/describe.h"
#include "infer/detector.h"
#include "infer/seen_walls.h"
#include "infer/tracker.h"
#include "sim/run/simulator.h"
#include "sim/world/world.h"
#include "slam/slam.h"

namespace navfeat::infer {

// Which feature map a run reports (see the header comment).
enum class Anchor { kFinal, kOnline };
// "final" | "online"; throws Error naming what was expected.
Anchor ParseAnchor(const std::string& text);
const char* AnchorName(Anchor anchor);
inline constexpr char kAnchorHelp[] =
    "where the run's feature map is anchored (infer/pipeline.h): final (every frame's "
    "detections re-tracked at the final, optimised SLAM poses) or online (the online "
    "tracker's map, moved by the latest frame's loop-closure corrections)";

struct PipelineOptions {
  // Detection at every SLAM map update and whenever this long has passed since the last
  // detection frame (0: at map updates only).
  double detect_interval_s = 0.5;
  double local_map_m = 16.0;  // the GMap input's side (the dataset's)
  bool explored = false;      // also run the explored second pass
  double max_time_s = 0.0;    // stop the run at this scan time (0: the whole run / log)
  // Simulation: a simulator failure (the robot stuck, the time limit) ends the run at the
  // last good scan instead of throwing; RunResult::ended_early says why. Experiments use it:
  // the run is scored on what the robot saw until then.
  bool end_on_sim_error = false;
  TrackerOptions tracker;
  Anchor anchor = Anchor::kFinal;  // which feature map RunResult::features holds
  // Per detector (the constructor's order), its own tracker options instead of `tracker`,
  // e.g. one detector under several support rules on the same run; empty: `tracker` for
  // every detector. The labels' field of view (RunResult::label_in_view) is `tracker.view`.
  std::vector<TrackerOptions> detector_trackers;
  DescribeOptions describe;
  slam::Options slam;
};

// A simulated run: the map, its labels (may be empty: no doors, no scoring), the trajectory
// (sim/run/trajectory.h: auto | every-edge | coverage | waypoint file) and the seed.
struct SimSource {
  std::string map_yaml;
  std::string labels_path;
  std::string trajectory = "auto";
  uint64_t seed = 1;
  bool enter_rooms = false;
  sim::run::SimConfig sim;
  sim::world::WorldConfig world;
};

// One detector frame of the run, as it happened.
struct PipelineFrame {
  int scan_index = 0;  // the scan it was made at
  double time_s = 0.0;
  double start_time_s = 0.0;       // the run's first scan (a log's clock need not start at 0)
  Pose2 slam_pose;                 // at that time (before later corrections)
  std::optional<Pose2> true_pose;  // simulation only: world frame
  bool map_update = false;         // made at a SLAM map update (else by the interval)
  std::vector<Detection> detections;
  std::vector<Sentence> sentences;
};

struct PipelineStats {
  int scans = 0;
  int detector_frames = 0;
  int detections = 0;
  int sentences = 0;
  int corrections = 0;      // loop-closure corrections handed to the tracker
  double duration_s = 0.0;  // scan time covered (first to last scan)
  // Shared by every detector of the run:
  double wall_s = 0.0;            // the whole run (simulation included)
  double cpu_s = 0.0;             // CPU time of the calling thread over the whole run
  double sim_wall_s = 0.0;        // simulator steps
  double slam_wall_s = 0.0;       // SLAM AddScan + map access
  double input_wall_s = 0.0;      // local maps (both passes)
  double seen_wall_wall_s = 0.0;  // the seen wall surface (simulation: SeenWalls)
  // This detector's own:
  double detect_wall_s = 0.0;  // detector (inputs built inside included), both passes
  double track_wall_s = 0.0;   // tracker + describer, both passes
  double real_time_factor() const { return wall_s > 0 ? duration_s / wall_s : 0.0; }
};

struct RunResult {
  std::vector<TrackedFeature> features;           // the run's map (PipelineOptions::anchor)
  std::vector<TrackedFeature> online_features;    // the online tracker's Map() at the end
  std::vector<TrackedFeature> explored_features;  // the explored pass (if asked)
  bool explored_pass = false;                     // it ran (it may have found nothing)
  std::vector<Sentence> sentences;                // in order
  std::vector<PipelineFrame> frames;              // every detector frame
  std::vector<slam::TrajectoryPoint> trajectory;  // final SLAM trajectory (map frame)
  std::vector<Eigen::Vector3d> true_trajectory;   // simulation: true poses, world frame
  common::map::OccupancyGrid slam_map;            // the final SLAM map
  std::optional<Pose2> world_from_map;            // simulation only
  std::optional<common::map::MapLabels> labels;   // simulation with labels: the run's labels
  // Per label feature: at some detector frame it was in the field of view (true pose) and
  // in sight (LabelInSight): a label behind a wall was not seen and is no miss.
  std::vector<bool> label_in_view;
  // Simulation: the true map's wall surface seen at some detector frame (infer/seen_walls.h,
  // the field of view of `label_in_view`).
  std::vector<WallSample> seen_wall;
  PipelineStats stats;
  std::string ended_early;         // the simulator's error if end_on_sim_error ended the run
  std::string source;              // the map or log path
  std::string detector;            // FeatureDetector::Name()
  TrackerOptions tracker;          // the options this detector's trackers ran with
  Anchor anchor = Anchor::kFinal;  // which map `features` is (PipelineOptions::anchor)
};

// Called for each detector frame as it happens (sentences are in frame.sentences).
using FrameCallback = std::function<void(const PipelineFrame& frame)>;

// The loop for any scan source: feed it scans in time order.
class Pipeline {
 public:
  Pipeline(FeatureDetector& detector, const PipelineOptions& options);
  // Every detector on the same frames (at least one; not owned, must outlive the pipeline).
  Pipeline(const std::vector<FeatureDetector*>& detectors, const PipelineOptions& options);

  // One scan; `laser` is the same scan as the detector reads it (dataset::LaserScan).
  // Returns the first detector's frame if one was made at this scan.
  const PipelineFrame* AddScan(const slam::Scan& scan, const dataset::LaserScan& laser,
                               const std::optional<Pose2>& true_pose = std::nullopt);
  // Ends the run: flushes the SLAM, runs the explored pass if asked, fills the results
  // (one per detector, in the constructor's order). Call once.
  std::vector<RunResult> FinishAll();
  // FinishAll() of a one-detector pipeline.
  RunResult Finish();

  slam::Slam& slam() { return slam_; }
  const Tracker& tracker(size_t detector = 0) const { return lanes_.at(detector).tracker; }
  size_t num_detectors() const { return lanes_.size(); }
  // Called with the first detector's frames.
  void set_callback(FrameCallback callback) { callback_ = std::move(callback); }

 private:
  // One detector and what it keeps of the run.
  struct Lane {
    Lane(FeatureDetector* d, const TrackerOptions& t, const DescribeOptions& o)
        : detector(d), tracker(t), describer(o) {}
    FeatureDetector* detector;
    Tracker tracker;  // its options() also make the explored pass's tracker
    Describer describer;
    RunResult result;
  };
  void RunExploredPass();
  std::vector<TrackedFeature> Retrack(Lane& lane,
                                      const std::vector<slam::TrajectoryPoint>& trajectory);

  PipelineOptions options_;
  slam::Slam slam_;
  std::vector<Lane> lanes_;
  FrameCallback callback_;
  PipelineStats shared_;                         // the detector-independent counts and times
  std::vector<dataset::LaserScan> frame_scans_;  // kept for the explored pass
  int scan_index_ = 0;
  int last_optimizations_ = 0;
  double last_detect_s_ = -INFINITY;
  double first_time_s_ = 0.0;
  double last_time_s_ = 0.0;
};

// Whether the ray from the sensor to p_m reaches it in the run's true world (walls and door
// panels) to within tolerance_m (a point closer than that is always in sight).
bool InSight(const sim::world::World& world, const Pose2& sensor, const Eigen::Vector2d& p_m,
             double tolerance_m);
bool InSight(const sim::world::RayCaster& caster, const Pose2& sensor, const Eigen::Vector2d& p_m,
             double tolerance_m);
// A label counts as seen (RunResult::label_in_view) only if it is in sight to within this
// distance: labels sit in door frames, so the panel of a closed door must not hide its own
// label.
inline constexpr double kLabelSightToleranceM = 0.3;
inline bool LabelInSight(const sim::world::World& world, const Pose2& sensor,
                         const Eigen::Vector2d& p_m) {
  return InSight(world, sensor, p_m, kLabelSightToleranceM);
}
// The same over any caster (a static map without door panels: navfeat detect).
inline bool LabelInSight(const sim::world::RayCaster& caster, const Pose2& sensor,
                         const Eigen::Vector2d& p_m) {
  return InSight(caster, sensor, p_m, kLabelSightToleranceM);
}

// Simulates `source` with the pipeline in the loop (frames are timed as in sim/run).
RunResult RunSimulation(const SimSource& source, FeatureDetector& detector,
                        const PipelineOptions& options, const FrameCallback& callback = {});
// One simulation and SLAM for several detectors: one result per detector, in order, each
// the same as RunSimulation with that detector alone (timings aside). `callback` gets the
// first detector's frames.
std::vector<RunResult> RunSimulation(const SimSource& source,
                                     const std::vector<FeatureDetector*>& detectors,
                                     const PipelineOptions& options,
                                     const FrameCallback& callback = {});

// Replays a CARMEN log (slam/log_input.h: FLASER, else ROBOTLASER1) with the pipeline.
RunResult RunLog(const std::string& log_path, FeatureDetector& detector,
                 const PipelineOptions& options, const FrameCallback& callback = {});

}  // namespace navfeat::infer

#endif  // NAVFEAT_INFER_PIPELINE_H_
