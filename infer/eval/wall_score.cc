#include "infer/eval/wall_score.h"

#include <cmath>
#include <limits>

#include "infer/eval/report.h"

namespace navfeat::infer::eval {
namespace {

// Farther than margin_m from every label (strictly: a point at the margin is near).
bool AwayFromLabels(const Eigen::Vector2d& p_m, const common::map::MapLabels& labels,
                    double margin_m) {
  const double margin2 = margin_m * margin_m;
  for (const common::map::Feature& f : labels.features) {
    if ((f.position_m - p_m).squaredNorm() <= margin2) return false;
  }
  return true;
}

}  // namespace

double PlainWallCount::per_20m() const {
  return plain_wall_m > 0 ? 20.0 * static_cast<double>(closed_rooms) / plain_wall_m
                          : std::numeric_limits<double>::quiet_NaN();
}

std::string PlainWallLine(const PlainWallCount& c) {
  return "closed rooms on plain walls: " + std::to_string(c.closed_rooms) + " over " +
         FormatMetric(c.plain_wall_m, 1) + " m seen (" + FormatMetric(c.per_20m(), 2) +
         " per 20 m)";
}

double PlainWallM(const std::vector<WallSample>& seen_wall, const common::map::MapLabels& labels,
                  const MapScoreOptions& options) {
  double m = 0.0;
  for (const WallSample& w : seen_wall) {
    if (options.split && labels.SplitAt(w.position_m) != options.split) continue;
    if (AwayFromLabels(w.position_m, labels, options.plain_wall_margin_m)) m += w.length_m;
  }
  return m;
}

PlainWallCount ScorePlainWalls(const std::vector<WallSample>& seen_wall, const MapScore& score,
                               const common::map::MapLabels& labels,
                               const MapScoreOptions& options) {
  PlainWallCount c;
  c.plain_wall_m = PlainWallM(seen_wall, labels, options);
  // score.features are those of the split's region already.
  for (size_t d = 0; d < score.features.size(); ++d) {
    const ScoredPoint& f = score.features[d];
    if (f.cls != FeatureClass::kClosedRoom || score.matching.label_of_detection[d] >= 0) continue;
    if (AwayFromLabels(f.position_m, labels, options.plain_wall_margin_m)) ++c.closed_rooms;
  }
  return c;
}

}  // namespace navfeat::infer::eval
