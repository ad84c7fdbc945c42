#include "sim/plan/corridor_graph.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <utility>

namespace navfeat::sim::plan {
namespace {

// Neighbours of a skeleton pixel: 4-neighbours, and diagonal ones only when no
// 4-neighbour already links the two (so a staircase is a chain, not a triangle fan).
std::vector<Eigen::Vector2i> Neighbours(const CellMask& s, int ix, int iy) {
  std::vector<Eigen::Vector2i> out;
  static constexpr int kDx4[4] = {1, 0, -1, 0};
  static constexpr int kDy4[4] = {0, 1, 0, -1};
  for (int k = 0; k < 4; ++k) {
    if (s.at(ix + kDx4[k], iy + kDy4[k])) out.emplace_back(ix + kDx4[k], iy + kDy4[k]);
  }
  static constexpr int kDxD[4] = {1, -1, -1, 1};
  static constexpr int kDyD[4] = {1, 1, -1, -1};
  for (int k = 0; k < 4; ++k) {
    const int dx = kDxD[k], dy = kDyD[k];
    if (s.at(ix + dx, iy + dy) && !s.at(ix + dx, iy) && !s.at(ix, iy + dy)) {
      out.emplace_back(ix + dx, iy + dy);
    }
  }
  return out;
}

double PolylineLength(const std::vector<Eigen::Vector2d>& p) {
  double len = 0.0;
  for (size_t i = 1; i < p.size(); ++i) len += (p[i] - p[i - 1]).norm();
  return len;
}

// Removes edges marked dead, merges nodes left with two edge ends (not rings), drops
// isolated nodes and renumbers. Returns the compacted graph.
CorridorGraph Compact(const CorridorGraph& in, std::vector<bool> edge_alive) {
  CorridorGraph g = in;
  const int n = static_cast<int>(g.nodes.size());
  std::vector<bool> node_alive(n, true);
  bool merged = true;
  while (merged) {
    merged = false;
    std::vector<std::vector<int>> inc(n);
    for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
      if (!edge_alive[e]) continue;
      inc[g.edges[e].a].push_back(e);
      inc[g.edges[e].b].push_back(e);
    }
    for (int v = 0; v < n; ++v) {
      if (!node_alive[v] || inc[v].size() != 2 || inc[v][0] == inc[v][1]) continue;
      GraphEdge e1 = g.edges[inc[v][0]], e2 = g.edges[inc[v][1]];
      if (e1.b != v) {  // orient e1 to end at v
        std::swap(e1.a, e1.b);
        std::reverse(e1.points.begin(), e1.points.end());
      }
      if (e2.a != v) {  // and e2 to start at v
        std::swap(e2.a, e2.b);
        std::reverse(e2.points.begin(), e2.points.end());
      }
      e1.points.insert(e1.points.end(), e2.points.begin() + 1, e2.points.end());
      e1.b = e2.b;
      e1.length_m = PolylineLength(e1.points);
      g.edges[inc[v][0]] = e1;
      edge_alive[inc[v][1]] = false;
      node_alive[v] = false;
      merged = true;
      break;  // incidence changed
    }
  }
  CorridorGraph out;
  std::vector<int> remap(n, -1);
  std::vector<int> degree(n, 0);
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    if (!edge_alive[e]) continue;
    ++degree[g.edges[e].a];
    ++degree[g.edges[e].b];
  }
  for (int v = 0; v < n; ++v) {
    if (!node_alive[v] || degree[v] == 0) continue;
    remap[v] = static_cast<int>(out.nodes.size());
    GraphNode node = g.nodes[v];
    node.kind = degree[v] == 1   ? NodeKind::kDeadEnd
                : degree[v] == 2 ? NodeKind::kLoop
                                 : NodeKind::kJunction;
    out.nodes.push_back(node);
  }
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    if (!edge_alive[e]) continue;
    GraphEdge edge = g.edges[e];
    edge.a = remap[edge.a];
    edge.b = remap[edge.b];
    out.edges.push_back(edge);
  }
  return out;
}

}  // namespace

int CorridorGraph::Degree(int node) const {
  int d = 0;
  for (const GraphEdge& e : edges) d += (e.a == node) + (e.b == node);
  return d;
}

std::vector<std::vector<int>> CorridorGraph::Incidence() const {
  std::vector<std::vector<int>> inc(nodes.size());
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
    inc[edges[e].a].push_back(e);
    inc[edges[e].b].push_back(e);
  }
  return inc;
}

double CorridorGraph::TotalLengthM() const {
  double len = 0.0;
  for (const GraphEdge& e : edges) len += e.length_m;
  return len;
}

CellMask Skeletonize(const CellMask& mask) {
  CellMask s = mask;
  const int w = s.width, h = s.height;
  std::vector<size_t> to_clear;
  bool changed = true;
  while (changed) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      to_clear.clear();
      for (int iy = 0; iy < h; ++iy) {
        for (int ix = 0; ix < w; ++ix) {
          if (!s.at(ix, iy)) continue;
          // P2..P9 clockwise from north (rows grow upwards here, which only mirrors
          // the image convention and leaves the algorithm's symmetry intact).
          const int p[8] = {s.at(ix, iy + 1),     s.at(ix + 1, iy + 1), s.at(ix + 1, iy),
                            s.at(ix + 1, iy - 1), s.at(ix, iy - 1),     s.at(ix - 1, iy - 1),
                            s.at(ix - 1, iy),     s.at(ix - 1, iy + 1)};
          int b = 0, a = 0;
          for (int k = 0; k < 8; ++k) {
            b += p[k];
            a += (p[k] == 0 && p[(k + 1) % 8] == 1);
          }
          if (b < 2 || b > 6 || a != 1) continue;
          const bool ok = pass == 0 ? (p[0] * p[2] * p[4] == 0 && p[2] * p[4] * p[6] == 0)
                                    : (p[0] * p[2] * p[6] == 0 && p[0] * p[4] * p[6] == 0);
          if (ok) to_clear.push_back(static_cast<size_t>(iy) * w + ix);
        }
      }
      for (size_t i : to_clear) s.cells[i] = 0;
      if (!to_clear.empty()) changed = true;
    }
  }
  return s;
}

CorridorGraph GraphFromSkeleton(const CellMask& skel, const common::map::OccupancyGrid& grid,
                                const std::vector<float>& clearance_m, double min_spur_m) {
  const int w = skel.width, h = skel.height;
  const auto index = [w](const Eigen::Vector2i& c) {
    return static_cast<size_t>(c.y()) * w + c.x();
  };
  std::vector<int> degree(skel.cells.size(), 0);
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      if (skel.at(ix, iy))
        degree[index({ix, iy})] = static_cast<int>(Neighbours(skel, ix, iy).size());
    }
  }
  // Node clusters: connected groups of pixels of degree != 2 (isolated pixels dropped).
  std::vector<int> node_of(skel.cells.size(), -1);
  CorridorGraph g;
  const auto add_node = [&](const std::vector<Eigen::Vector2i>& pixels) {
    Eigen::Vector2d mean(0, 0);
    for (const auto& c : pixels) mean += grid.CellCenterWorld(c.x(), c.y());
    mean /= static_cast<double>(pixels.size());
    GraphNode node;
    node.position_m = mean;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& c : pixels) {
      const double d = (grid.CellCenterWorld(c.x(), c.y()) - mean).squaredNorm();
      if (d < best) best = d, node.cell = c;
    }
    node.clearance_m = clearance_m[index(node.cell)];
    const int id = static_cast<int>(g.nodes.size());
    for (const auto& c : pixels) node_of[index(c)] = id;
    g.nodes.push_back(node);
  };
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const size_t i = index({ix, iy});
      if (!skel.at(ix, iy) || degree[i] == 2 || degree[i] == 0 || node_of[i] >= 0) continue;
      std::vector<Eigen::Vector2i> cluster{{ix, iy}}, stack{{ix, iy}};
      node_of[i] = -2;  // queued
      while (!stack.empty()) {
        const Eigen::Vector2i c = stack.back();
        stack.pop_back();
        for (const auto& nb : Neighbours(skel, c.x(), c.y())) {
          const size_t j = index(nb);
          if (degree[j] == 2 || node_of[j] != -1) continue;
          node_of[j] = -2;
          cluster.push_back(nb);
          stack.push_back(nb);
        }
      }
      add_node(cluster);
    }
  }
  std::vector<uint8_t> visited(skel.cells.size(), 0);
  std::set<std::pair<size_t, size_t>> used_steps;
  // Walks from node pixel `p` through neighbour `q` to the next node pixel.
  const auto trace = [&](const Eigen::Vector2i& p, const Eigen::Vector2i& q) {
    GraphEdge e;
    e.a = node_of[index(p)];
    e.points.push_back(g.nodes[e.a].position_m);
    e.points.push_back(grid.CellCenterWorld(p.x(), p.y()));
    Eigen::Vector2i prev = p, cur = q;
    while (node_of[index(cur)] < 0) {
      visited[index(cur)] = 1;
      e.points.push_back(grid.CellCenterWorld(cur.x(), cur.y()));
      Eigen::Vector2i next = cur;
      for (const auto& nb : Neighbours(skel, cur.x(), cur.y())) {
        if (nb != prev) next = nb;
      }
      if (next == cur || visited[index(next)]) break;  // cannot happen on a clean skeleton
      prev = cur;
      cur = next;
    }
    if (node_of[index(cur)] < 0) return;  // malformed chain: drop it
    e.b = node_of[index(cur)];
    e.points.push_back(grid.CellCenterWorld(cur.x(), cur.y()));
    e.points.push_back(g.nodes[e.b].position_m);
    // Drop repeated points (a one-pixel node's centre equals its pixel's).
    e.points.erase(std::unique(e.points.begin(), e.points.end()), e.points.end());
    e.length_m = PolylineLength(e.points);
    used_steps.emplace(index(p), index(q));
    used_steps.emplace(index(cur), index(prev));
    g.edges.push_back(std::move(e));
  };
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const size_t i = index({ix, iy});
      if (!skel.at(ix, iy) || node_of[i] < 0) continue;
      for (const auto& nb : Neighbours(skel, ix, iy)) {
        const size_t j = index(nb);
        if (node_of[j] == node_of[i] || used_steps.count({i, j}) || visited[j]) continue;
        trace({ix, iy}, nb);
      }
    }
  }
  // Rings with no junction: put a node on their first pixel.
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const size_t i = index({ix, iy});
      if (!skel.at(ix, iy) || degree[i] != 2 || node_of[i] != -1 || visited[i]) continue;
      add_node({{ix, iy}});
      const auto nbs = Neighbours(skel, ix, iy);
      trace({ix, iy}, nbs[0]);
    }
  }

  // Prune spurs until none is left; a junction keeps its longest edge.
  std::vector<bool> alive(g.edges.size(), true);
  for (;;) {
    g = Compact(g, alive);
    alive.assign(g.edges.size(), true);
    const std::vector<std::vector<int>> inc = g.Incidence();
    bool pruned = false;
    for (int v = 0; v < static_cast<int>(g.nodes.size()); ++v) {
      if (inc[v].size() < 3) continue;
      std::vector<int> spurs;
      for (int e : inc[v]) {
        const GraphEdge& edge = g.edges[e];
        const int other = edge.a == v ? edge.b : edge.a;
        if (other != v && inc[other].size() == 1 &&
            edge.length_m < min_spur_m + g.nodes[v].clearance_m && alive[e]) {
          spurs.push_back(e);
        }
      }
      if (spurs.size() == inc[v].size()) {  // all spurs: keep the longest
        spurs.erase(std::max_element(spurs.begin(), spurs.end(), [&](int x, int y) {
          return g.edges[x].length_m < g.edges[y].length_m;
        }));
      }
      for (int e : spurs) alive[e] = false, pruned = true;
    }
    // Tiny rings (thinning leftovers of 2x2 blocks).
    for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
      if (g.edges[e].a == g.edges[e].b && g.edges[e].length_m < min_spur_m && alive[e]) {
        alive[e] = false;
        pruned = true;
      }
    }
    if (!pruned) break;
  }
  return g;
}

CorridorGraph BuildCorridorGraph(const common::map::OccupancyGrid& grid,
                                 const GraphOptions& options) {
  const std::vector<float> clearance = ClearanceM(grid);
  const CellMask free = Traversable(grid, clearance, options.footprint_radius_m);
  return GraphFromSkeleton(Skeletonize(free), grid, clearance, options.min_spur_m);
}

}  // namespace navfeat::sim::plan
