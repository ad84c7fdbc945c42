#include "slam/scan_matcher.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace navfeat::slam {

namespace {

struct Candidate {
  double score;
  double dx_cells, dy_cells, dyaw_rad;
};

// Sum of pooled values of points rotated by `yaw` (already in grid units, about the
// robot position `base` in grid units) shifted by (dx, dy) cells.
double SumPooled(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& rotated,
                 const Eigen::Vector2d& base, int level) {
  double sum = 0.0;
  for (const Eigen::Vector2d& p : rotated) {
    const Eigen::Vector2d g = base + p;
    sum += grid.PooledAt(level, static_cast<int>(std::floor(g.x())),
                         static_cast<int>(std::floor(g.y())));
  }
  return sum;
}

void Rotate(const std::vector<Eigen::Vector2d>& points, double yaw, double inv_res,
            std::vector<Eigen::Vector2d>* out) {
  const double c = std::cos(yaw) * inv_res, s = std::sin(yaw) * inv_res;
  out->resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    (*out)[i] = {c * points[i].x() - s * points[i].y(), s * points[i].x() + c * points[i].y()};
  }
}

void KeepBest(std::vector<Candidate>* c, int k) {
  std::sort(c->begin(), c->end(),
            [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  if (static_cast<int>(c->size()) > k) c->resize(k);
}

// LM on sum (1 - M(T p))^2; returns the pose and the J^T J of the final linearisation.
Pose2 Refine(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
             const Pose2& start, const Pose2& seed, const MatchOptions& options,
             Eigen::Matrix3d* hessian) {
  const int iterations = options.lm_iterations;
  const double n = static_cast<double>(points.size());
  const Eigen::Vector3d prior(n * options.prior_xy_per_m2, n * options.prior_xy_per_m2,
                              n * options.prior_yaw_per_rad2);
  const double res = grid.resolution_m(), inv_res = 1.0 / res;
  const Eigen::Vector2d origin = grid.origin_m();
  auto linearise = [&](const Pose2& pose, Eigen::Matrix3d* h, Eigen::Vector3d* b) {
    const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
    double cost = 0.0;
    h->setZero();
    b->setZero();
    for (const Eigen::Vector2d& p : points) {
      const Eigen::Vector2d w(pose.x_m + c * p.x() - s * p.y(), pose.y_m + s * p.x() + c * p.y());
      Eigen::Vector2f grad;
      const double m = grid.FieldAt((w - origin) * inv_res, &grad);
      const double r = 1.0 - m;
      cost += r * r;
      // dM/d(x, y) per metre, and dM/dyaw through d(R p)/dyaw = (-s px - c py, c px - s py).
      const double gx = grad[0] * inv_res, gy = grad[1] * inv_res;
      const Eigen::Vector3d j(gx, gy, gx * (-s * p.x() - c * p.y()) + gy * (c * p.x() - s * p.y()));
      *h += j * j.transpose();
      *b += j * r;
    }
    // The prior pulls towards the seed (its residual is seed - pose).
    const Eigen::Vector3d d(seed.x_m - pose.x_m, seed.y_m - pose.y_m,
                            NormalizeAngle(seed.yaw_rad - pose.yaw_rad));
    for (int i = 0; i < 3; ++i) {
      (*h)(i, i) += prior[i];
      (*b)[i] += prior[i] * d[i];
      cost += prior[i] * d[i] * d[i];
    }
    return cost;
  };
  Pose2 pose = start;
  Eigen::Matrix3d h;
  Eigen::Vector3d b;
  double cost = linearise(pose, &h, &b);
  double lambda = 1e-3;
  for (int it = 0; it < iterations; ++it) {
    Eigen::Matrix3d a = h;
    for (int i = 0; i < 3; ++i) a(i, i) += lambda * h(i, i) + 1e-9;
    const Eigen::Vector3d step = a.fullPivLu().solve(b);
    if (!step.allFinite()) break;
    const Pose2 trial(pose.x_m + step.x(), pose.y_m + step.y(), pose.yaw_rad + step.z());
    Eigen::Matrix3d h2;
    Eigen::Vector3d b2;
    const double cost2 = linearise(trial, &h2, &b2);
    if (cost2 < cost) {
      pose = trial;
      cost = cost2;
      h = h2;
      b = b2;
      lambda = std::max(1e-6, lambda * 0.3);
      if (step.head<2>().norm() < 1e-4 && std::abs(step.z()) < 1e-5) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e4) break;
    }
  }
  *hessian = h;
  return pose;
}

}  // namespace

Eigen::Matrix2d NormalHessian(const std::vector<Eigen::Vector2d>& points) {
  // Normals from points at least 0.15 m apart along the scan: from adjacent beams
  // (a centimetre apart near the robot) the range noise would randomise them.
  std::vector<Eigen::Vector2d> spaced;
  for (const Eigen::Vector2d& p : points) {
    if (spaced.empty() || (p - spaced.back()).norm() >= 0.15) spaced.push_back(p);
  }
  Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
  for (size_t i = 1; i + 1 < spaced.size(); ++i) {
    const Eigen::Vector2d t = spaced[i + 1] - spaced[i - 1];
    const double len = t.norm();
    // Neighbours on the same surface only: close compared with the range.
    const double gap = std::max(0.5, 0.1 * spaced[i].norm());
    if (len <= 1e-9 || (spaced[i + 1] - spaced[i]).norm() > gap ||
        (spaced[i] - spaced[i - 1]).norm() > gap) {
      continue;
    }
    const Eigen::Vector2d n(-t.y() / len, t.x() / len);
    h += n * n.transpose();
  }
  return h;
}

double ScorePose(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                 const Pose2& pose, int level) {
  if (points.empty()) return 0.0;
  const double inv_res = 1.0 / grid.resolution_m();
  double sum = 0.0;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d g = (pose.Apply(p) - grid.origin_m()) * inv_res;
    if (level == 0) {
      sum += grid.FieldAt(g, nullptr);
    } else {
      sum += grid.PooledAt(level, static_cast<int>(std::floor(g.x())),
                           static_cast<int>(std::floor(g.y())));
    }
  }
  return sum / points.size();
}

MatchResult MatchScan(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                      const Pose2& seed, const MatchOptions& options) {
  MatchResult result;
  result.pose = seed;
  if (points.empty() || grid.empty() || grid.pyramid_levels() == 0) return result;
  const double res = grid.resolution_m(), inv_res = 1.0 / res;
  const int top = std::clamp(options.start_level, 0, grid.pyramid_levels() - 1);
  const Eigen::Vector2d base = (seed.translation() - grid.origin_m()) * inv_res;
  std::vector<Eigen::Vector2d> subset;
  const int stride = std::max(1, options.search_stride);
  for (size_t i = 0; i < points.size(); i += stride) subset.push_back(points[i]);
  const double n = static_cast<double>(subset.size());
  std::vector<Eigen::Vector2d> rotated;
  const double wx = options.prior_weight * n / std::pow(options.window_xy_m * inv_res, 2);
  const double wa = options.prior_weight * n / std::pow(std::max(options.window_yaw_rad, 1e-6), 2);
  auto prior = [&](const Eigen::Vector2d& off_cells, double dyaw) {
    return wx * off_cells.squaredNorm() + wa * dyaw * dyaw;
  };

  // Exhaustive search on the coarsest level.
  std::vector<Candidate> cands;
  {
    const double step_cells = 1 << top;
    const double astep = std::min(std::max(options.window_yaw_rad, 1e-6),
                                  step_cells * res / options.angle_step_range_m);
    const int nxy = static_cast<int>(std::ceil(options.window_xy_m * inv_res / step_cells));
    const int nang = static_cast<int>(std::ceil(options.window_yaw_rad / astep - 1e-9));
    for (int a = -nang; a <= nang; ++a) {
      Rotate(subset, seed.yaw_rad + a * astep, inv_res, &rotated);
      for (int iy = -nxy; iy <= nxy; ++iy) {
        for (int ix = -nxy; ix <= nxy; ++ix) {
          const Eigen::Vector2d off(ix * step_cells, iy * step_cells);
          cands.push_back({SumPooled(grid, rotated, base + off, top) - prior(off, a * astep),
                           off.x(), off.y(), a * astep});
        }
      }
    }
    KeepBest(&cands, options.candidates);
  }
  // Refine level by level around the best candidates.
  for (int level = top - 1; level >= 0; --level) {
    const double step_cells = 1 << level;
    const double astep = step_cells * res / options.angle_step_range_m;
    std::vector<Candidate> next;
    for (const Candidate& c : cands) {
      for (int a = -1; a <= 1; ++a) {
        Rotate(subset, seed.yaw_rad + c.dyaw_rad + a * astep, inv_res, &rotated);
        for (int iy = -1; iy <= 1; ++iy) {
          for (int ix = -1; ix <= 1; ++ix) {
            const Eigen::Vector2d off(c.dx_cells + ix * step_cells, c.dy_cells + iy * step_cells);
            const double yaw = c.dyaw_rad + a * astep;
            next.push_back({SumPooled(grid, rotated, base + off, level) - prior(off, yaw), off.x(),
                            off.y(), yaw});
          }
        }
      }
    }
    KeepBest(&next, level == 0 ? 1 : options.candidates);
    cands.swap(next);
  }
  const Candidate& best = cands.front();
  // The pooled lookups are cell-quantised: the best cell-aligned shift is kept as a
  // sub-cell-accurate start for LM (cell centres differ from the seed by whole cells).
  Pose2 pose(seed.x_m + best.dx_cells * res, seed.y_m + best.dy_cells * res,
             seed.yaw_rad + best.dyaw_rad);
  result.search_score = best.score / n;
  if (options.refine) {
    MatchOptions free = options;
    free.prior_xy_per_m2 = free.prior_yaw_per_rad2 = 0.0;
    const Pose2 unconstrained = Refine(grid, points, pose, seed, free, &result.hessian);
    pose = unconstrained;
    if (options.prior_xy_per_m2 > 0 || options.prior_yaw_per_rad2 > 0) {
      // The prior is trusted only where the scan hardly cares (a flat score along a
      // corridor): odometry that slipped (a fast turn) must not hold the scan off the
      // map, so the constrained pose is kept only if it scores nearly as well.
      Eigen::Matrix3d h;
      const Pose2 constrained = Refine(grid, points, unconstrained, seed, options, &h);
      if (ScorePose(grid, points, constrained, 0) >=
          ScorePose(grid, points, unconstrained, 0) - options.prior_max_score_loss) {
        pose = constrained;
        result.hessian = h;
        result.prior_used = true;
      }
    }
    // Degeneracy from the point-to-line Hessian sum n n^T of the scan's own surface
    // normals (rotated into the grid frame): the curvature the matching cost has on a
    // dense map. The field's J^T J is not used for this: far along a corridor wall the
    // sparse hits make bumps whose gradients look like (spurious) constraints.
    const Eigen::Matrix2d hg = Eigen::Rotation2Dd(pose.yaw_rad).toRotationMatrix() *
                               NormalHessian(points) *
                               Eigen::Rotation2Dd(pose.yaw_rad).toRotationMatrix().transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(hg);
    const Eigen::Vector2d ev = eig.eigenvalues();  // ascending
    result.normal_ratio = ev[1] > 0 ? ev[0] / ev[1] : 0.0;
    if (ev[1] <= 0 || ev[0] < options.degenerate_ratio * ev[1]) {
      const Eigen::Vector2d w = eig.eigenvectors().col(0);
      Eigen::Vector2d t = pose.translation();
      t -= w * w.dot(t - seed.translation());
      if (ev[1] <= 0) t = seed.translation();
      pose = Pose2(t.x(), t.y(), pose.yaw_rad);
      result.degenerate = true;
      result.weak_direction = w;
    }
  }
  result.pose = pose;
  result.score = ScorePose(grid, points, pose, 0);
  result.ok = result.score >= options.min_score;
  return result;
}

}  // namespace navfeat::slam
