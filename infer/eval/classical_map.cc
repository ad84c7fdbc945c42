// Corridor mouths from the fused local map (classical.h): the planner's corridor graph of
// the free space, then T / X junctions (3+ corridor-wide branches) and L bends.
#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/map/grid.h"
#include "dataset/augment.h"
#include "infer/eval/classical.h"
#include "sim/plan/corridor_graph.h"
#include "sim/plan/free_space.h"

namespace navfeat::infer::eval {
namespace {

using sim::plan::CorridorGraph;

// The image as an OccupancyGrid: cell (ix, iy) = pixel (r = H - 1 - iy, c = ix), so grid
// world coordinates are X = u * res, Y = (H - v) * res with origin 0.
common::map::OccupancyGrid ToGrid(const OccupancyImage& image) {
  common::map::MapInfo info;
  info.resolution_m = image.resolution_m;
  common::map::OccupancyGrid grid(image.width_px, image.height_px, info);
  for (int r = 0; r < image.height_px; ++r) {
    for (int c = 0; c < image.width_px; ++c) {
      const Cell v = image.at(r, c);
      grid.at(c, image.height_px - 1 - r) = v == Cell::kFree       ? common::map::kFree
                                            : v == Cell::kOccupied ? common::map::kOccupied
                                                                   : common::map::kUnknown;
    }
  }
  return grid;
}

Eigen::Vector2d GridWorldToRobot(const Eigen::Vector2d& w, const OccupancyImage& image) {
  const double res = image.resolution_m;
  return {w.y() - image.height_px * res / 2.0, image.width_px * res / 2.0 - w.x()};
}

// A polyline from its first point, cut to arc length `arc_m` (the last point if shorter).
Eigen::Vector2d PointAtArc(const std::vector<Eigen::Vector2d>& pts, double arc_m) {
  double s = 0.0;
  for (size_t k = 1; k < pts.size(); ++k) {
    const double l = (pts[k] - pts[k - 1]).norm();
    if (s + l >= arc_m && l > 0) return pts[k - 1] + (arc_m - s) / l * (pts[k] - pts[k - 1]);
    s += l;
  }
  return pts.back();
}

double ArcLength(const std::vector<Eigen::Vector2d>& pts) {
  double s = 0.0;
  for (size_t k = 1; k < pts.size(); ++k) s += (pts[k] - pts[k - 1]).norm();
  return s;
}

// A branch leaving a junction: its points from the junction outwards.
struct Branch {
  std::vector<Eigen::Vector2d> pts;
  double half_width_m = 0.0;  // median clearance over the probed stretch
  double length_m = 0.0;
  Eigen::Vector2d dir{1, 0};
};

float ClearanceAt(const std::vector<float>& clearance, const common::map::OccupancyGrid& grid,
                  const Eigen::Vector2d& w) {
  const Eigen::Vector2i c = grid.WorldToCell(w);
  if (!grid.Contains(c.x(), c.y())) return 0.0f;
  return clearance[static_cast<size_t>(c.y()) * grid.width() + c.x()];
}

Branch MakeBranch(std::vector<Eigen::Vector2d> pts, double from_m, const CorridorOptions& o,
                  const std::vector<float>& clearance, const common::map::OccupancyGrid& grid) {
  Branch b;
  b.pts = std::move(pts);
  b.length_m = ArcLength(b.pts);
  std::vector<float> c;
  for (double s = from_m; s <= std::min(b.length_m, from_m + o.probe_m); s += grid.resolution_m()) {
    c.push_back(ClearanceAt(clearance, grid, PointAtArc(b.pts, s)));
  }
  if (!c.empty()) {
    std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
    b.half_width_m = c[c.size() / 2];
  }
  const Eigen::Vector2d d = PointAtArc(b.pts, std::min(b.length_m, from_m + 0.5)) - b.pts.front();
  if (d.norm() > 1e-9) b.dir = d.normalized();
  return b;
}

bool IsCorridor(const Branch& b, double from_m, const CorridorOptions& o) {
  // Long enough to be seen as a corridor beyond the junction area (or leaving the view).
  return b.half_width_m >= o.min_half_width_m && b.length_m >= from_m + 0.5 * o.probe_m;
}

// One detection per corridor branch of a junction, at the crossing branch's half width.
void EmitMouths(const std::vector<Branch>& branches, const CorridorOptions& o,
                const OccupancyImage& image, std::vector<ClassicalHit>& out) {
  for (size_t i = 0; i < branches.size(); ++i) {
    double cross = 0.0;
    for (size_t j = 0; j < branches.size(); ++j) {
      if (j == i) continue;
      const double cosang = branches[i].dir.dot(branches[j].dir);
      if (cosang < -std::cos(o.straight_tolerance_rad)) continue;  // its straight continuation
      cross = std::max(cross, branches[j].half_width_m);
    }
    if (cross <= 0.0) continue;
    const float score = static_cast<float>(
        std::clamp(0.5 + 0.5 * (branches[i].half_width_m - o.min_half_width_m) / 0.4, 0.5, 1.0));
    out.push_back({FeatureClass::kCorridor, score,
                   GridWorldToRobot(PointAtArc(branches[i].pts, cross), image)});
  }
}

}  // namespace

OccupancyImage FuseInputs(const DetectorInput& input, bool use_laser, bool use_map,
                          int occupied_pct, int free_pct) {
  const dataset::LocalMap& g = input.gmap;
  OccupancyImage out;
  out.height_px = g.height_px;
  out.width_px = g.width_px;
  out.resolution_m = g.resolution_m;
  out.cells.assign(static_cast<size_t>(g.height_px) * g.width_px, Cell::kUnknown);
  if (g.height_px != g.width_px) throw common::Error("classical: local map must be square");
  std::vector<float> laser;
  if (use_laser && g.width_px > 0) {
    dataset::InputOptions in;
    in.crop_m = g.width_px * g.resolution_m;
    in.size_px = g.width_px;
    laser.resize(out.cells.size());
    dataset::RasterizeScan(input.scan, dataset::Similarity{}, in, laser.data());
  }
  for (size_t i = 0; i < out.cells.size(); ++i) {
    bool occ = false, free = false;
    if (use_map) {
      const int v = g.cells[i];
      occ = v >= occupied_pct;
      free = v >= 0 && v <= free_pct;
    }
    if (!laser.empty()) {
      occ = occ || laser[i] >= dataset::kOccupiedValue;
      free = free || laser[i] <= dataset::kFreeValue;
    }
    out.cells[i] = occ ? Cell::kOccupied : free ? Cell::kFree : Cell::kUnknown;
  }
  return out;
}

std::vector<ClassicalHit> DetectCorridorMouths(const OccupancyImage& image,
                                               const CorridorOptions& o) {
  std::vector<ClassicalHit> out;
  const common::map::OccupancyGrid grid = ToGrid(image);
  const std::vector<float> clearance = sim::plan::ClearanceM(grid);
  CorridorGraph graph;
  try {
    const sim::plan::CellMask free = sim::plan::Traversable(grid, clearance, o.footprint_radius_m);
    graph =
        sim::plan::GraphFromSkeleton(sim::plan::Skeletonize(free), grid, clearance, o.min_spur_m);
  } catch (const common::Error&) {
    return out;  // no free space a robot fits in: nothing to find
  }
  const std::vector<std::vector<int>> incidence = graph.Incidence();
  // T, X and odd junctions: every edge end at the node is a branch.
  for (size_t n = 0; n < graph.nodes.size(); ++n) {
    if (incidence[n].size() < 3) continue;
    const double from = graph.nodes[n].clearance_m;
    std::vector<Branch> corridors;
    for (int e : incidence[n]) {
      std::vector<Eigen::Vector2d> pts = graph.edges[e].points;
      if (graph.edges[e].b == static_cast<int>(n) && graph.edges[e].a != static_cast<int>(n)) {
        std::reverse(pts.begin(), pts.end());
      }
      if (pts.size() < 2) continue;
      Branch b = MakeBranch(std::move(pts), from, o, clearance, grid);
      if (IsCorridor(b, from, o)) corridors.push_back(std::move(b));
    }
    // A straight corridor with a door or a spur on the side is not an intersection.
    if (corridors.size() == 2 &&
        corridors[0].dir.dot(corridors[1].dir) < -std::cos(o.straight_tolerance_rad)) {
      continue;
    }
    if (corridors.size() >= 2) EmitMouths(corridors, o, image, out);
  }
  // L bends inside an edge: the sharpest turn between the directions 1 m before and after.
  for (const sim::plan::GraphEdge& edge : graph.edges) {
    const double len = ArcLength(edge.points);
    constexpr double kArm = 1.0;
    double best_turn = 0.0, best_s = -1.0;
    for (double s = kArm; s + kArm <= len; s += 0.1) {
      const Eigen::Vector2d p = PointAtArc(edge.points, s);
      const Eigen::Vector2d d1 = p - PointAtArc(edge.points, s - kArm);
      const Eigen::Vector2d d2 = PointAtArc(edge.points, s + kArm) - p;
      const double turn = std::acos(std::clamp(d1.normalized().dot(d2.normalized()), -1.0, 1.0));
      if (turn > best_turn) {
        best_turn = turn;
        best_s = s;
      }
    }
    if (best_s < 0 || best_turn < o.min_bend_rad) continue;
    // Split the edge at the bend into two branches leaving the corner.
    std::vector<Eigen::Vector2d> back, fwd;
    const Eigen::Vector2d corner = PointAtArc(edge.points, best_s);
    double s = 0.0;
    back.push_back(corner);
    fwd.push_back(corner);
    std::vector<Eigen::Vector2d> before;
    for (size_t k = 0; k < edge.points.size(); ++k) {
      if (k > 0) s += (edge.points[k] - edge.points[k - 1]).norm();
      (s < best_s ? before : fwd).push_back(edge.points[k]);
    }
    back.insert(back.end(), before.rbegin(), before.rend());
    const double from = ClearanceAt(clearance, grid, corner);
    std::vector<Branch> arms;
    for (auto* pts : {&back, &fwd}) {
      if (pts->size() < 2) continue;
      Branch b = MakeBranch(*pts, from, o, clearance, grid);
      if (IsCorridor(b, from, o)) arms.push_back(std::move(b));
    }
    if (arms.size() == 2) EmitMouths(arms, o, image, out);
  }
  return out;
}

}  // namespace navfeat::infer::eval
