// Test helpers (header only, tests only): a hand-made building as an occupancy grid,
// an exact ray caster for it (Amanatides–Woo, hit distance where the ray enters the first
// occupied cell), and scans / noisy odometry along a path. Grid convention: common/map/grid.h.
#ifndef NAVFEAT_SLAM_TESTING_WORLD_H_
#define NAVFEAT_SLAM_TESTING_WORLD_H_

#include <cmath>
#include <limits>
#include <vector>

#include "common/map/grid.h"
#include "common/random.h"
#include "slam/pose2.h"
#include "slam/slam.h"

namespace navfeat::slam::testing {

// Marks the axis-aligned box [x0, x1] x [y0, y1] (metres) occupied.
inline void FillBox(common::map::OccupancyGrid* g, double x0, double y0, double x1, double y1) {
  for (int iy = 0; iy < g->height(); ++iy) {
    for (int ix = 0; ix < g->width(); ++ix) {
      const Eigen::Vector2d c = g->CellCenterWorld(ix, iy);
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1)
        g->at(ix, iy) = common::map::kOccupied;
    }
  }
}

// A 24 x 16 m building: outer walls, an inner 16 x 8 m block, so a 2.5 m wide corridor
// loops around it; niches and pillars near the corners make those places distinctive
// while the long sides stay featureless.
inline common::map::OccupancyGrid LoopBuilding() {
  common::map::MapInfo info;
  info.resolution_m = 0.05;
  common::map::OccupancyGrid g(480, 320, info, common::map::kFree);
  FillBox(&g, 0, 0, 24, 0.2);
  FillBox(&g, 0, 15.8, 24, 16);
  FillBox(&g, 0, 0, 0.2, 16);
  FillBox(&g, 23.8, 0, 24, 16);
  FillBox(&g, 3, 3, 21, 13);  // the inner block
  // Features at the corners: pillars and niches of different sizes.
  FillBox(&g, 1.0, 1.0, 1.3, 1.3);
  FillBox(&g, 22.9, 0.5, 23.3, 0.9);
  FillBox(&g, 23.0, 14.6, 23.4, 15.2);
  FillBox(&g, 0.6, 15.0, 1.4, 15.3);
  FillBox(&g, 5.0, 0.2, 5.4, 0.9);
  FillBox(&g, 1.5, 6.0, 2.0, 6.3);
  return g;
}

// Exact cast in the grid: distance to where the ray enters the first occupied cell.
inline double Cast(const common::map::OccupancyGrid& g, const Eigen::Vector2d& o, double yaw,
                   double max_range_m) {
  const double res = g.resolution_m();
  const Eigen::Vector2d a = g.WorldToGrid(o);
  const Eigen::Vector2d d(std::cos(yaw), std::sin(yaw));
  int ix = static_cast<int>(std::floor(a.x())), iy = static_cast<int>(std::floor(a.y()));
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dtx = d.x() != 0 ? std::abs(1 / d.x()) : inf,
               dty = d.y() != 0 ? std::abs(1 / d.y()) : inf;
  double tx = d.x() != 0 ? (sx > 0 ? ix + 1 - a.x() : a.x() - ix) * dtx : inf;
  double ty = d.y() != 0 ? (sy > 0 ? iy + 1 - a.y() : a.y() - iy) * dty : inf;
  double t = 0;
  while (t * res < max_range_m) {
    if (!g.Contains(ix, iy)) return max_range_m;
    if (g.at(ix, iy) == common::map::kOccupied) return t * res;
    if (tx < ty) {
      t = tx;
      tx += dtx;
      ix += sx;
    } else {
      t = ty;
      ty += dty;
      iy += sy;
    }
  }
  return max_range_m;
}

// A scan of `beams` beams over `fov_rad` centred on the robot's heading.
inline Scan MakeScan(const common::map::OccupancyGrid& g, const Pose2& truth, const Pose2& odometry,
                     double time_s, int beams, double fov_rad, double max_range_m, double noise_m,
                     common::Rng* rng) {
  Scan s;
  s.time_s = time_s;
  s.odometry = odometry;
  for (int i = 0; i < beams; ++i) {
    const double a = -fov_rad / 2 + fov_rad * i / (beams - 1);
    double r = Cast(g, truth.translation(), truth.yaw_rad + a, max_range_m);
    if (r < max_range_m && noise_m > 0) r += rng->Normal(0.0, noise_m);
    s.angles_rad.push_back(a);
    s.ranges_m.push_back(r);
  }
  return s;
}

// The rectangular loop around the inner block through the corridor centres
// (x 1.6..22.4, y 1.6..14.4), counter-clockwise from (4, 1.6), `step_m` apart, turning
// on the spot at the corners in steps of at most 0.2 rad.
inline std::vector<Pose2> LoopPath(double step_m, int laps = 1, double overlap_m = 0.0) {
  const std::vector<Eigen::Vector2d> corners = {{22.4, 1.6}, {22.4, 14.4}, {1.6, 14.4}, {1.6, 1.6}};
  std::vector<Pose2> path;
  Eigen::Vector2d p(4.0, 1.6);
  double yaw = 0.0;
  for (int lap = 0; lap < laps; ++lap) {
    for (size_t c = 0; c < corners.size(); ++c) {
      const Eigen::Vector2d target = corners[c];
      const double len = (target - p).norm();
      const int n = static_cast<int>(std::ceil(len / step_m));
      for (int i = 0; i < n; ++i)
        path.push_back(
            Pose2(p.x() + (target - p).x() * i / n, p.y() + (target - p).y() * i / n, yaw));
      p = target;
      const double next_yaw = yaw + M_PI / 2;
      for (double y = yaw; y < next_yaw; y += 0.2) path.push_back(Pose2(p.x(), p.y(), y));
      yaw = next_yaw;
    }
  }
  // Back to the start so the loop closes where it began, then on along the first side
  // for `overlap_m` (several keyframes pass the first submaps again).
  const Eigen::Vector2d end(4.0 + overlap_m, 1.6);
  const int n = static_cast<int>(std::ceil((end - p).norm() / step_m));
  for (int i = 0; i <= n; ++i) path.push_back(Pose2(p.x() + (end - p).x() * i / n, p.y(), yaw));
  return path;
}

// Odometry that drifts: each true increment scaled by (1 + scale_error) and its heading
// change biased by yaw_bias_rad_per_m per metre, plus Gaussian noise.
inline std::vector<Pose2> DriftingOdometry(const std::vector<Pose2>& truth, double scale_error,
                                           double yaw_bias_rad_per_m, double noise_m,
                                           double noise_rad, common::Rng* rng) {
  std::vector<Pose2> odo = {truth.front()};
  for (size_t i = 1; i < truth.size(); ++i) {
    const Pose2 d = truth[i - 1].Between(truth[i]);
    const double dist = d.translation().norm();
    const Pose2 noisy(d.x_m * (1 + scale_error) + rng->Normal(0, noise_m),
                      d.y_m * (1 + scale_error) + rng->Normal(0, noise_m),
                      d.yaw_rad + yaw_bias_rad_per_m * dist + rng->Normal(0, noise_rad));
    odo.push_back(odo.back() * noisy);
  }
  return odo;
}

}  // namespace navfeat::slam::testing

#endif  // NAVFEAT_SLAM_TESTING_WORLD_H_
