// Joining the corridor graph's components through narrow passages.
//
// The corridor graph (corridor_graph.h) is built where the robot can turn on the spot
// (clearance >= its circumradius + margin), so a corridor narrower than twice that
// splits it, although the box still drives through lengthwise. Here one multi-source
// Dijkstra runs on the free space of a smaller "passage" radius (the robot's half-width
// + margin) from the nodes of every component at once, each cell labelled with the
// component that reaches it first (a discrete Voronoi partition). Where two labels
// meet, the two half-paths form a candidate bridge between those components; Kruskal's
// minimum spanning tree over the candidates picks the bridges, each added to the graph
// as an edge between the two nodes it starts and ends at. Step costs are 1 / sqrt 2
// cells (8-connected, no corner cutting) raised near walls like AStar's, so a bridge
// keeps to the middle of the passage. Ties break by cell index: deterministic.
//
// Cells are grid cells (common/map/grid.h: (ix, iy), rows from the bottom); points and
// lengths are world metres in the map frame.
#ifndef NAVFEAT_SIM_PLAN_BRIDGES_H_
#define NAVFEAT_SIM_PLAN_BRIDGES_H_

#include <vector>

#include "common/map/grid.h"
#include "sim/plan/astar.h"
#include "sim/plan/corridor_graph.h"

namespace navfeat::sim::plan {

struct BridgeReport {
  int components_before = 0;  // of the graph as given
  int bridges = 0;            // edges added
  int components_after = 0;
  int small_parts = 0;                  // components left out for being shorter than min_part_m
  double min_bridge_clearance_m = 0.0;  // narrowest cell on any bridge (0 without bridges)
};

// Adds bridge edges to `graph` (see above). `clearance_m` is ClearanceM(grid); cost
// options as in AStarOptions (its clearance_m pointer is ignored). Components that no
// passage reaches stay separate, and so do components whose edges total less than
// `min_part_m`: a scrap of corridor behind clutter, where the robot would squeeze
// through the passage only to turn round in a tight corner and get stuck (seen in
// gen_hall_a: a speck 0.2 m off a dead end's centreline).
BridgeReport BridgeComponents(const common::map::OccupancyGrid& grid,
                              const std::vector<float>& clearance_m, double passage_radius_m,
                              const AStarOptions& cost, CorridorGraph* graph,
                              double min_part_m = 0.0);

// Component id per node (0, 1, ... in order of their first node).
std::vector<int> ComponentIds(const CorridorGraph& graph, int* count = nullptr);

}  // namespace navfeat::sim::plan

#endif  // NAVFEAT_SIM_PLAN_BRIDGES_H_
