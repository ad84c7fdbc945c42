// The simulated robot: a Box2D (2.4) dynamic box body driven by linear and angular
// velocity commands under acceleration limits, among static walls and door panels.
//
// Walls: every solid cell (occupied; unknown too unless configured otherwise, as the
// laser treats it) merged into rectangles — runs of a row joined with equal runs of the
// rows above — so a building needs thousands of fixtures, not millions; plus a frame
// around the grid. Door panels (sim/world) are static boxes. Box2D's continuous
// collision keeps the body from tunnelling; when a new contact begins the robot's
// velocities are zeroed (it stops) and the contact is recorded.
//
// Coordinates: poses (x_m, y_m, yaw_rad) in the world (map) frame (common/map/grid.h); the
// robot frame is x forward, y left, its origin at the footprint's centre. Internally
// Box2D works relative to the grid origin so its float maths stays precise.
#ifndef NAVFEAT_SIM_ROBOT_ROBOT_H_
#define NAVFEAT_SIM_ROBOT_ROBOT_H_

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "common/map/grid.h"
#include "sim/world/raycast.h"

class b2World;
class b2Body;

namespace navfeat::sim::robot {

struct RobotConfig {
  double length_m = 0.99;  // Clearpath Husky footprint
  double width_m = 0.67;
  double max_linear_speed_mps = 1.0;
  double max_angular_speed_radps = 2.0;
  double max_linear_accel_mps2 = 1.0;
  double max_angular_accel_radps2 = 3.0;
  double physics_dt_s = 0.02;
  bool unknown_is_solid = true;  // unknown cells and the map's outside are walls
  // Radius of the smallest disc that holds the footprint.
  double circumradius_m() const;
  // Throws common::Error naming the bad field.
  void Validate() const;
};

struct Collision {
  double time_s = 0.0;
  Eigen::Vector3d pose{0, 0, 0};  // robot pose when it began
  Eigen::Vector2d point_m{0, 0};  // a contact point, world frame
  int panel = -1;                 // index into the panels given, -1 = a wall
};

class Robot {
 public:
  Robot(const common::map::OccupancyGrid& grid, const std::vector<world::Panel>& panels,
        const RobotConfig& config, const Eigen::Vector3d& start_pose);
  ~Robot();
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  // One physics step of config.physics_dt_s towards the commanded velocities.
  void Step(double linear_cmd_mps, double angular_cmd_radps);

  Eigen::Vector3d pose() const;  // true pose, yaw in (-pi, pi]
  double linear_velocity_mps() const { return v_mps_; }
  double angular_velocity_radps() const { return w_radps_; }
  double time_s() const { return time_s_; }
  bool in_contact() const;
  const std::vector<Collision>& collisions() const { return collisions_; }
  int num_wall_fixtures() const { return num_wall_fixtures_; }
  const RobotConfig& config() const { return config_; }

 private:
  class Listener;

  RobotConfig config_;
  Eigen::Vector2d offset_m_;  // world position of Box2D's origin
  std::unique_ptr<b2World> world_;
  std::unique_ptr<Listener> listener_;
  b2Body* body_ = nullptr;
  double v_mps_ = 0.0, w_radps_ = 0.0;
  double time_s_ = 0.0;
  int num_wall_fixtures_ = 0;
  std::vector<Collision> collisions_;
};

// The solid cells as rectangles [x0, x1) x [y0, y1) in cell units (exposed for tests).
struct CellRect {
  int x0, y0, x1, y1;
  bool operator==(const CellRect&) const = default;
};
std::vector<CellRect> MergeSolidCells(const common::map::OccupancyGrid& grid,
                                      bool unknown_is_solid);

}  // namespace navfeat::sim::robot

#endif  // NAVFEAT_SIM_ROBOT_ROBOT_H_
