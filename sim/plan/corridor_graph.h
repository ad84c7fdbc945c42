// The corridor graph of a map: nodes at junctions and dead ends, edges along the
// corridors between them. Built from the free space the robot's centre may occupy
// (free cells at least the footprint radius from walls and unknown space, see
// free_space.h): Zhang–Suen thinning gives its 8-connected skeleton, skeleton pixels
// with 1 neighbour are dead ends, 3 or more junctions (clustered), chains of
// 2-neighbour pixels are edges. Short dead-end spurs (thinning noise at corridor ends
// and room corners) are pruned, then degree-2 nodes are merged away.
//
// Positions are world metres in the map frame (common/map/grid.h); skeleton cells are
// grid cells (ix, iy), rows from the bottom.
#ifndef NAVFEAT_SIM_PLAN_CORRIDOR_GRAPH_H_
#define NAVFEAT_SIM_PLAN_CORRIDOR_GRAPH_H_

#include <Eigen/Core>
#include <vector>

#include "common/map/grid.h"
#include "sim/plan/free_space.h"

namespace navfeat::sim::plan {

enum class NodeKind { kDeadEnd, kJunction, kLoop };  // kLoop: a node put on a closed ring

struct GraphNode {
  NodeKind kind = NodeKind::kJunction;
  Eigen::Vector2d position_m{0, 0};
  Eigen::Vector2i cell{0, 0};  // the skeleton cell nearest to position_m
  double clearance_m = 0.0;    // of that cell, to the nearest wall / unknown cell
};

struct GraphEdge {
  int a = -1;
  int b = -1;                           // a == b for a ring
  std::vector<Eigen::Vector2d> points;  // world metres, from node a's position to node b's
  double length_m = 0.0;
};

struct CorridorGraph {
  std::vector<GraphNode> nodes;
  std::vector<GraphEdge> edges;
  // Edge ends at the node (a ring counts twice).
  int Degree(int node) const;
  // Edge indices at each node, a ring listed twice.
  std::vector<std::vector<int>> Incidence() const;
  double TotalLengthM() const;
};

struct GraphOptions {
  double footprint_radius_m = 0.45;  // the robot's centre keeps this far from walls
  // A dead-end branch is pruned when shorter than this plus the clearance at its
  // junction (the length of a spur that thinning draws into a corridor end or corner).
  double min_spur_m = 0.5;
};

// Zhang & Suen (1984) thinning of a mask; the result is 8-connected, one pixel wide.
CellMask Skeletonize(const CellMask& mask);

// The graph of a skeleton (as Skeletonize returns), pruned as described above.
CorridorGraph GraphFromSkeleton(const CellMask& skeleton, const common::map::OccupancyGrid& grid,
                                const std::vector<float>& clearance_m, double min_spur_m);

// Traversable() + Skeletonize() + GraphFromSkeleton(). Throws common::Error when the
// map has no free space for the footprint.
CorridorGraph BuildCorridorGraph(const common::map::OccupancyGrid& grid,
                                 const GraphOptions& options = {});

}  // namespace navfeat::sim::plan

#endif  // NAVFEAT_SIM_PLAN_CORRIDOR_GRAPH_H_
