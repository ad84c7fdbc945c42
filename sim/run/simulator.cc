#include "sim/run/simulator.h"

#include <cmath>
#include <sstream>

#include "common/error.h"
#include "common/random.h"

namespace navfeat::sim::run {
namespace {

robot::RobotConfig WithSubstep(robot::RobotConfig c, double rate_hz, int* substeps) {
  *substeps = std::max(1, static_cast<int>(std::ceil(1.0 / (rate_hz * c.physics_dt_s) - 1e-9)));
  c.physics_dt_s = 1.0 / (rate_hz * *substeps);
  return c;
}

}  // namespace

void SimConfig::Validate() const {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    throw common::Error("sim config: rate_hz must be positive, got " + std::to_string(rate_hz));
  }
  if (max_time_s < 0.0 || !(stall_timeout_s > 0.0)) {
    throw common::Error("sim config: max_time_s must be >= 0 and stall_timeout_s > 0");
  }
  if (!(recovery_after_s >= 0.0) || !(recovery_s > 0.0) || !(recovery_speed_mps > 0.0) ||
      !(recovery_turn_radps >= 0.0)) {
    throw common::Error(
        "sim config: recovery_after_s and recovery_turn_radps must be >= 0, recovery_s and "
        "recovery_speed_mps > 0");
  }
  robot.Validate();
  odometry.Validate();
  controller.Validate();
  lidar.Validate();
}

Simulator::Simulator(world::World world, std::vector<Eigen::Vector2d> path_m, double start_yaw_rad,
                     const SimConfig& config, uint64_t seed)
    : config_(config),
      world_(std::move(world)),
      follower_((config.Validate(), path_m), config.controller),
      odometry_(config.odometry,
                Eigen::Vector3d(path_m.front().x(), path_m.front().y(), start_yaw_rad),
                common::Rng::ForStream(seed, 2)),
      gyro_(config.gyro, common::Rng::ForStream(seed, 3)),
      lidar_(config.lidar, common::Rng::ForStream(seed, 1).NextU64()) {
  const Eigen::Vector3d start(path_m.front().x(), path_m.front().y(), start_yaw_rad);
  robot_ = std::make_unique<robot::Robot>(world_.grid(), world_.panels(),
                                          WithSubstep(config_.robot, config_.rate_hz, &substeps_),
                                          start);
  // Odometry starts where Box2D put the body (its float pose), so frame 0 agrees exactly.
  odometry_ = robot::Odometry(config_.odometry, robot_->pose(), common::Rng::ForStream(seed, 2));
  max_time_s_ = config_.max_time_s > 0.0
                    ? config_.max_time_s
                    : 3.0 * follower_.length_m() / config_.controller.min_speed_mps + 120.0;
}

Simulator::~Simulator() = default;

bool Simulator::done() const { return next_index_ > 0 && follower_.done(); }

Frame Simulator::Step() {
  Frame f;
  f.index = next_index_;
  f.time_s = next_index_ / config_.rate_hz;
  double yaw_rate = 0.0;
  if (next_index_ > 0 && !follower_.done()) {
    const double dt = robot_->config().physics_dt_s;
    for (int k = 0; k < substeps_; ++k) {
      const Eigen::Vector3d before = robot_->pose();
      robot::Command cmd;
      if (recovery_left_s_ > 0.0) {
        cmd.v_mps = -config_.recovery_speed_mps;
        cmd.w_radps = (recoveries_ % 2 == 1 ? 1.0 : -1.0) * config_.recovery_turn_radps;
        recovery_left_s_ -= dt;
      } else {
        cmd = follower_.Update(before);
      }
      robot_->Step(cmd.v_mps, cmd.w_radps);
      const Eigen::Vector3d after = robot_->pose();
      odometry_.Update(after);
      yaw_rate = robot::AngleDiff(after.z(), before.z()) / dt;
    }
    if (follower_.progress_m() > best_progress_m_ + 0.05) {
      best_progress_m_ = follower_.progress_m();
      last_progress_time_s_ = waiting_since_s_ = f.time_s;
      collisions_at_progress_ = robot_->collisions().size();
    }
    if (config_.recovery_after_s > 0.0 && recovery_left_s_ <= 0.0 &&
        (robot_->in_contact() || robot_->collisions().size() > collisions_at_progress_) &&
        f.time_s - waiting_since_s_ > config_.recovery_after_s) {
      ++recoveries_;
      recovery_left_s_ = config_.recovery_s;
      waiting_since_s_ = f.time_s + config_.recovery_s;
    }
    const Eigen::Vector3d p = robot_->pose();
    std::ostringstream where;
    where << "at t = " << f.time_s << " s, pose (" << p.x() << ", " << p.y() << ", " << p.z()
          << "), " << follower_.progress_m() << " of " << follower_.length_m() << " m driven, "
          << robot_->collisions().size() << " collisions, " << recoveries_ << " recoveries";
    if (f.time_s - last_progress_time_s_ > config_.stall_timeout_s) {
      throw common::Error("simulator: the robot is stuck (no progress for " +
                          std::to_string(config_.stall_timeout_s) + " s) " + where.str());
    }
    if (f.time_s > max_time_s_) {
      throw common::Error("simulator: the run exceeded its time limit of " +
                          std::to_string(max_time_s_) + " s " + where.str());
    }
  }
  ++next_index_;
  f.true_pose = robot_->pose();
  f.odom_pose = odometry_.pose();
  f.v_mps = robot_->linear_velocity_mps();
  f.w_radps = robot_->angular_velocity_radps();
  f.gyro_yaw_rate_radps = config_.gyro.enabled ? gyro_.Measure(yaw_rate) : 0.0;
  f.scan = lidar_.Measure(world_, f.true_pose);
  f.num_collisions = static_cast<int>(robot_->collisions().size());
  f.progress_m = follower_.progress_m();
  return f;
}

}  // namespace navfeat::sim::run
