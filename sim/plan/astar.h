// A* shortest paths on a traversability mask: 8-connected, no corner cutting (a
// diagonal step needs both of its orthogonal neighbours traversable), step costs 1 and
// sqrt(2) cells, optionally raised near walls so paths keep to the middle of corridors;
// octile-distance heuristic (admissible, so the path is optimal for the cost used).
//
// Cells are grid cells (common/map/grid.h: (ix, iy), rows from the bottom).
#ifndef NAVFEAT_SIM_PLAN_ASTAR_H_
#define NAVFEAT_SIM_PLAN_ASTAR_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sim/plan/free_space.h"

namespace navfeat::sim::plan {

struct AStarOptions {
  // Extra cost per cell of path at zero clearance, falling linearly to 0 at
  // `comfort_clearance_m`; 0 gives plain shortest paths. Needs `clearance_m`.
  double wall_penalty = 0.0;
  double comfort_clearance_m = 1.0;
  const std::vector<float>* clearance_m = nullptr;  // per cell, see ClearanceM()
};

struct CellPath {
  std::vector<Eigen::Vector2i> cells;  // start to goal, both included
  double cost = 0.0;                   // in cells (1 per straight step, sqrt 2 per diagonal)
};

// The cheapest path from `start` to `goal`, or nullopt if the goal cannot be reached
// (or either end is not traversable).
std::optional<CellPath> AStar(const CellMask& traversable, const Eigen::Vector2i& start,
                              const Eigen::Vector2i& goal, const AStarOptions& options = {});

}  // namespace navfeat::sim::plan

#endif  // NAVFEAT_SIM_PLAN_ASTAR_H_
