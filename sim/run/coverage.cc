#include "sim/run/coverage.h"

#include <algorithm>

namespace navfeat::sim::run {

double DistanceToSegmentM(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                          const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(d) / len2, 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

LabelCoverage LabelsNearTrajectory(const common::map::MapLabels& labels,
                                   const std::vector<Eigen::Vector2d>& trajectory_m,
                                   double radius_m) {
  LabelCoverage c;
  c.radius_m = radius_m;
  const std::vector<Eigen::Vector2d>& path = trajectory_m;
  for (const common::map::Feature& f : labels.features) {
    bool seen = false;
    if (path.size() == 1) seen = (f.position_m - path[0]).norm() <= radius_m;
    for (size_t i = 1; i < path.size() && !seen; ++i) {
      seen = DistanceToSegmentM(f.position_m, path[i - 1], path[i]) <= radius_m;
    }
    ++c.labels;
    c.seen += seen;
    if (const auto split = labels.SplitAt(f.position_m)) {
      const int k = static_cast<int>(*split);
      ++c.split_labels[k];
      c.split_seen[k] += seen;
    }
  }
  return c;
}

}  // namespace navfeat::sim::run
