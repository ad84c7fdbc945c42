#include "sim/world/lidar.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"

namespace navfeat::sim::world {

void LidarConfig::Validate() const {
  auto bad = [](const std::string& field, const std::string& what) {
    return common::Error("lidar config: " + field + ": " + what);
  };
  if (num_beams < 1)
    throw bad("num_beams", "expected at least 1, got " + std::to_string(num_beams));
  if (!(fov_rad > 0.0 && fov_rad <= 2.0 * M_PI + 1e-12))
    throw bad("fov_rad", "expected in (0, 2*pi], got " + std::to_string(fov_rad));
  if (!(max_range_m > 0.0 && std::isfinite(max_range_m)))
    throw bad("max_range_m",
              "expected a positive finite range, got " + std::to_string(max_range_m));
  if (!(range_noise_stddev_m >= 0.0))
    throw bad("range_noise_stddev_m", "expected >= 0, got " + std::to_string(range_noise_stddev_m));
  if (!(dropout_prob >= 0.0 && dropout_prob <= 1.0))
    throw bad("dropout_prob", "expected in [0, 1], got " + std::to_string(dropout_prob));
}

Eigen::Vector2d Scan::Endpoint(int i) const {
  const double a = sensor_pose.z() + BeamAngle(i);
  return sensor_pose.head<2>() + ranges_m[i] * Eigen::Vector2d(std::cos(a), std::sin(a));
}

Eigen::Vector3d ComposePose(const Eigen::Vector3d& p, const Eigen::Vector3d& o) {
  const double c = std::cos(p.z()), s = std::sin(p.z());
  return {p.x() + c * o.x() - s * o.y(), p.y() + s * o.x() + c * o.y(), p.z() + o.z()};
}

Lidar::Lidar(const LidarConfig& config, uint64_t seed) : config_(config), rng_(seed) {
  config_.Validate();
}

Scan Lidar::MeasureExact(const World& world, const Eigen::Vector3d& robot_pose) const {
  return MeasureExact(world.caster(), robot_pose);
}

Scan Lidar::MeasureExact(const RayCaster& caster, const Eigen::Vector3d& robot_pose) const {
  Scan scan;
  scan.angle_min_rad = config_.angle_min_rad();
  scan.angle_increment_rad = config_.angle_increment_rad();
  scan.max_range_m = config_.max_range_m;
  scan.sensor_pose = ComposePose(robot_pose, config_.mount_offset);
  scan.ranges_m.resize(config_.num_beams);
  caster.CastFan(scan.sensor_pose.head<2>(), scan.sensor_pose.z() + scan.angle_min_rad,
                 scan.angle_increment_rad, config_.num_beams, config_.max_range_m,
                 scan.ranges_m.data());
  return scan;
}

Scan Lidar::Measure(const World& world, const Eigen::Vector3d& robot_pose) {
  Scan scan = MeasureExact(world, robot_pose);
  const double max_r = config_.max_range_m;
  for (double& r : scan.ranges_m) {
    // Both draws for every beam keep the stream aligned whatever the outcomes.
    const bool drop = rng_.Uniform() < config_.dropout_prob;
    const double noise = rng_.Normal() * config_.range_noise_stddev_m;
    if (drop || r >= max_r) {
      r = max_r;
    } else {
      // A return stays a return: never pushed onto max range by the noise.
      r = std::clamp(r + noise, 0.0, std::nextafter(max_r, 0.0));
    }
  }
  return scan;
}

}  // namespace navfeat::sim::world
