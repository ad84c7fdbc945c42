// Trajectories for recorded runs: the automatic routes over the corridor graph
// (route.h) and paths through hand-given waypoints (waypoints.h, joined by A* with a
// wall-distance penalty, astar.h), all checked against the free space of a robot with
// the given footprint radius (free_space.h).
//
// Paths are dense polylines in world metres in the map frame (common/map/grid.h).
#ifndef NAVFEAT_SIM_PLAN_PLANNER_H_
#define NAVFEAT_SIM_PLAN_PLANNER_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/map/grid.h"
#include "sim/plan/waypoints.h"

namespace navfeat::sim::plan {

struct PlanOptions {
  double footprint_radius_m = 0.45;  // clearance the robot's centre keeps from walls
  double min_spur_m = 0.5;           // see GraphOptions
  double wall_penalty = 4.0;         // see AStarOptions
  double comfort_clearance_m = 1.0;
  // Automatic routes: out-and-back stubs and loops shorter than this are cut out (the
  // skeleton's leftovers around clutter; no corridor is that short).
  double max_excursion_m = 2.0;
  // Automatic routes: parts of the corridor graph split by passages narrower than twice
  // footprint_radius_m are joined through the free space of this smaller radius
  // (bridges.h); 0 or >= footprint_radius_m: no joining. Default: the Husky's half-width
  // 0.335 m + 0.1 m, so the box drives such a passage lengthwise but cannot turn in it.
  double passage_radius_m = 0.435;
  // Parts of the graph shorter than this (total edge length) are not bridged to (see
  // BridgeComponents).
  double min_bridged_part_m = 4.0;
};

enum class RouteKind { kEveryEdgeTwice, kCoverage };

struct PlannedPath {
  std::vector<Eigen::Vector2d> points_m;  // start first; consecutive points distinct
  double start_yaw_rad = 0.0;
  double length_m = 0.0;
  // Automatic routes: the graph and how much of it the route drives.
  int graph_nodes = 0;
  int graph_edges = 0;
  int route_edges = 0;       // edges in the route's component
  int route_steps = 0;       // edge traversals
  int graph_components = 0;  // before joining
  int bridges = 0;           // narrow-passage edges added (bridges.h)
  double min_bridge_clearance_m = 0.0;
  // Share of the graph's edge length the route leaves out, counted only in the grid's
  // free-space part (4-connected free cells) that holds the start: corridors there the
  // robot cannot reach even through narrow passages. The graphs of other parts (rooms
  // behind the blocked doorways, areas cut off by closed doors) do not count.
  double unrouted_share = 0.0;
  double region_graph_m = 0.0;  // graph length in that part (the share's denominator)
};

// A route over the corridor graph of `grid` (its components joined through narrow
// passages, see PlanOptions::passage_radius_m), from DefaultStartNode(). Throws
// common::Error (naming `source`) for a map without free space or corridors.
PlannedPath PlanRoute(const common::map::OccupancyGrid& grid, RouteKind kind,
                      const PlanOptions& options, const std::string& source);

// A* paths between consecutive waypoints. Throws common::FileError naming `source` and
// the waypoint (index and coordinates) that lies outside the map, in a wall or unknown
// space, too close to a wall for the footprint, or cannot be reached from the previous one.
PlannedPath PlanThroughWaypoints(const common::map::OccupancyGrid& grid, const Waypoints& waypoints,
                                 const PlanOptions& options, const std::string& source);

// Drops every stretch of the polyline that leaves a point and comes back within
// `close_m` of it after at most `max_loop_m` of path (a spur or a small loop).
std::vector<Eigen::Vector2d> RemoveShortExcursions(const std::vector<Eigen::Vector2d>& points,
                                                   double max_loop_m, double close_m = 0.15);

// Points every `step_m` along the polyline (its first and last points kept).
std::vector<Eigen::Vector2d> Resample(const std::vector<Eigen::Vector2d>& points, double step_m);

// A waypoint file that reproduces `path` (points every `spacing_m`).
Waypoints ToWaypoints(const PlannedPath& path, double spacing_m);

}  // namespace navfeat::sim::plan

#endif  // NAVFEAT_SIM_PLAN_PLANNER_H_
