#include "sim/run/trajectory.h"

#include <cmath>
#include <cstdio>

#include "sim/plan/waypoints.h"

namespace navfeat::sim::run {

common::map::OccupancyGrid GridWithPanels(const world::World& world, bool block_doorways) {
  common::map::OccupancyGrid grid = world.grid();
  const double step = 0.25 * grid.resolution_m();
  std::vector<world::Panel> blocks = world.panels();
  if (block_doorways) {
    for (const common::map::Feature& f : world.labels().features) {
      if (!f.door) continue;
      const Eigen::Vector2d d = f.door->jamb_b_m - f.door->jamb_a_m;
      world::Panel line;
      line.hinge_m = f.door->jamb_a_m;
      line.yaw_rad = std::atan2(d.y(), d.x());
      line.length_m = d.norm();
      line.thickness_m = grid.resolution_m();
      blocks.push_back(line);
    }
  }
  for (const world::Panel& p : blocks) {
    const Eigen::Vector2d axis = p.axis(), across(-axis.y(), axis.x());
    const int n_along = static_cast<int>(std::ceil(p.length_m / step));
    const int n_across = static_cast<int>(std::ceil(p.thickness_m / step));
    for (int i = 0; i <= n_along; ++i) {
      for (int j = 0; j <= n_across; ++j) {
        const Eigen::Vector2d q =
            p.hinge_m + axis * (p.length_m * i / n_along) +
            across * (p.thickness_m * (static_cast<double>(j) / n_across - 0.5));
        const Eigen::Vector2i c = grid.WorldToCell(q);
        if (grid.Contains(c.x(), c.y())) grid.at(c.x(), c.y()) = common::map::kOccupied;
      }
    }
  }
  return grid;
}

plan::PlannedPath PlanTrajectory(const world::World& world, const std::string& trajectory,
                                 const plan::PlanOptions& options, const std::string& source,
                                 bool enter_rooms) {
  const common::map::OccupancyGrid grid = GridWithPanels(world, !enter_rooms);
  const bool every = trajectory == "auto" || trajectory == "every-edge";
  if (every || trajectory == "coverage") {
    const plan::PlannedPath path =
        plan::PlanRoute(grid, every ? plan::RouteKind::kEveryEdgeTwice : plan::RouteKind::kCoverage,
                        options, source);
    // Not an error: the reachable part is still a valid run, but the dataset misses the rest.
    if (path.unrouted_share > 0.0) {
      std::fprintf(stderr,
                   "warning: %s: the route leaves out %.1f %% (%.1f m) of the corridor graph "
                   "in the free space around its start (outside rooms): too narrow even for "
                   "passages of %.3f m clearance\n",
                   source.c_str(), 100.0 * path.unrouted_share,
                   path.unrouted_share * path.region_graph_m, options.passage_radius_m);
    }
    return path;
  }
  return plan::PlanThroughWaypoints(grid, plan::LoadWaypoints(trajectory), options, trajectory);
}

}  // namespace navfeat::sim::run
