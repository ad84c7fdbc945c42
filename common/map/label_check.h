// Consistency checks of a label file against its map (`navfeat labels check`), and the
// per-class / per-split counts of `navfeat labels stats`.
//
// Positions are world metres in the map frame (grid.h). A failure is one line naming the
// feature id (or the region index) and what is wrong; an empty list means all is well.
#ifndef NAVFEAT_COMMON_MAP_LABEL_CHECK_H_
#define NAVFEAT_COMMON_MAP_LABEL_CHECK_H_

#include <array>
#include <string>
#include <vector>

#include "common/map/grid.h"
#include "common/map/labels.h"

namespace navfeat::common::map {

struct CheckOptions {
  double min_door_width_m = 0.6;       // narrower is not a doorway a person walks through
  double max_door_width_m = 2.0;       // wider is a double door at most; beyond, an opening
  double jamb_wall_radius_m = 0.2;     // a jamb has a wall (occupied) cell this near
  double position_tolerance_m = 0.05;  // door position vs the jambs' midpoint
};

// All failures, in feature order, then regions.
std::vector<std::string> CheckLabels(const OccupancyGrid& grid, const MapLabels& labels,
                                     const CheckOptions& options = {});

// Distance from `p` to the nearest occupied cell (to its square: a jamb lies on a wall's
// face) within `radius_m`; +inf if none. The jamb rule above.
double NearestOccupiedM(const OccupancyGrid& g, const Eigen::Vector2d& p, double radius_m);

// True when the closed segments ab and cd share a point.
bool SegmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d);
// A polygon is simple when no two non-adjacent edges meet (and adjacent ones only at
// their shared vertex).
bool IsSimplePolygon(const std::vector<Eigen::Vector2d>& polygon);

// Label counts: [split][class]; split index 0..2 = train/val/test, 3 = none.
inline constexpr int kNoSplit = 3;
using LabelCounts = std::array<std::array<int, kNumClasses>, 4>;
LabelCounts CountLabels(const MapLabels& labels);

}  // namespace navfeat::common::map

#endif  // NAVFEAT_COMMON_MAP_LABEL_CHECK_H_
