// Path following by pure pursuit (Coulter 1992) for a differential-drive robot.
//
// The path (world metres, map frame) is resampled every 0.1 m and cut at cusps —
// places where it turns back by more than `cusp_angle_rad` (dead ends of an every-edge
// route) — into legs. On a leg the robot steers for the point `lookahead_m` ahead of
// its projection on the path (searched only a short way ahead, so a route passing the
// same corridor twice is followed in order), curvature k = 2 sin(alpha) / L, speed
// max_speed / (1 + slow_gain |k|) bounded to [min_speed, max_speed], so it slows for
// turns, and limited near the leg's end so it can stop there. If the target lies more
// than turn_in_place_rad off its heading it turns on the spot. A leg ends when the
// robot is within goal_tolerance_m of its last point; the path ends with the last leg.
//
// Poses (x_m, y_m, yaw_rad) in the world frame; commands are (v_mps, w_radps).
#ifndef NAVFEAT_SIM_ROBOT_CONTROLLER_H_
#define NAVFEAT_SIM_ROBOT_CONTROLLER_H_

#include <Eigen/Core>
#include <vector>

namespace navfeat::sim::robot {

struct ControllerConfig {
  double max_speed_mps = 0.8;
  double min_speed_mps = 0.3;
  double max_angular_speed_radps = 1.2;
  double lookahead_m = 0.8;
  double slow_gain = 1.0;  // m: speed / (1 + slow_gain * curvature)
  double turn_in_place_rad = 0.9;
  double goal_tolerance_m = 0.15;
  double cusp_angle_rad = 2.0;  // ~115 degrees
  double decel_mps2 = 0.8;      // for stopping at a leg's end
  void Validate() const;
};

struct Command {
  double v_mps = 0.0;
  double w_radps = 0.0;
};

class PathFollower {
 public:
  PathFollower(const std::vector<Eigen::Vector2d>& path_m, const ControllerConfig& config);

  Command Update(const Eigen::Vector3d& pose);
  bool done() const { return leg_ >= legs_.size(); }
  int num_legs() const { return static_cast<int>(legs_.size()); }
  int leg() const { return static_cast<int>(leg_); }
  // The legs: the path resampled every 0.1 m and cut at its cusps.
  const std::vector<std::vector<Eigen::Vector2d>>& legs() const { return legs_; }
  // Path length driven so far along the legs (by projection), metres.
  double progress_m() const;
  double length_m() const { return total_m_; }

 private:
  ControllerConfig config_;
  std::vector<std::vector<Eigen::Vector2d>> legs_;
  std::vector<double> leg_start_m_;  // arc length of each leg's start along the path
  double total_m_ = 0.0;
  size_t leg_ = 0;
  double s_m_ = 0.0;  // projection's arc length on the current leg
};

}  // namespace navfeat::sim::robot

#endif  // NAVFEAT_SIM_ROBOT_CONTROLLER_H_
