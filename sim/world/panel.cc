#include "sim/world/panel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace navfeat::sim::world {

Eigen::Vector2d Panel::axis() const { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }
Eigen::Vector2d Panel::center_m() const { return hinge_m + 0.5 * length_m * axis(); }
std::array<Eigen::Vector2d, 4> Panel::Corners() const {
  const Eigen::Vector2d u = axis(), n(-u.y(), u.x());
  const double h = 0.5 * thickness_m;
  return {hinge_m - h * n, hinge_m + length_m * u - h * n, hinge_m + length_m * u + h * n,
          hinge_m + h * n};
}

bool Panel::Contains(const Eigen::Vector2d& p_m) const {
  const Eigen::Vector2d u = axis(), d = p_m - hinge_m;
  const double a = u.dot(d), b = u.x() * d.y() - u.y() * d.x();
  return a >= 0 && a <= length_m && std::abs(b) <= 0.5 * thickness_m;
}

double IntersectPanel(const Panel& panel, const Eigen::Vector2d& origin_m,
                      const Eigen::Vector2d& dir) {
  // Slab test in the panel's frame (a along the axis, b across it).
  const Eigen::Vector2d u = panel.axis(), d = origin_m - panel.hinge_m;
  const double oa = u.dot(d), ob = u.x() * d.y() - u.y() * d.x();
  const double da = u.dot(dir), db = u.x() * dir.y() - u.y() * dir.x();
  const double h = 0.5 * panel.thickness_m;
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  auto slab = [&](double o, double dv, double lo, double hi) {
    if (dv == 0.0) {
      if (o < lo || o > hi) t1 = -1.0;  // parallel and outside: no hit
      return;
    }
    double ta = (lo - o) / dv, tb = (hi - o) / dv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  };
  slab(oa, da, 0.0, panel.length_m);
  slab(ob, db, -h, h);
  return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
}

}  // namespace navfeat::sim::world
