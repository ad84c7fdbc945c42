// Slam: our GMapping stand-in, a graph SLAM with a log-odds occupancy grid map.
//
//  - Front end: every scan is matched (scan_matcher.h) against the most complete active
//    submap, seeded by the odometry increment since the previous scan, in that submap's
//    own frame: the scan's pose is kept relative to the last keyframe's pose there, so
//    motion estimates never mix submap and (later optimised) graph frames.
//  - Keyframes: when the estimate has moved update_distance_m or turned update_angle_rad
//    since the last keyframe (GMapping's linearUpdate / angularUpdate, 1 m / 0.5 rad by
//    default), the scan becomes a pose-graph node and is inserted into the submaps and
//    the published map. Between keyframes the map does not change: it lags, as a real
//    SLAM map does.
//  - Submaps: each holds submap_keyframes consecutive keyframes (two overlap, a new one
//    starts every half), in the frame of its first keyframe (the anchor); a submap moves
//    rigidly with its anchor when the graph is optimised.
//  - Loop closure: each new keyframe is matched with a wide window against finished
//    submaps near its estimate; a good match becomes a robust edge anchor -> keyframe and
//    the graph is optimised (pose_graph.h, CHOLMOD, Cauchy kernel by default).
//  - Map: the published map is the log-odds grid of all keyframes at their current graph
//    poses; after an optimisation it is rebuilt from the corrected poses.
//
// Frames: the SLAM map frame is the odometry frame of the first scan (the first pose
// estimate is the first odometry pose), so on corrected logs it is the log's frame.
// All poses are robot (base) poses, Pose2 conventions (pose2.h); the laser sits at
// `sensor_offset` in the robot frame.
#ifndef NAVFEAT_SLAM_SLAM_H_
#define NAVFEAT_SLAM_SLAM_H_

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "common/map/grid.h"
#include "slam/log_odds_grid.h"
#include "slam/pose2.h"
#include "slam/pose_graph.h"
#include "slam/scan_matcher.h"

namespace navfeat::slam {

struct Options {
  // --- map ---
  double resolution_m = 0.05;   // the paper's maps and ROS gmapping's delta
  LogOddsOptions log_odds;      // evidence per hit / miss (resolution set from above)
  double occupied_prob = 0.65;  // published map: 100 at or above, 0 at or below free_prob
  double free_prob = 0.35;
  // --- readings ---
  double min_range_m = 0.05;        // shorter (and 0, NaN, inf) readings are dropped
  double no_return_range_m = 80.0;  // at or beyond: no return (SICK reports 81.91), dropped
  double insert_range_m = 30.0;     // longer beams mark free space up to here, no hit
  double match_range_m = 30.0;      // points used for matching
  // --- keyframes (map updates), GMapping's defaults ---
  double update_distance_m = 1.0;
  double update_angle_rad = 0.5;
  // --- front end ---
  bool scan_matching = true;  // false: dead reckoning (the odometry floor of benchmarks)
  MatchOptions front_end = FrontEndDefaults();
  // An odometry step beyond these between two scans (0.2 s apart in the Freiburg logs)
  // is a jump: the front end then also tries constant velocity and no motion as seeds,
  // with a jump_window_factor times wider window, and keeps the best score (real
  // odometry stalls, then catches up).
  // The thresholds grow with the time between scans (the *-corrected logs keep one scan
  // per metre): max(jump_distance_m, jump_speed_mps * dt), likewise for the angle.
  double jump_distance_m = 0.6;
  double jump_angle_rad = 0.6;
  double jump_speed_mps = 2.5;
  double jump_turn_rate_radps = 2.5;
  double jump_window_factor = 3.0;
  // A failed match without a jump is retried once with this times the heading window
  // and no motion prior (1 = no retry).
  double slip_yaw_factor = 3.0;
  // --- submaps ---
  int submap_keyframes = 20;
  // --- loop closure ---
  bool loop_closure = true;
  MatchOptions loop_match = LoopMatchDefaults();
  double loop_search_radius_m = 12.0;  // submap centre within this of the keyframe
  int loop_min_keyframe_gap = 10;      // only submaps ending this many keyframes back
  int loop_max_candidates = 3;         // nearest submaps tried per keyframe
  // Closures found are optimised at most every this many keyframes (and by Flush()):
  // a closure seen again a keyframe later changes little, the solve costs the same.
  int optimize_interval_keyframes = 5;
  // --- pose graph ---
  double match_sigma_xy_m = 0.02, match_sigma_yaw_rad = 0.004;  // scan-matched edges
  double odom_sigma_xy_m = 0.1, odom_sigma_yaw_rad = 0.05;      // failed / degenerate axes
  double loop_sigma_xy_m = 0.05, loop_sigma_yaw_rad = 0.01;
  OptimizeOptions optimizer{};

  // The front end trusts the wheel odometry's translation over one scan interval (good
  // to millimetres, but it slips in heading): a search prior 10x the matcher's default
  // and an LM translation prior (N * 200 / m^2, kept only if the scan loses at most 0.01
  // of mean score by it, else the odometry is taken to have slipped). It stops matches
  // sliding along weakly constrained directions (a corridor seen end-on, open space)
  // that the degeneracy test does not flag. (`--set front_prior_weight=0.1 --set
  // front_prior_xy=0 --set slip_yaw_factor=1` gives the scan-only front end.)
  static MatchOptions FrontEndDefaults() {
    MatchOptions m;
    m.prior_weight = 1.0;
    m.prior_xy_per_m2 = 200.0;
    m.prior_max_score_loss = 0.01;
    return m;
  }
  static MatchOptions LoopMatchDefaults() {
    MatchOptions m;
    m.window_xy_m = 3.0;
    m.window_yaw_rad = 0.35;
    m.start_level = 4;
    m.candidates = 8;
    m.min_score = 0.5;
    m.prior_weight = 0.0;
    m.search_stride = 3;
    return m;
  }
};

// One laser scan with the odometry pose at its time.
struct Scan {
  double time_s = 0.0;
  Pose2 odometry;  // robot pose from wheel odometry (any fixed frame)
  std::vector<double> ranges_m;
  std::vector<double> angles_rad;  // beam directions in the laser frame, same size
  Pose2 sensor_offset;             // laser pose in the robot frame
};

// The readings of a scan, robot frame: `points` for matching (range <= match_range_m),
// `beams` for map insertion (clipped at insert_range_m, then no hit). Returns how many
// readings were dropped (NaN, inf, < min_range_m, >= no_return_range_m).
long SplitReadings(const Scan& scan, const Options& options, std::vector<Eigen::Vector2d>* points,
                   std::vector<Beam>* beams);

struct AddScanResult {
  bool map_updated = false;  // the scan became a keyframe (the map changed)
  bool match_ok = false;     // the front end matched (else odometry was used)
  bool degenerate = false;   // the match slid along a corridor: odometry kept there
  bool odometry_jump = false;
  int loop_closures = 0;  // closures accepted with this scan
  double match_score = 0.0;
};

struct SlamStats {
  int scans = 0, keyframes = 0, submaps = 0;
  int failed_matches = 0, degenerate_matches = 0, odometry_jumps = 0;
  int retried_matches = 0;    // matches that needed the fallback seeds
  int empty_scans = 0;        // no usable reading
  long dropped_readings = 0;  // NaN / inf / too short / no return
  int loop_closures = 0, loop_attempts = 0, closures_downweighted = 0, optimizations = 0;
  int map_rebuilds = 0;
  // CPU seconds per phase (steady clock), for profiling.
  double match_s = 0, insert_s = 0, loop_s = 0, optimize_s = 0, map_s = 0;
};

// The pose estimate of one scan in the trajectory.
struct TrajectoryPoint {
  double time_s;
  Pose2 pose;
  bool keyframe;
};

class Slam {
 public:
  explicit Slam(const Options& options = Options());
  ~Slam();
  Slam(const Slam&) = delete;
  Slam& operator=(const Slam&) = delete;

  // Processes one scan; throws common::Error only on malformed input (sizes differ).
  AddScanResult AddScan(const Scan& scan);
  // Optimises the graph if closures are waiting (Map() does this itself); call before
  // Trajectory() at the end of a run.
  void Flush();

  // The current robot pose estimate in the SLAM map frame.
  Pose2 pose() const { return pose_; }
  // The current map (trinary nav_msgs values, origin = lower-left of cell (0, 0), yaw 0),
  // rebuilt lazily when keyframes were added or the graph was optimised.
  const common::map::OccupancyGrid& Map();
  // Every scan's pose with the current graph (keyframes as optimised, others relative to
  // their keyframe), in input order.
  std::vector<TrajectoryPoint> Trajectory() const;
  // World-from-map transform, given the true world pose of the robot at the first scan
  // (simulation): world_pose = WorldFromMap(true_start) * slam_pose.
  Pose2 WorldFromMap(const Pose2& true_first_pose) const;

  const SlamStats& stats() const { return stats_; }
  // The first warnings (at most 50), e.g. "scan 812 (t=123.4 s): match failed".
  const std::vector<std::string>& warnings() const { return warnings_; }
  const Options& options() const { return options_; }
  const PoseGraph& graph() const { return graph_; }
  size_t MemoryBytes() const;

 private:
  struct Keyframe;
  struct Submap;
  void Warn(const std::string& message);
  // AddScan's steps.
  bool OdometryJumped(const Pose2& delta, double dt, const std::string& where);
  Submap* ActiveSubmap();
  MatchResult MatchFrontEnd(Submap& target, const std::vector<Eigen::Vector2d>& points,
                            const Pose2& predicted_rel, const Pose2& previous_rel,
                            const std::string& where, AddScanResult* result);
  void Preprocess(const Scan& scan, std::vector<Eigen::Vector2d>* points, std::vector<Beam>* beams);
  void AddKeyframe(const Scan& scan, const MatchResult& match, bool matched,
                   std::vector<Eigen::Vector2d> points, std::vector<Beam> beams,
                   AddScanResult* result);
  int DetectLoops(int keyframe);
  void OptimizeNow();
  void InsertIntoSubmap(Submap& s, const Keyframe& kf);
  Pose2 SubmapCorrection(const Submap& s) const;

  Options options_;
  PoseGraph graph_;
  std::vector<std::unique_ptr<Keyframe>> keyframes_;
  std::vector<std::unique_ptr<Submap>> submaps_;
  struct ScanRecord {
    double time_s;
    int keyframe;
    Pose2 relative;  // pose in the keyframe's frame
    bool is_keyframe;
  };
  std::vector<ScanRecord> scans_;
  Pose2 pose_;
  Pose2 rel_;  // the current scan's pose in the frame of the last keyframe
  Pose2 last_odometry_;
  Pose2 last_motion_;  // estimated motion between the last two scans (keyframe frame)
  double last_time_s_ = 0.0;
  Pose2 first_pose_;
  bool have_scan_ = false;
  bool last_degenerate_ = false;  // the previous match was degenerate
  int pending_closures_ = 0;
  int last_optimized_keyframe_ = 0;
  SlamStats stats_;
  std::vector<std::string> warnings_;
  // The published map: rebuilt from all keyframes after an optimisation, extended
  // incrementally otherwise.
  std::unique_ptr<LogOddsGrid> map_grid_;
  common::map::OccupancyGrid map_;
  size_t map_keyframes_ = 0;  // keyframes already in map_grid_
  bool map_stale_ = true;     // map_ needs regenerating from map_grid_
  bool map_rebuild_ = false;  // map_grid_ needs a rebuild (graph moved)
};

}  // namespace navfeat::slam

#endif  // NAVFEAT_SLAM_SLAM_H_
