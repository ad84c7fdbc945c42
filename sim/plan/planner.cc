#include "sim/plan/planner.h"

#include <cmath>
#include <sstream>

#include "common/error.h"
#include "sim/plan/astar.h"
#include "sim/plan/bridges.h"
#include "sim/plan/corridor_graph.h"
#include "sim/plan/free_space.h"
#include "sim/plan/route.h"

namespace navfeat::sim::plan {
namespace {

void Finish(PlannedPath* path, std::optional<double> yaw) {
  std::vector<Eigen::Vector2d> clean;
  for (const Eigen::Vector2d& p : path->points_m) {
    if (clean.empty() || (p - clean.back()).norm() > 1e-9) clean.push_back(p);
  }
  path->points_m = clean;
  path->length_m = 0.0;
  for (size_t i = 1; i < clean.size(); ++i) path->length_m += (clean[i] - clean[i - 1]).norm();
  path->start_yaw_rad = 0.0;
  if (yaw) {
    path->start_yaw_rad = *yaw;
  } else if (clean.size() >= 2) {
    const Eigen::Vector2d d = clean[1] - clean[0];
    path->start_yaw_rad = std::atan2(d.y(), d.x());
  }
}

// The 4-connected part of the grid's free cells that holds `seed` (4-connected, so a
// doorway blocked by a one-cell line does not leak diagonally).
CellMask FreeRegion(const common::map::OccupancyGrid& grid, const Eigen::Vector2i& seed) {
  CellMask region(grid.width(), grid.height());
  if (!grid.Contains(seed.x(), seed.y()) || !grid.IsFree(seed.x(), seed.y())) return region;
  std::vector<Eigen::Vector2i> stack{seed};
  region.set(seed.x(), seed.y(), true);
  static const int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};
  while (!stack.empty()) {
    const Eigen::Vector2i c = stack.back();
    stack.pop_back();
    for (int k = 0; k < 4; ++k) {
      const int x = c.x() + kDx[k], y = c.y() + kDy[k];
      if (!grid.Contains(x, y) || region.at(x, y) || !grid.IsFree(x, y)) continue;
      region.set(x, y, true);
      stack.emplace_back(x, y);
    }
  }
  return region;
}

std::string Describe(size_t i, const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "waypoints[" << i << "] (" << p.x() << ", " << p.y() << ")";
  return s.str();
}

}  // namespace

PlannedPath PlanRoute(const common::map::OccupancyGrid& grid, RouteKind kind,
                      const PlanOptions& options, const std::string& source) {
  CorridorGraph graph;
  try {
    graph = BuildCorridorGraph(grid, {options.footprint_radius_m, options.min_spur_m});
    if (graph.edges.empty()) throw common::Error("the free space has no corridor to drive along");
  } catch (const common::Error& e) {
    throw common::FileError(source, "", e.what());
  }
  PlannedPath path;
  if (options.passage_radius_m > 0.0 && options.passage_radius_m < options.footprint_radius_m) {
    AStarOptions cost;
    cost.wall_penalty = options.wall_penalty;
    cost.comfort_clearance_m = options.comfort_clearance_m;
    const BridgeReport bridged = BridgeComponents(grid, ClearanceM(grid), options.passage_radius_m,
                                                  cost, &graph, options.min_bridged_part_m);
    path.bridges = bridged.bridges;
    path.min_bridge_clearance_m = bridged.min_bridge_clearance_m;
  }
  ComponentIds(graph, &path.graph_components);
  path.graph_components += path.bridges;  // count before joining
  const int start = DefaultStartNode(graph);
  const Route route = kind == RouteKind::kEveryEdgeTwice ? EveryEdgeTwiceRoute(graph, start)
                                                         : CoverageRoute(graph, start);
  path.points_m = RemoveShortExcursions(route.path_m, options.max_excursion_m);
  path.graph_nodes = static_cast<int>(graph.nodes.size());
  path.graph_edges = static_cast<int>(graph.edges.size());
  const std::vector<int> counts = EdgeTraversalCounts(graph, route);
  // What the route should have reached: the graph within the start's part of the free
  // space. Other parts (rooms behind blocked doorways, closed-off areas) are no loss.
  const CellMask region = FreeRegion(grid, graph.nodes[start].cell);
  double routed_m = 0.0, region_m = 0.0;
  for (size_t e = 0; e < counts.size(); ++e) {
    path.route_edges += counts[e] > 0;
    const GraphEdge& edge = graph.edges[e];
    const Eigen::Vector2i mid = grid.WorldToCell(edge.points[edge.points.size() / 2]);
    if (counts[e] == 0 && !region.at(mid.x(), mid.y())) continue;
    region_m += edge.length_m;
    if (counts[e] > 0) routed_m += edge.length_m;
  }
  path.region_graph_m = region_m;
  path.unrouted_share = region_m > 0.0 ? 1.0 - routed_m / region_m : 0.0;
  if (path.unrouted_share < 1e-9) path.unrouted_share = 0.0;
  path.route_steps = static_cast<int>(route.edges.size());
  Finish(&path, std::nullopt);
  return path;
}

PlannedPath PlanThroughWaypoints(const common::map::OccupancyGrid& grid, const Waypoints& waypoints,
                                 const PlanOptions& options, const std::string& source) {
  if (waypoints.points_m.empty()) throw common::FileError(source, "waypoints", "no waypoint");
  const std::vector<float> clearance = ClearanceM(grid);
  CellMask free;
  try {
    free = Traversable(grid, clearance, options.footprint_radius_m);
  } catch (const common::Error& e) {
    throw common::FileError(source, "", e.what());
  }
  std::vector<Eigen::Vector2i> cells;
  for (size_t i = 0; i < waypoints.points_m.size(); ++i) {
    const Eigen::Vector2d& p = waypoints.points_m[i];
    const Eigen::Vector2i c = grid.WorldToCell(p);
    std::ostringstream what;
    if (!grid.Contains(c.x(), c.y())) {
      what << "outside the map (cell (" << c.x() << ", " << c.y() << ") of a " << grid.width()
           << " x " << grid.height() << " grid)";
    } else if (grid.IsOccupied(c.x(), c.y())) {
      what << "inside a wall (cell (" << c.x() << ", " << c.y() << ") is occupied)";
    } else if (!grid.IsFree(c.x(), c.y())) {
      what << "in unknown space (cell (" << c.x() << ", " << c.y() << ") is not free)";
    } else if (!free.at(c.x(), c.y())) {
      what << "too close to a wall: "
           << clearance[static_cast<size_t>(c.y()) * grid.width() + c.x()]
           << " m of clearance, the footprint needs " << options.footprint_radius_m << " m";
    }
    if (!what.str().empty()) throw common::FileError(source, Describe(i, p), what.str());
    cells.push_back(c);
  }
  AStarOptions astar;
  astar.wall_penalty = options.wall_penalty;
  astar.comfort_clearance_m = options.comfort_clearance_m;
  astar.clearance_m = &clearance;
  PlannedPath path;
  path.points_m.push_back(waypoints.points_m[0]);
  for (size_t i = 1; i < cells.size(); ++i) {
    const auto found = AStar(free, cells[i - 1], cells[i], astar);
    if (!found) {
      std::ostringstream what;
      what << "unreachable from " << Describe(i - 1, waypoints.points_m[i - 1])
           << ": no collision-free path for a footprint radius of " << options.footprint_radius_m
           << " m";
      throw common::FileError(source, Describe(i, waypoints.points_m[i]), what.str());
    }
    // Interior cells as centres; the waypoints themselves exactly.
    for (size_t k = 1; k + 1 < found->cells.size(); ++k) {
      path.points_m.push_back(grid.CellCenterWorld(found->cells[k].x(), found->cells[k].y()));
    }
    path.points_m.push_back(waypoints.points_m[i]);
  }
  Finish(&path, waypoints.start_yaw_rad);
  return path;
}

std::vector<Eigen::Vector2d> RemoveShortExcursions(const std::vector<Eigen::Vector2d>& p,
                                                   double max_loop_m, double close_m) {
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i < p.size();) {
    out.push_back(p[i]);
    // The farthest return to p[i] within max_loop_m of path that made a real detour.
    size_t skip_to = i + 1;
    double arc = 0.0;
    for (size_t j = i + 1; j < p.size(); ++j) {
      arc += (p[j] - p[j - 1]).norm();
      if (arc > max_loop_m) break;
      if (arc > 2.0 * close_m && (p[j] - p[i]).norm() < close_m) skip_to = j + 1;
    }
    if (skip_to > i + 1 && skip_to - 1 < p.size()) {
      // Resume from the returning point itself when it is not p[i]'s twin.
      i = (p[skip_to - 1] - p[i]).norm() < 1e-12 ? skip_to : skip_to - 1;
    } else {
      i = skip_to;
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> Resample(const std::vector<Eigen::Vector2d>& points, double step_m) {
  if (points.size() < 2 || step_m <= 0.0) return points;
  std::vector<Eigen::Vector2d> out{points.front()};
  double carried = 0.0;  // distance along the path since the last output point
  for (size_t i = 1; i < points.size(); ++i) {
    const Eigen::Vector2d a = points[i - 1], d = points[i] - a;
    const double len = d.norm();
    double s = step_m - carried;
    while (s <= len) {
      out.push_back(a + d * (s / len));
      s += step_m;
    }
    carried = len - (s - step_m);
  }
  if ((out.back() - points.back()).norm() > 1e-9) {
    if ((out.back() - points.back()).norm() < 0.5 * step_m && out.size() > 1) out.pop_back();
    out.push_back(points.back());
  }
  return out;
}

Waypoints ToWaypoints(const PlannedPath& path, double spacing_m) {
  Waypoints w;
  w.points_m = Resample(path.points_m, spacing_m);
  w.start_yaw_rad = path.start_yaw_rad;
  return w;
}

}  // namespace navfeat::sim::plan
