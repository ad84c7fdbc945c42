// Odometry and a yaw-rate gyro simulated from the robot's true motion.
//
// Odometry noise, the variance form of the classic odometry motion model (Thrun et al.,
// Probabilistic Robotics §5.4): for each true increment — translation d (m) along the
// motion and rotation r (rad) in the robot frame — the reported increment is
//   d' = d * (1 + scale_error) + N(0, trans_per_m^2 |d| + trans_per_rad^2 |r|)
//   r' = r + N(0, rot_per_rad^2 |r| + rot_per_m^2 |d|)
// so the errors grow like a random walk: after 1 m straight the translation error has
// std dev trans_per_m (m) and the heading rot_per_m (rad), whatever the step size. The
// reported increment is applied in the odometry's own frame, which starts at the true
// start pose. The true pose is kept separately by the caller (Robot::pose()).
//
// Gyro: true yaw rate + constant bias + N(0, noise_radps) per reading.
// Poses are (x_m, y_m, yaw_rad), world (map) frame, yaw in (-pi, pi].
#ifndef NAVFEAT_SIM_ROBOT_ODOMETRY_H_
#define NAVFEAT_SIM_ROBOT_ODOMETRY_H_

#include <Eigen/Core>

#include "common/random.h"

namespace navfeat::sim::robot {

struct OdometryNoise {
  double trans_per_m = 0.02;   // m of translation error std dev per sqrt(m) driven
  double trans_per_rad = 0.0;  // m per sqrt(rad) turned
  double rot_per_rad = 0.02;   // rad per sqrt(rad) turned
  double rot_per_m = 0.01;     // rad per sqrt(m) driven
  double scale_error = 0.0;    // systematic relative error of the distance
  void Validate() const;
};

class Odometry {
 public:
  Odometry(const OdometryNoise& noise, const Eigen::Vector3d& start_pose, common::Rng rng);
  // Integrates the motion from the previous true pose to `true_pose`.
  void Update(const Eigen::Vector3d& true_pose);
  const Eigen::Vector3d& pose() const { return pose_; }
  double distance_m() const { return distance_m_; }  // true distance driven

 private:
  OdometryNoise noise_;
  common::Rng rng_;
  Eigen::Vector3d last_true_;
  Eigen::Vector3d pose_;
  double distance_m_ = 0.0;
};

struct GyroConfig {
  bool enabled = true;
  double noise_radps = 0.005;
  double bias_radps = 0.0;
};

class Gyro {
 public:
  Gyro(const GyroConfig& config, common::Rng rng) : config_(config), rng_(rng) {}
  double Measure(double true_yaw_rate_radps) {
    return true_yaw_rate_radps + config_.bias_radps + rng_.Normal(0.0, config_.noise_radps);
  }

 private:
  GyroConfig config_;
  common::Rng rng_;
};

// a - b wrapped to (-pi, pi].
double AngleDiff(double a, double b);

}  // namespace navfeat::sim::robot

#endif  // NAVFEAT_SIM_ROBOT_ODOMETRY_H_
