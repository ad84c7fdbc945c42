#include "sim/robot/controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.h"

namespace navfeat::sim::robot {
namespace {

constexpr double kStepM = 0.1;

std::vector<Eigen::Vector2d> Resample(const std::vector<Eigen::Vector2d>& p) {
  std::vector<Eigen::Vector2d> out{p.front()};
  double carried = 0.0;
  for (size_t i = 1; i < p.size(); ++i) {
    const Eigen::Vector2d a = p[i - 1], d = p[i] - a;
    const double len = d.norm();
    if (len < 1e-12) continue;
    double s = kStepM - carried;
    for (; s <= len; s += kStepM) out.push_back(a + d * (s / len));
    carried = len - (s - kStepM);
  }
  if ((out.back() - p.back()).norm() > 1e-9) out.push_back(p.back());
  return out;
}

// Point at arc length s along a polyline sampled every kStepM (clamped to its ends).
Eigen::Vector2d At(const std::vector<Eigen::Vector2d>& leg, double s) {
  if (s <= 0.0) return leg.front();
  const size_t i = static_cast<size_t>(s / kStepM);
  if (i + 1 >= leg.size()) return leg.back();
  const double len = (leg[i + 1] - leg[i]).norm();
  const double t = len > 0 ? std::min(1.0, (s - i * kStepM) / len) : 0.0;
  return leg[i] + t * (leg[i + 1] - leg[i]);
}

// Arc length in the resampling's own measure (point i at i * kStepM, the last one at its
// distance from the one before), which At() and the projection use: the chords between
// samples are shorter than kStepM where the path bends, so summing them would put the
// leg's end short of its last point.
double LegLength(const std::vector<Eigen::Vector2d>& leg) {
  if (leg.size() < 2) return 0.0;
  return (leg.size() - 2) * kStepM + (leg.back() - leg[leg.size() - 2]).norm();
}

}  // namespace

void ControllerConfig::Validate() const {
  if (!(min_speed_mps > 0.0 && max_speed_mps >= min_speed_mps)) {
    throw common::Error("controller: need 0 < min_speed_mps <= max_speed_mps");
  }
  if (!(lookahead_m > 0.0 && max_angular_speed_radps > 0.0 && goal_tolerance_m > 0.0 &&
        decel_mps2 > 0.0)) {
    throw common::Error(
        "controller: lookahead_m, max_angular_speed_radps, goal_tolerance_m and decel_mps2 must "
        "be positive");
  }
}

PathFollower::PathFollower(const std::vector<Eigen::Vector2d>& path_m,
                           const ControllerConfig& config)
    : config_(config) {
  config_.Validate();
  if (path_m.empty()) throw common::Error("controller: empty path");
  const std::vector<Eigen::Vector2d> p = Resample(path_m);
  // Cusps: the direction over +-0.5 m turns by more than cusp_angle_rad; one per run.
  const int k = 5;
  std::vector<size_t> cuts;
  for (size_t i = k; i + k < p.size();) {
    const Eigen::Vector2d a = p[i] - p[i - k], b = p[i + k] - p[i];
    const double turn = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
    if (turn <= config_.cusp_angle_rad) {
      ++i;
      continue;
    }
    // Within the run of sharp points, cut where the path is farthest out: the
    // point farthest from where the run began.
    size_t best = i, j = i;
    double best_d = -1.0;
    for (; j + k < p.size(); ++j) {
      const Eigen::Vector2d a2 = p[j] - p[j - k], b2 = p[j + k] - p[j];
      if (std::abs(std::atan2(a2.x() * b2.y() - a2.y() * b2.x(), a2.dot(b2))) <=
          config_.cusp_angle_rad)
        break;
      const double d = (p[j] - p[i - k]).norm();
      if (d > best_d) best_d = d, best = j;
    }
    cuts.push_back(best);
    i = j;
  }
  size_t from = 0;
  cuts.push_back(p.size() - 1);
  for (size_t cut : cuts) {
    if (cut <= from && !legs_.empty()) continue;
    legs_.emplace_back(p.begin() + from, p.begin() + cut + 1);
    from = cut;
  }
  double start = 0.0;
  for (const auto& leg : legs_) {
    leg_start_m_.push_back(start);
    start += LegLength(leg);
  }
  total_m_ = start;
}

double PathFollower::progress_m() const {
  if (done()) return total_m_;
  return leg_start_m_[leg_] + s_m_;
}

Command PathFollower::Update(const Eigen::Vector3d& pose) {
  const Eigen::Vector2d xy = pose.head<2>();
  while (!done()) {
    const auto& leg = legs_[leg_];
    const double len = LegLength(leg);
    // Project onto the leg, searching from the last projection up to 1.5 m ahead.
    const size_t i0 = static_cast<size_t>(s_m_ / kStepM);
    const size_t i1 = std::min(leg.size() - 1, i0 + static_cast<size_t>(1.5 / kStepM) + 1);
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = i0; i <= i1; ++i) {
      const double d = (leg[i] - xy).squaredNorm();
      if (d < best) best = d, s_m_ = std::max(s_m_, std::min(len, i * kStepM));
    }
    const double to_end = (leg.back() - xy).norm();
    // Reached: close to the end, or projected onto it and nearly there (no orbiting).
    if (to_end <= config_.goal_tolerance_m || leg.size() == 1 ||
        (s_m_ >= len - 0.5 * kStepM && to_end <= 3.0 * config_.goal_tolerance_m)) {
      ++leg_;
      s_m_ = 0.0;
      continue;
    }
    break;
  }
  if (done()) return {};
  const auto& leg = legs_[leg_];
  const double len = LegLength(leg);
  // The lookahead point, moved further on while it lies close to the robot (where the
  // path doubles back on itself its direction says nothing); near the leg's end, the end.
  double s_target = s_m_ + config_.lookahead_m;
  Eigen::Vector2d target = At(leg, s_target);
  while (s_target < len && (target - xy).norm() < 0.5 * config_.lookahead_m) {
    s_target += kStepM;
    target = At(leg, s_target);
  }
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  const Eigen::Vector2d d = target - xy;
  const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const double dist = std::max(local.norm(), 1e-6);
  const double alpha = std::atan2(local.y(), local.x());
  Command cmd;
  if (std::abs(alpha) > config_.turn_in_place_rad) {
    cmd.w_radps = std::copysign(config_.max_angular_speed_radps, alpha);
    return cmd;
  }
  const double curvature = 2.0 * std::sin(alpha) / std::max(dist, 0.5 * config_.lookahead_m);
  double v = config_.max_speed_mps / (1.0 + config_.slow_gain * std::abs(curvature));
  v = std::clamp(v, config_.min_speed_mps, config_.max_speed_mps);
  // Room to stop at the leg's end (a cusp or the path's end).
  const double remaining = std::max(0.0, len - s_m_);
  const double v_stop =
      std::sqrt(2.0 * config_.decel_mps2 * std::max(remaining, (leg.back() - xy).norm()));
  v = std::min(v, std::max(v_stop, 0.1));
  double w = v * curvature;
  if (std::abs(w) > config_.max_angular_speed_radps) {
    v *= config_.max_angular_speed_radps / std::abs(w);
    w = std::copysign(config_.max_angular_speed_radps, w);
  }
  cmd.v_mps = v;
  cmd.w_radps = w;
  return cmd;
}

}  // namespace navfeat::sim::robot
