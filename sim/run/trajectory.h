// Choosing a run's trajectory: the planner (sim/plan) on the world's grid with this
// run's door panels drawn in, so routes go around open doors and stop at closed ones.
//   "auto" / "every-edge": every corridor twice (the paper's dataset recording),
//   "coverage": the whole map with few repeats (the tracking experiment),
//   anything else: a waypoint file (docs/sim.md).
// Positions in world metres, map frame (common/map/grid.h).
#ifndef NAVFEAT_SIM_RUN_TRAJECTORY_H_
#define NAVFEAT_SIM_RUN_TRAJECTORY_H_

#include <string>

#include "common/map/grid.h"
#include "sim/plan/planner.h"
#include "sim/world/world.h"

namespace navfeat::sim::run {

// world.grid() with every cell a panel passes through (sampled along and across it at
// a quarter cell) set occupied; with `block_doorways` also every labelled doorway (the
// jamb-to-jamb segment), so routes keep to the corridors as the paper's recordings did.
common::map::OccupancyGrid GridWithPanels(const world::World& world, bool block_doorways = false);

// `source` names the map in errors. Throws common::Error (FileError for waypoint files).
// Rooms behind labelled doorways are entered only with `enter_rooms`. Automatic routes
// join the graph's parts through narrow passages (plan::PlanOptions::passage_radius_m)
// and print a warning to stderr naming the share of the graph left out in the free
// space around the start (plan::PlannedPath::unrouted_share; rooms do not count).
plan::PlannedPath PlanTrajectory(const world::World& world, const std::string& trajectory,
                                 const plan::PlanOptions& options, const std::string& source,
                                 bool enter_rooms = false);

}  // namespace navfeat::sim::run

#endif  // NAVFEAT_SIM_RUN_TRAJECTORY_H_
