// A Stage-like planar LiDAR (default: SICK LMS-111 as in the paper, 270° field of view,
// 541 beams at 0.5°, 20 m) over a World: exact ray casts (sim/world/raycast.h) plus
// seeded Gaussian range noise and dropouts.
//
// Beam geometry: beam i of n points at angle_min + i * angle_increment in the sensor
// frame, angle_min = -fov/2, angle_increment = fov/(n-1), so the first and last beams lie
// exactly on the edges of the field of view (n = 1: one beam straight ahead). Angles are
// counter-clockwise, 0 = the sensor's +x axis. The sensor pose is the robot pose
// composed with the mounting offset (x_m, y_m forward/left in the robot frame, yaw_rad).
//
// Noise, per beam, drawn in beam order from the Lidar's own Rng (same seed and same poses
// => the same ranges): with probability dropout_prob the beam returns max_range_m (no
// return); else a beam that hit something gets N(0, range_noise_stddev_m) added, clamped
// to [0, max_range_m) (a return never turns into a no-return); a beam that hit nothing
// returns max_range_m. Both random draws are made for every beam, so one beam's outcome
// never shifts the next beam's numbers.
#ifndef NAVFEAT_SIM_WORLD_LIDAR_H_
#define NAVFEAT_SIM_WORLD_LIDAR_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/random.h"
#include "sim/world/world.h"

namespace navfeat::sim::world {

struct LidarConfig {
  double fov_rad = 270.0 * M_PI / 180.0;
  int num_beams = 541;
  double max_range_m = 20.0;
  double range_noise_stddev_m = 0.01;
  double dropout_prob = 0.0;
  Eigen::Vector3d mount_offset{0.0, 0.0, 0.0};  // x_m, y_m, yaw_rad in the robot frame

  double angle_min_rad() const { return num_beams > 1 ? -0.5 * fov_rad : 0.0; }
  double angle_increment_rad() const { return num_beams > 1 ? fov_rad / (num_beams - 1) : 0.0; }
  // Throws common::Error naming the bad field (beams < 1, fov outside (0, 2π], ...).
  void Validate() const;
};

struct Scan {
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double max_range_m = 0.0;
  std::vector<double> ranges_m;                // max_range_m = no return
  Eigen::Vector3d sensor_pose{0.0, 0.0, 0.0};  // x_m, y_m, yaw_rad in the world (map) frame

  double BeamAngle(int i) const { return angle_min_rad + i * angle_increment_rad; }
  // End point of beam i in the world frame.
  Eigen::Vector2d Endpoint(int i) const;
};

// Sensor pose in the world of a sensor mounted at `offset` on a robot at `robot_pose`.
Eigen::Vector3d ComposePose(const Eigen::Vector3d& robot_pose, const Eigen::Vector3d& offset);

class Lidar {
 public:
  Lidar(const LidarConfig& config, uint64_t seed);

  const LidarConfig& config() const { return config_; }
  // A noisy scan of `world` from a robot at robot_pose (x_m, y_m, yaw_rad, world frame).
  Scan Measure(const World& world, const Eigen::Vector3d& robot_pose);
  // The same scan without noise or dropouts (does not touch the Rng).
  Scan MeasureExact(const World& world, const Eigen::Vector3d& robot_pose) const;
  Scan MeasureExact(const RayCaster& caster, const Eigen::Vector3d& robot_pose) const;

 private:
  LidarConfig config_;
  common::Rng rng_;
};

}  // namespace navfeat::sim::world

#endif  // NAVFEAT_SIM_WORLD_LIDAR_H_
