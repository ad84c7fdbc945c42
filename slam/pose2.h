// SE(2) poses for the SLAM: (x_m, y_m, yaw_rad) with composition, inverse and the
// relative pose ("between"). Convention: a pose maps points of its local frame into the
// parent frame, p_parent = R(yaw) * p_local + (x, y); yaw is counter-clockwise from +x,
// and angles are kept in (-pi, pi].
#ifndef NAVFEAT_SLAM_POSE2_H_
#define NAVFEAT_SLAM_POSE2_H_

#include <Eigen/Core>
#include <cmath>

namespace navfeat::slam {

// Wraps an angle into (-pi, pi].
inline double NormalizeAngle(double a_rad) {
  a_rad = std::remainder(a_rad, 2.0 * M_PI);
  if (a_rad <= -M_PI) a_rad += 2.0 * M_PI;
  return a_rad;
}

// Pose2::Apply of one pose to many points: the yaw's cosine and sine computed once (Apply
// itself goes through it, so the results are the same bits).
struct PoseApplier {
  double x_m = 0.0, y_m = 0.0, c = 1.0, s = 0.0;
  Eigen::Vector2d operator()(const Eigen::Vector2d& p) const {
    return {x_m + c * p.x() - s * p.y(), y_m + s * p.x() + c * p.y()};
  }
};

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  Pose2() = default;
  Pose2(double x, double y, double yaw) : x_m(x), y_m(y), yaw_rad(NormalizeAngle(yaw)) {}
  explicit Pose2(const Eigen::Vector3d& v) : Pose2(v.x(), v.y(), v.z()) {}

  Eigen::Vector3d vector() const { return {x_m, y_m, yaw_rad}; }
  Eigen::Vector2d translation() const { return {x_m, y_m}; }

  // this * other: `other` expressed in this pose's frame, mapped to the parent frame.
  Pose2 operator*(const Pose2& o) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return Pose2(x_m + c * o.x_m - s * o.y_m, y_m + s * o.x_m + c * o.y_m, yaw_rad + o.yaw_rad);
  }
  Pose2 Inverse() const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return Pose2(-c * x_m - s * y_m, s * x_m - c * y_m, -yaw_rad);
  }
  // The pose of `o` in this pose's frame: Inverse() * o.
  Pose2 Between(const Pose2& o) const { return Inverse() * o; }

  Eigen::Vector2d Apply(const Eigen::Vector2d& p) const { return Applier()(p); }
  PoseApplier Applier() const { return {x_m, y_m, std::cos(yaw_rad), std::sin(yaw_rad)}; }
};

}  // namespace navfeat::slam

#endif  // NAVFEAT_SLAM_POSE2_H_
