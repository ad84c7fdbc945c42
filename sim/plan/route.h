// Routes over the corridor graph (corridor_graph.h), as node and edge sequences plus
// the dense world path (metres, map frame) the robot follows.
//   - Every edge twice: the paper recorded "until it explores each corridor at least
//     twice". Doubling every edge makes all degrees even, so an Euler circuit of the
//     doubled graph (Hierholzer) drives each corridor exactly twice and returns home.
//   - Coverage: every edge at least once with few repeats and crossings, for the
//     tracking experiment ("visit the whole map with minimal crossings"): the open
//     Chinese-postman route, with odd-degree nodes paired greedily by shortest-path
//     distance (a heuristic: an exact minimum matching buys little here),
//     the pairing paths duplicated, then an Euler path from the start to the one odd
//     node left unpaired.
// Only the connected component of the start node is routed.
#ifndef NAVFEAT_SIM_PLAN_ROUTE_H_
#define NAVFEAT_SIM_PLAN_ROUTE_H_

#include <Eigen/Core>
#include <vector>

#include "sim/plan/corridor_graph.h"

namespace navfeat::sim::plan {

struct Route {
  std::vector<int> nodes;               // visited nodes, nodes.size() == edges.size() + 1
  std::vector<int> edges;               // traversed edges in order
  std::vector<Eigen::Vector2d> path_m;  // the edges' polylines joined, start to end
  double length_m = 0.0;
};

// The start the automatic routes use: the first dead end (in node order) of the
// component with the longest total edge length, else that component's first node.
// Throws common::Error for a graph without edges.
int DefaultStartNode(const CorridorGraph& graph);

Route EveryEdgeTwiceRoute(const CorridorGraph& graph, int start_node);
Route CoverageRoute(const CorridorGraph& graph, int start_node);

// How many times the route traverses each edge of the graph.
std::vector<int> EdgeTraversalCounts(const CorridorGraph& graph, const Route& route);

}  // namespace navfeat::sim::plan

#endif  // NAVFEAT_SIM_PLAN_ROUTE_H_
