#include "sim/world/lidar.h"

#include <cmath>

#include "sim/common/error.h"

namespace navfeat::sim::world {

void LidarConfig::Validate() const {}
Eigen::Vector2d Scan::Endpoint(int i) const {
  const double a = sensor_pose.z() + BeamAngle(i);
  return sensor_pose.head<2>() + ranges_m[i] * Eigen::Vector2d(std::cos(a), std::sin(a));
}
Eigen::Vector3d ComposePose(const Eigen::Vector3d& p, const Eigen::Vector3d& o) {
  const double c = std::cos(p.z()), s = std::sin(p.z());
  return {p.x() + c * o.x() - s * o.y(), p.y() + s * o.x() + c * o.y(), p.z() + o.z()};
}
Lidar::Lidar(const LidarConfig& config, uint64_t seed) : config_(config), rng_(seed) {}
Scan Lidar::Measure(const World&, const Eigen::Vector3d&) {
  throw common::Error("not implemented");
}
Scan Lidar::MeasureExact(const World& w, const Eigen::Vector3d& p) const {
  return MeasureExact(w.caster(), p);
}
Scan Lidar::MeasureExact(const RayCaster&, const Eigen::Vector3d&) const {
  throw common::Error("not implemented");
}

}  // namespace navfeat::sim::world
