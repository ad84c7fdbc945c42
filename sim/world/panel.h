// Panel: a door panel as a thin rigid rectangle, and the exact ray–rectangle
// intersection (slab test in the panel's own frame) the laser uses.
//
// Coordinates: world metres and radians in the map frame (common/map/grid.h). One short
// edge of the rectangle is centred on the hinge point; the long axis leaves the hinge at
// yaw_rad; the rectangle is length_m long and thickness_m thick, centred on its axis.
#ifndef NAVFEAT_SIM_WORLD_PANEL_H_
#define NAVFEAT_SIM_WORLD_PANEL_H_

#include <Eigen/Core>
#include <array>

namespace navfeat::sim::world {

// A thin rigid rectangle (a door panel), in world metres.
struct Panel {
  Eigen::Vector2d hinge_m{0, 0};  // midpoint of the short edge at the hinge
  double yaw_rad = 0.0;           // direction of the long axis, from the hinge
  double length_m = 0.0;
  double thickness_m = 0.04;

  Eigen::Vector2d axis() const;  // unit vector along yaw_rad
  Eigen::Vector2d center_m() const;
  // Corners counter-clockwise: hinge-right, far-right, far-left, hinge-left.
  std::array<Eigen::Vector2d, 4> Corners() const;
  // Inside or on the boundary.
  bool Contains(const Eigen::Vector2d& p_m) const;
};

// Distance along the ray (origin, unit direction) to the rectangle, 0 if the origin is
// inside, +infinity if missed.
double IntersectPanel(const Panel& panel, const Eigen::Vector2d& origin_m,
                      const Eigen::Vector2d& dir);

}  // namespace navfeat::sim::world

#endif  // NAVFEAT_SIM_WORLD_PANEL_H_
