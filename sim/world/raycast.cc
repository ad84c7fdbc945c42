#include "sim/world/raycast.h"

#include <cmath>
#include <limits>

#include "sim/common/error.h"

namespace navfeat::sim::world {

Eigen::Vector2d Panel::axis() const { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }
Eigen::Vector2d Panel::center_m() const { return hinge_m + 0.5 * length_m * axis(); }
std::array<Eigen::Vector2d, 4> Panel::Corners() const {
  const Eigen::Vector2d u = axis(), n(-u.y(), u.x());
  const double h = 0.5 * thickness_m;
  return {hinge_m - h * n, hinge_m + length_m * u - h * n, hinge_m + length_m * u + h * n,
          hinge_m + h * n};
}
bool Panel::Contains(const Eigen::Vector2d&) const { throw common::Error("not implemented"); }
double IntersectPanel(const Panel&, const Eigen::Vector2d&, const Eigen::Vector2d&) {
  throw common::Error("not implemented");
}
RayCaster::RayCaster(const map::OccupancyGrid&, UnknownPolicy) {}
double RayCaster::Cast(const Eigen::Vector2d&, double, double) const {
  throw common::Error("not implemented");
}
void RayCaster::CastFan(const Eigen::Vector2d&, double, double, int, double, double*) const {
  throw common::Error("not implemented");
}
double RayCaster::CastGrid(double, double, double, double, double) const {
  throw common::Error("not implemented");
}
double RayCaster::CastGridPlain(double, double, double, double, double) const {
  throw common::Error("not implemented");
}
bool RayCaster::IsHitCell(int, int) const { return false; }
float RayCaster::Clearance(int, int) const { return 0; }

}  // namespace navfeat::sim::world
