// The simulation loop, frame by frame: a World (grid + door panels, sim/world), the
// Box2D robot (sim/robot) following a planned path with pure pursuit, odometry and gyro
// from its true motion, and a LiDAR scan per frame. The run recorder drives it to write
// a run; the dataset generator and the online runtime drive it with SLAM in the loop.
//
// Timing: frame k is at time k / rate_hz exactly; between frames the physics runs in
// equal substeps of at most robot.physics_dt_s, and odometry integrates every substep.
// Frame 0 is measured at the start pose before anything moves. Randomness: streams
// Rng::ForStream(seed, 1) LiDAR, 2 odometry, 3 gyro (the World draws its doors itself).
//
// Poses (x_m, y_m, yaw_rad) in the world (map) frame (common/map/grid.h).
#ifndef NAVFEAT_SIM_RUN_SIMULATOR_H_
#define NAVFEAT_SIM_RUN_SIMULATOR_H_

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/robot/controller.h"
#include "sim/robot/odometry.h"
#include "sim/robot/robot.h"
#include "sim/world/lidar.h"
#include "sim/world/world.h"

namespace navfeat::sim::run {

struct SimConfig {
  double rate_hz = 10.0;
  robot::RobotConfig robot;
  robot::OdometryNoise odometry;
  robot::GyroConfig gyro;
  robot::ControllerConfig controller;
  world::LidarConfig lidar;
  // A run ends with an Error when it takes longer than this (0: 3 x the path length at
  // the controller's minimum speed + 120 s) or makes no progress for stall_timeout_s.
  double max_time_s = 0.0;
  double stall_timeout_s = 60.0;
  // Recovery (session 11): a robot that touches something (or touched it since it last made
  // progress) and has made no progress for
  // recovery_after_s backs off — reversing at recovery_speed_mps for recovery_s, turning
  // at recovery_turn_radps, left and right by turns — and then follows its path again,
  // as move_base's recovery behaviours do. Pure pursuit alone pushed on against a corner it
  // had hooked (2 of 72 recipe runs stuck, 2 of 24 with furniture). 0 disables it.
  double recovery_after_s = 3.0;
  double recovery_s = 1.5;
  double recovery_speed_mps = 0.25;
  double recovery_turn_radps = 0.5;
  void Validate() const;  // throws common::Error naming the bad field
};

struct Frame {
  int index = 0;
  double time_s = 0.0;
  Eigen::Vector3d true_pose{0, 0, 0};
  Eigen::Vector3d odom_pose{0, 0, 0};
  double v_mps = 0.0;  // commanded (acceleration-limited) velocities
  double w_radps = 0.0;
  double gyro_yaw_rate_radps = 0.0;  // 0 when the gyro is disabled
  world::Scan scan;                  // taken at true_pose
  int num_collisions = 0;            // contacts begun so far in the run
  double progress_m = 0.0;           // along the path
};

class Simulator {
 public:
  // The robot starts on path_m.front() facing start_yaw_rad.
  Simulator(world::World world, std::vector<Eigen::Vector2d> path_m, double start_yaw_rad,
            const SimConfig& config, uint64_t seed);
  ~Simulator();

  // The next frame (the first call returns frame 0 at the start pose).
  Frame Step();
  // True once the robot has reached the end of the path (the last frame returned
  // is then the final one).
  bool done() const;

  const world::World& world() const { return world_; }
  const SimConfig& config() const { return config_; }
  const std::vector<robot::Collision>& collisions() const { return robot_->collisions(); }
  double path_length_m() const { return follower_.length_m(); }
  double max_time_s() const { return max_time_s_; }
  double distance_m() const { return odometry_.distance_m(); }
  int num_recoveries() const { return recoveries_; }

 private:
  SimConfig config_;
  world::World world_;
  std::unique_ptr<robot::Robot> robot_;
  robot::PathFollower follower_;
  robot::Odometry odometry_;
  robot::Gyro gyro_;
  world::Lidar lidar_;
  int substeps_ = 1;
  int next_index_ = 0;
  double max_time_s_ = 0.0;
  double best_progress_m_ = 0.0;
  double last_progress_time_s_ = 0.0;
  // Recovery state: time left backing off, how many so far, the collisions counted when
  // progress (or the last recovery) was last made, and since when the robot is waiting.
  double recovery_left_s_ = 0.0;
  int recoveries_ = 0;
  size_t collisions_at_progress_ = 0;
  double waiting_since_s_ = 0.0;
};

}  // namespace navfeat::sim::run

#endif  // NAVFEAT_SIM_RUN_SIMULATOR_H_
