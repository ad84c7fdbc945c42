// Skeleton: the corridor network of a generated building — straight corridor edges
// between nodes, plus halls (unions of boxes / convex polygons) that corridors open
// into — grown at random by GrowSkeleton: a spine, a ring or a hub of halls, then
// branches (T, X, odd-angled Y), corner turns (L), T-ends and halls at dead ends, each
// proposal kept only if it clears everything already there.
//
// Coordinates: building frame, metres, the canvas [0, size.x] x [0, size.y] (geometry.h).
#ifndef NAVFEAT_SIM_GEN_SKELETON_H_
#define NAVFEAT_SIM_GEN_SKELETON_H_

#include <string>
#include <vector>

#include "common/random.h"
#include "sim/gen/geometry.h"

namespace navfeat::sim::gen {

enum class Style { kOffice, kHall, kCampus };
const char* ToString(Style s);

struct SkeletonParams {
  Style style = Style::kOffice;
  Vec2 size_m{50, 40};       // the canvas the building must fit in
  double min_width_m = 1.4;  // corridor widths drawn from [min, max]
  double max_width_m = 3.2;
  double odd_angle_prob = 0.0;  // chance a branch or turn leaves at a non-right angle
  double x_prob = 0.25;         // chance a branch crosses its parent (X instead of T)
  double hall_prob = 0.15;      // chance a dead end grows a hall
  int growth_steps = 40;        // proposals tried after the start
};

struct Node {
  Vec2 p{0, 0};
  int hall = -1;  // >= 0: a corridor end inside this hall (the corridor opens into it)
};

struct Edge {
  int a = 0, b = 0;
  double width_m = 2.0;
};

struct Hall {
  std::vector<Shape> parts;  // union of boxes / convex polygons
};

enum class NodeKind { kDeadEnd, kHallEnd, kL, kT, kX, kOther };

struct Skeleton {
  std::vector<Node> nodes;
  std::vector<Edge> edges;
  std::vector<Hall> halls;

  std::vector<int> EdgesAt(int node) const;
  // The unit direction of edge e leaving `node` (one of its ends).
  Vec2 DirFrom(int e, int node) const;
  NodeKind Kind(int node) const;
  // The free box of edge e as drawn: widened by half the width; at an L corner extended
  // by half the width so the corner is filled; at a hall end it already lies inside.
  Shape EdgeBox(int e) const;
  // Every drawn shape of the network: edge boxes and hall parts.
  std::vector<Shape> AllShapes() const;
};

// Where corridor branch (node, dir, width) leaves a junction whose other shapes are
// `others` (the other edges' boxes there): each of the branch's walls (lines at
// +-width/2) stops where it leaves the others; the mouth joins those two corners, or is
// the perpendicular from one corner when the other wall runs on (docs/labels.md). Returns
// the point where the branch centreline crosses the mouth.
Vec2 MouthPoint(const Vec2& node, const Vec2& dir, double width_m,
                const std::vector<Shape>& others);

Skeleton GrowSkeleton(const SkeletonParams& params, common::Rng& rng);

}  // namespace navfeat::sim::gen

#endif  // NAVFEAT_SIM_GEN_SKELETON_H_
