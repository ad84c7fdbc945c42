#include "slam/slam.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "common/error.h"

namespace navfeat::slam {

struct Slam::Keyframe {
  int node = 0;
  double time_s = 0.0;
  Eigen::Vector2d sensor_m{0.0, 0.0};   // laser position in the robot frame
  std::vector<Eigen::Vector2d> points;  // robot frame, for matching
  std::vector<Beam> beams;              // robot frame, for map insertion
};

struct Slam::Submap {
  explicit Submap(const LogOddsOptions& o) : grid(o) {}
  int anchor_node = 0;
  Pose2 anchor_at_build;  // anchor pose when the submap was started = grid frame origin
  LogOddsGrid grid;
  int first_keyframe = 0, last_keyframe = 0, count = 0;
  bool finished = false;
  Eigen::Vector2d centre_sum{0.0, 0.0};  // of keyframe positions, grid frame
  Pose2 last_keyframe_pose;              // the newest keyframe inserted, grid frame
};

namespace {

// Adds the seconds since construction to *sink on destruction.
class PhaseTimer {
 public:
  explicit PhaseTimer(double* sink) : sink_(sink), start_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() {
    *sink_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  double* sink_;
  std::chrono::steady_clock::time_point start_;
};

Eigen::Matrix3d Information(double sigma_xy, double sigma_yaw) {
  return Eigen::Vector3d(1 / (sigma_xy * sigma_xy), 1 / (sigma_xy * sigma_xy),
                         1 / (sigma_yaw * sigma_yaw))
      .asDiagonal();
}

}  // namespace

long SplitReadings(const Scan& scan, const Options& options, std::vector<Eigen::Vector2d>* points,
                   std::vector<Beam>* beams) {
  points->clear();
  beams->clear();
  long dropped = 0;
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i], a = scan.angles_rad[i];
    if (!std::isfinite(r) || !std::isfinite(a) || r < options.min_range_m ||
        r >= options.no_return_range_m) {
      ++dropped;
      continue;
    }
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const Eigen::Vector2d p = scan.sensor_offset.Apply(r * dir);
    if (r <= options.match_range_m) points->push_back(p);
    if (r > options.insert_range_m) {
      beams->push_back({scan.sensor_offset.Apply(options.insert_range_m * dir), false});
    } else {
      beams->push_back({p, true});
    }
  }
  return dropped;
}

Slam::Slam(const Options& options) : options_(options) {
  options_.log_odds.resolution_m = options.resolution_m;
  if (!(options.update_distance_m >= 0) || !(options.update_angle_rad >= 0)) {
    throw common::Error("Slam: update thresholds must be >= 0");
  }
  if (options.submap_keyframes < 2) throw common::Error("Slam: submap_keyframes must be >= 2");
}

Slam::~Slam() = default;

void Slam::Warn(const std::string& message) {
  if (warnings_.size() < 50) warnings_.push_back(message);
}

void Slam::Preprocess(const Scan& scan, std::vector<Eigen::Vector2d>* points,
                      std::vector<Beam>* beams) {
  stats_.dropped_readings += SplitReadings(scan, options_, points, beams);
}

Pose2 Slam::SubmapCorrection(const Submap& s) const {
  return graph_.node(s.anchor_node) * s.anchor_at_build.Inverse();
}

void Slam::InsertIntoSubmap(Submap& s, const Keyframe& kf) {
  // Along the front end's chain (the submap's first keyframe at the anchor pose, each
  // next one at the previous one times the measured motion), not at the graph poses: a
  // submap stays the rigid, self-consistent picture the front end matched against.
  const Pose2 g = s.count == 0 ? s.anchor_at_build : s.last_keyframe_pose * rel_;
  s.last_keyframe_pose = g;
  std::vector<Beam> beams = kf.beams;
  for (Beam& b : beams) b.end_m = g.Apply(b.end_m);
  s.grid.InsertScan(g.Apply(kf.sensor_m), beams);
  s.centre_sum += g.translation();
  s.last_keyframe = static_cast<int>(keyframes_.size()) - 1;
  ++s.count;
}

// An odometry step too long for its time (or a turn too fast): counted, said, and true.
bool Slam::OdometryJumped(const Pose2& delta, double dt, const std::string& where) {
  if (!(delta.translation().norm() >
            std::max(options_.jump_distance_m, options_.jump_speed_mps * dt) ||
        std::abs(delta.yaw_rad) >
            std::max(options_.jump_angle_rad, options_.jump_turn_rate_radps * dt))) {
    return false;
  }
  ++stats_.odometry_jumps;
  std::ostringstream msg;
  msg << where << "odometry jumped by " << delta.translation().norm() << " m / " << delta.yaw_rad
      << " rad; also trying the previous motion and no motion";
  Warn(msg.str());
  return true;
}

// The submap scans are matched against and inserted into: the first one not finished.
Slam::Submap* Slam::ActiveSubmap() {
  for (auto& s : submaps_) {
    if (!s->finished) return s.get();
  }
  return nullptr;
}

// The front end: scan matching in `target`'s frame from the predicted pose (retried wider
// after an odometry jump, or without motion priors when the heading slips); on success rel_
// becomes the matched pose relative to the last keyframe. Counts and warnings as it goes.
MatchResult Slam::MatchFrontEnd(Submap& target, const std::vector<Eigen::Vector2d>& points,
                                const Pose2& predicted_rel, const Pose2& previous_rel,
                                const std::string& where, AddScanResult* result) {
  const MatchOptions& front = options_.front_end;
  PhaseTimer timer(&stats_.match_s);
  const Pose2 kf_local = target.last_keyframe_pose;
  const Pose2 predicted = kf_local * predicted_rel;
  const Pose2 previous = kf_local * previous_rel;
  MatchResult match = MatchScan(target.grid, points, predicted, front);
  // Odometry stalls and catches up in real logs: after a jump, constant velocity and
  // standing still are tried too, wider, and the best-scoring result wins. (Retrying
  // every poor match this way does harm: in clutter the wide window finds wrong poses.)
  if (result->odometry_jump) {
    MatchOptions wide = front;
    wide.window_xy_m *= options_.jump_window_factor;
    wide.window_yaw_rad *= options_.jump_window_factor;
    wide.start_level = std::min(front.start_level + 1, options_.log_odds.pyramid_levels);
    for (const Pose2& seed : {previous * last_motion_, previous, predicted}) {
      const MatchResult m = MatchScan(target.grid, points, seed, wide);
      if (m.score > match.score) match = m;
    }
    ++stats_.retried_matches;
  } else if (!match.ok && options_.slip_yaw_factor > 1) {
    // The heading slips without a reported jump (a fast turn on a smooth floor): the
    // motion priors hold the match near a wrong heading, so one retry searches a wider
    // heading window without them.
    MatchOptions slip = front;
    slip.window_yaw_rad *= options_.slip_yaw_factor;
    slip.prior_weight = slip.prior_xy_per_m2 = slip.prior_yaw_per_rad2 = 0.0;
    const MatchResult m = MatchScan(target.grid, points, predicted, slip);
    if (m.score > match.score) match = m;
    ++stats_.retried_matches;
  }
  result->match_score = match.score;
  if (match.ok) {
    rel_ = kf_local.Between(match.pose);
    // Weak direction in the robot frame of the matched pose (what the edge needs).
    match.weak_direction =
        Eigen::Vector2d(Eigen::Rotation2Dd(-match.pose.yaw_rad) * match.weak_direction);
    if (match.degenerate) {
      ++stats_.degenerate_matches;
      result->degenerate = true;
      // Said once per featureless stretch, not for every scan of it.
      if (!last_degenerate_) {
        const Eigen::Vector2d w =
            Eigen::Rotation2Dd(graph_.node(keyframes_.back()->node).yaw_rad + rel_.yaw_rad) *
            match.weak_direction;
        std::ostringstream msg;
        msg << where << "featureless (corridor): odometry kept along (" << w.x() << ", " << w.y()
            << ")";
        Warn(msg.str());
      }
    }
    last_degenerate_ = match.degenerate;
  } else {
    ++stats_.failed_matches;
    std::ostringstream msg;
    msg << where << "match failed (score " << match.score << "), odometry used";
    Warn(msg.str());
  }
  return match;
}

AddScanResult Slam::AddScan(const Scan& scan) {
  if (scan.ranges_m.size() != scan.angles_rad.size()) {
    throw common::Error("Slam::AddScan: " + std::to_string(scan.ranges_m.size()) + " ranges but " +
                        std::to_string(scan.angles_rad.size()) + " angles");
  }
  if (!scan.odometry.vector().allFinite() || !std::isfinite(scan.time_s)) {
    throw common::Error("Slam::AddScan: non-finite odometry or time at t=" +
                        std::to_string(scan.time_s));
  }
  AddScanResult result;
  const int index = stats_.scans++;
  std::vector<Eigen::Vector2d> points;
  std::vector<Beam> beams;
  Preprocess(scan, &points, &beams);
  std::ostringstream where;
  where << "scan " << index << " (t=" << scan.time_s << " s): ";
  if (points.empty()) {
    ++stats_.empty_scans;
    Warn(where.str() + "no usable reading, odometry only");
  }
  if (!have_scan_) {
    have_scan_ = true;
    pose_ = scan.odometry;
    first_pose_ = pose_;
    last_odometry_ = scan.odometry;
    last_time_s_ = scan.time_s;
    AddKeyframe(scan, MatchResult{}, true, std::move(points), std::move(beams), &result);
    scans_.push_back({scan.time_s, 0, Pose2(), true});
    result.match_ok = true;
    return result;
  }
  Pose2 delta = last_odometry_.Between(scan.odometry);
  last_odometry_ = scan.odometry;
  // Timestamps that do not advance (truncated to 6 digits in some logs) count as 1 s.
  const double dt = scan.time_s > last_time_s_ ? scan.time_s - last_time_s_ : 1.0;
  last_time_s_ = scan.time_s;
  result.odometry_jump = OdometryJumped(delta, dt, where.str());
  // The front end works in the target submap's own frame, chained from the last
  // keyframe's pose there (the frame the submap was built in): after an optimisation the
  // submap (rigid with its anchor) and the last keyframe's graph pose need not agree,
  // and mixing the two frames would put that disagreement into the next motion.
  Submap* target = ActiveSubmap();
  const Pose2 previous_rel = rel_;
  const Pose2 predicted_rel = rel_ * delta;
  MatchResult match;
  rel_ = predicted_rel;
  if (target != nullptr && !points.empty() && options_.scan_matching) {
    match = MatchFrontEnd(*target, points, predicted_rel, previous_rel, where.str(), &result);
  }
  const bool matched = match.ok;
  result.match_ok = matched;
  last_motion_ = previous_rel.Between(rel_);
  const Keyframe& last = *keyframes_.back();
  pose_ = graph_.node(last.node) * rel_;
  if (rel_.translation().norm() >= options_.update_distance_m ||
      std::abs(rel_.yaw_rad) >= options_.update_angle_rad) {
    AddKeyframe(scan, match, matched, std::move(points), std::move(beams), &result);
    scans_.push_back({scan.time_s, static_cast<int>(keyframes_.size()) - 1, Pose2(), true});
  } else {
    scans_.push_back({scan.time_s, static_cast<int>(keyframes_.size()) - 1, rel_, false});
  }
  return result;
}

void Slam::AddKeyframe(const Scan& scan, const MatchResult& match, bool matched,
                       std::vector<Eigen::Vector2d> points, std::vector<Beam> beams,
                       AddScanResult* result) {
  auto kf = std::make_unique<Keyframe>();
  kf->node = graph_.AddNode(pose_);
  kf->time_s = scan.time_s;
  kf->sensor_m = scan.sensor_offset.translation();
  kf->points = std::move(points);
  kf->beams = std::move(beams);
  if (!keyframes_.empty()) {
    GraphEdge e;
    e.from = keyframes_.back()->node;
    e.to = kf->node;
    e.measurement = rel_;
    if (matched) {
      e.information = Information(options_.match_sigma_xy_m, options_.match_sigma_yaw_rad);
      if (match.degenerate) {
        // Along the corridor only odometry speaks: its (weaker) information there.
        const Eigen::Vector2d& w = match.weak_direction;  // robot frame
        const double strong = 1 / (options_.match_sigma_xy_m * options_.match_sigma_xy_m);
        const double weak = 1 / (options_.odom_sigma_xy_m * options_.odom_sigma_xy_m);
        e.information.topLeftCorner<2, 2>() =
            strong * (Eigen::Matrix2d::Identity() - w * w.transpose()) + weak * w * w.transpose();
      }
    } else {
      e.information = Information(options_.odom_sigma_xy_m, options_.odom_sigma_yaw_rad);
    }
    graph_.AddEdge(e);
  }
  keyframes_.push_back(std::move(kf));
  const int k = static_cast<int>(keyframes_.size()) - 1;
  ++stats_.keyframes;
  // Submaps: a new one every half submap, so two always overlap.
  if (submaps_.empty() || submaps_.back()->count >= options_.submap_keyframes / 2) {
    LogOddsOptions lo = options_.log_odds;
    lo.with_field = true;
    auto s = std::make_unique<Submap>(lo);
    s->anchor_node = keyframes_.back()->node;
    s->anchor_at_build = pose_;
    s->first_keyframe = k;
    submaps_.push_back(std::move(s));
    ++stats_.submaps;
  }
  for (auto& s : submaps_) {
    if (s->finished) continue;
    PhaseTimer timer(&stats_.insert_s);
    InsertIntoSubmap(*s, *keyframes_.back());
    if (s->count >= options_.submap_keyframes) {
      s->finished = true;
      s->grid.FreezeField();
    }
  }
  rel_ = Pose2();  // the next scans are relative to this keyframe
  result->map_updated = true;
  map_stale_ = true;
  if (options_.loop_closure && options_.scan_matching) {
    int found = 0;
    {
      PhaseTimer timer(&stats_.loop_s);
      found = DetectLoops(k);
    }
    result->loop_closures = found;
    pending_closures_ += found;
    if (pending_closures_ > 0 &&
        k - last_optimized_keyframe_ >= options_.optimize_interval_keyframes) {
      OptimizeNow();
    }
  }
}

void Slam::Flush() {
  if (pending_closures_ > 0) OptimizeNow();
}

void Slam::OptimizeNow() {
  PhaseTimer timer(&stats_.optimize_s);
  graph_.Optimize(options_.optimizer);
  ++stats_.optimizations;
  pending_closures_ = 0;
  last_optimized_keyframe_ = static_cast<int>(keyframes_.size()) - 1;
  int low = 0;
  for (int i = 0; i < graph_.num_edges(); ++i) {
    if (graph_.edge(i).robust && graph_.edge_weight(i) < 0.1) ++low;
  }
  if (low > stats_.closures_downweighted) {
    Warn("keyframe " + std::to_string(last_optimized_keyframe_) + ": " + std::to_string(low) +
         " loop closure(s) now down-weighted as inconsistent");
  }
  stats_.closures_downweighted = low;
  // The current pose follows its keyframe.
  pose_ = graph_.node(keyframes_.back()->node) * rel_;
  map_rebuild_ = true;
}

int Slam::DetectLoops(int k) {
  const Keyframe& kf = *keyframes_[k];
  if (kf.points.empty()) return 0;
  const Pose2 pose = graph_.node(kf.node);
  std::vector<std::pair<double, Submap*>> near;
  for (auto& s : submaps_) {
    if (!s->finished || s->last_keyframe > k - options_.loop_min_keyframe_gap) continue;
    const Eigen::Vector2d c = SubmapCorrection(*s).Apply(s->centre_sum / s->count);
    const double d = (c - pose.translation()).norm();
    if (d <= options_.loop_search_radius_m) near.push_back({d, s.get()});
  }
  std::sort(near.begin(), near.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  int found = 0;
  for (int i = 0; i < std::min<int>(options_.loop_max_candidates, near.size()); ++i) {
    Submap& s = *near[i].second;
    ++stats_.loop_attempts;
    const Pose2 corr = SubmapCorrection(s);
    const MatchResult m = MatchScan(s.grid, kf.points, corr.Inverse() * pose, options_.loop_match);
    if (!m.ok || m.degenerate) continue;
    GraphEdge e;
    e.from = s.anchor_node;
    e.to = kf.node;
    e.measurement = s.anchor_at_build.Between(m.pose);
    e.information = Information(options_.loop_sigma_xy_m, options_.loop_sigma_yaw_rad);
    e.robust = true;
    graph_.AddEdge(e);
    ++found;
    ++stats_.loop_closures;
  }
  return found;
}

const common::map::OccupancyGrid& Slam::Map() {
  Flush();
  PhaseTimer timer(&stats_.map_s);
  if (map_rebuild_ || !map_grid_) {
    LogOddsOptions lo = options_.log_odds;
    lo.with_field = false;
    map_grid_ = std::make_unique<LogOddsGrid>(lo);
    map_keyframes_ = 0;
    map_rebuild_ = false;
    map_stale_ = true;
    ++stats_.map_rebuilds;
  }
  for (; map_keyframes_ < keyframes_.size(); ++map_keyframes_) {
    const Keyframe& kf = *keyframes_[map_keyframes_];
    const Pose2 g = graph_.node(kf.node);
    std::vector<Beam> beams = kf.beams;
    for (Beam& b : beams) b.end_m = g.Apply(b.end_m);
    map_grid_->InsertScan(g.Apply(kf.sensor_m), beams);
    map_stale_ = true;
  }
  if (map_stale_) {
    map_ = map_grid_->ToOccupancyGrid(options_.occupied_prob, options_.free_prob);
    map_stale_ = false;
  }
  return map_;
}

std::vector<TrajectoryPoint> Slam::Trajectory() const {
  std::vector<TrajectoryPoint> out;
  out.reserve(scans_.size());
  for (const ScanRecord& r : scans_) {
    out.push_back(
        {r.time_s, graph_.node(keyframes_[r.keyframe]->node) * r.relative, r.is_keyframe});
  }
  return out;
}

Pose2 Slam::WorldFromMap(const Pose2& true_first_pose) const {
  return true_first_pose * first_pose_.Inverse();
}

size_t Slam::MemoryBytes() const {
  size_t bytes = map_grid_ ? map_grid_->MemoryBytes() : 0;
  for (const auto& s : submaps_) bytes += s->grid.MemoryBytes();
  for (const auto& k : keyframes_) {
    bytes += k->points.capacity() * sizeof(Eigen::Vector2d) + k->beams.capacity() * sizeof(Beam);
  }
  return bytes;
}

}  // namespace navfeat::slam
