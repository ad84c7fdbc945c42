#include "sim/robot/odometry.h"

#include <cmath>
#include <string>

#include "common/error.h"

namespace navfeat::sim::robot {

double AngleDiff(double a, double b) {
  double d = std::remainder(a - b, 2.0 * M_PI);
  if (d <= -M_PI) d += 2.0 * M_PI;
  return d;
}

void OdometryNoise::Validate() const {
  const auto non_negative = [](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      throw common::Error(std::string("odometry noise: ") + name + " must be >= 0, got " +
                          std::to_string(v));
    }
  };
  non_negative(trans_per_m, "trans_per_m");
  non_negative(trans_per_rad, "trans_per_rad");
  non_negative(rot_per_rad, "rot_per_rad");
  non_negative(rot_per_m, "rot_per_m");
  if (!std::isfinite(scale_error) || scale_error <= -1.0) {
    throw common::Error("odometry noise: scale_error must be > -1, got " +
                        std::to_string(scale_error));
  }
}

Odometry::Odometry(const OdometryNoise& noise, const Eigen::Vector3d& start_pose, common::Rng rng)
    : noise_(noise), rng_(rng), last_true_(start_pose), pose_(start_pose) {
  noise_.Validate();
}

void Odometry::Update(const Eigen::Vector3d& true_pose) {
  // The true increment in the robot frame of the previous pose.
  const double c = std::cos(last_true_.z()), s = std::sin(last_true_.z());
  const Eigen::Vector2d dw = true_pose.head<2>() - last_true_.head<2>();
  const Eigen::Vector2d local(c * dw.x() + s * dw.y(), -s * dw.x() + c * dw.y());
  const double r = AngleDiff(true_pose.z(), last_true_.z());
  const double d = local.norm();
  last_true_ = true_pose;
  distance_m_ += d;
  // Two draws every update, even when standing still, so streams stay aligned.
  const double e_trans =
      rng_.Normal() * std::sqrt(noise_.trans_per_m * noise_.trans_per_m * d +
                                noise_.trans_per_rad * noise_.trans_per_rad * std::abs(r));
  const double e_rot =
      rng_.Normal() * std::sqrt(noise_.rot_per_rad * noise_.rot_per_rad * std::abs(r) +
                                noise_.rot_per_m * noise_.rot_per_m * d);
  Eigen::Vector2d noisy = local * (1.0 + noise_.scale_error);
  if (d > 1e-12) noisy += local / d * e_trans;
  const double co = std::cos(pose_.z()), so = std::sin(pose_.z());
  pose_.x() += co * noisy.x() - so * noisy.y();
  pose_.y() += so * noisy.x() + co * noisy.y();
  pose_.z() = AngleDiff(pose_.z() + r + e_rot, 0.0);
}

}  // namespace navfeat::sim::robot
