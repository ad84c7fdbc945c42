// How much of a map's labelled features a run came near: a label counts as seen when
// its position lies within `radius_m` of the driven (true) trajectory, taken as the
// polyline through the frames' true positions (point-to-segment distance). Counted in
// total and per split (common::map::MapLabels::SplitAt of the label's position), so a dataset
// can check that every split gets frames. Positions: world metres, map frame
// (common/map/grid.h).
#ifndef NAVFEAT_SIM_RUN_COVERAGE_H_
#define NAVFEAT_SIM_RUN_COVERAGE_H_

#include <Eigen/Core>
#include <array>
#include <vector>

#include "common/map/labels.h"

namespace navfeat::sim::run {

struct LabelCoverage {
  double radius_m = 4.0;
  int labels = 0;
  int seen = 0;
  // Indexed by common::map::Split (train, val, test); labels outside every split region count
  // only in the totals above.
  std::array<int, 3> split_labels{0, 0, 0};
  std::array<int, 3> split_seen{0, 0, 0};
};

// Labels of `labels` within `radius_m` of the polyline `trajectory_m` (one point: a
// disc around it; none: nothing seen).
LabelCoverage LabelsNearTrajectory(const common::map::MapLabels& labels,
                                   const std::vector<Eigen::Vector2d>& trajectory_m,
                                   double radius_m = 4.0);

// Distance from p to the segment [a, b].
double DistanceToSegmentM(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                          const Eigen::Vector2d& b);

}  // namespace navfeat::sim::run

#endif  // NAVFEAT_SIM_RUN_COVERAGE_H_
