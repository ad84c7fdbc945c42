#include "sim/plan/bridges.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>

namespace navfeat::sim::plan {
namespace {

int Find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

std::vector<int> ComponentIds(const CorridorGraph& graph, int* count) {
  std::vector<int> parent(graph.nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const GraphEdge& e : graph.edges) parent[Find(parent, e.a)] = Find(parent, e.b);
  std::vector<int> id(graph.nodes.size(), -1), root_id(graph.nodes.size(), -1);
  int n = 0;
  for (size_t v = 0; v < graph.nodes.size(); ++v) {
    const int r = Find(parent, static_cast<int>(v));
    if (root_id[r] < 0) root_id[r] = n++;
    id[v] = root_id[r];
  }
  if (count) *count = n;
  return id;
}

BridgeReport BridgeComponents(const common::map::OccupancyGrid& grid,
                              const std::vector<float>& clearance_m, double passage_radius_m,
                              const AStarOptions& cost, CorridorGraph* graph, double min_part_m) {
  BridgeReport report;
  std::vector<int> comp = ComponentIds(*graph, &report.components_before);
  report.components_after = report.components_before;
  if (report.components_before < 2) return report;
  std::vector<double> part_m(report.components_before, 0.0);
  for (const GraphEdge& e : graph->edges) part_m[comp[e.a]] += e.length_m;
  std::vector<uint8_t> small(report.components_before, 0);
  for (int k = 0; k < report.components_before; ++k) {
    small[k] = part_m[k] < min_part_m;
    report.small_parts += small[k];
  }
  const int w = grid.width(), h = grid.height();
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<uint8_t> open(n, 0);
  for (size_t i = 0; i < n; ++i) open[i] = clearance_m[i] >= passage_radius_m;
  const auto penalty = [&](size_t i) {
    if (cost.wall_penalty <= 0.0) return 0.0;
    return cost.wall_penalty * std::max(0.0, 1.0 - clearance_m[i] / cost.comfort_clearance_m);
  };

  // Multi-source Dijkstra; `source` is the node a cell's path starts from.
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> label(n, -1), source(n, -1);
  std::vector<int64_t> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  using Entry = std::pair<double, int64_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (size_t v = 0; v < graph->nodes.size(); ++v) {
    const Eigen::Vector2i c = graph->nodes[v].cell;
    if (!grid.Contains(c.x(), c.y())) continue;
    const size_t i = static_cast<size_t>(c.y()) * w + c.x();
    if (!open[i] || dist[i] == 0.0 || small[comp[v]]) continue;  // first node on a cell wins
    dist[i] = 0.0, label[i] = comp[v], source[i] = static_cast<int>(v);
    queue.emplace(0.0, static_cast<int64_t>(i));
  }
  // Cheapest meeting per component pair: (cost, cell on the lower-id side, other cell).
  std::map<std::pair<int, int>, std::tuple<double, int64_t, int64_t>> meet;
  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (closed[i] || d > dist[i]) continue;
    closed[i] = 1;
    const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const int64_t j = static_cast<int64_t>(ny) * w + nx;
      if (!open[j]) continue;
      // No corner cutting: a diagonal step needs both orthogonal neighbours open.
      if (k >= 4 &&
          (!open[static_cast<size_t>(y) * w + nx] || !open[static_cast<size_t>(ny) * w + x]))
        continue;
      const double step = (k >= 4 ? std::sqrt(2.0) : 1.0) * (1.0 + penalty(j));
      if (closed[j]) {
        // Both ends final: a candidate bridge between their components.
        if (label[j] != label[i]) {
          const bool lo = label[i] < label[j];
          const std::pair<int, int> key{std::min(label[i], label[j]), std::max(label[i], label[j])};
          const auto cand = std::make_tuple(d + step + dist[j], lo ? i : j, lo ? j : i);
          auto it = meet.find(key);
          if (it == meet.end() || cand < it->second) meet[key] = cand;
        }
        continue;
      }
      if (d + step < dist[j]) {
        dist[j] = d + step, label[j] = label[i], source[j] = source[i], parent[j] = i;
        queue.emplace(dist[j], j);
      }
    }
  }

  std::vector<std::tuple<double, int64_t, int64_t, int, int>> candidates;
  for (const auto& [key, m] : meet) {
    candidates.emplace_back(std::get<0>(m), std::get<1>(m), std::get<2>(m), key.first, key.second);
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<int> uf(report.components_before);
  std::iota(uf.begin(), uf.end(), 0);
  const auto trace = [&](int64_t i) {  // cells from i back to its source node's cell
    std::vector<int64_t> cells;
    for (; i >= 0; i = parent[i]) cells.push_back(i);
    return cells;
  };
  double min_clear = std::numeric_limits<double>::infinity();
  for (const auto& [c, a_cell, b_cell, ca, cb] : candidates) {
    if (Find(uf, ca) == Find(uf, cb)) continue;
    uf[Find(uf, ca)] = Find(uf, cb);
    std::vector<int64_t> cells = trace(a_cell);
    std::reverse(cells.begin(), cells.end());
    const std::vector<int64_t> back = trace(b_cell);
    cells.insert(cells.end(), back.begin(), back.end());
    GraphEdge edge;
    edge.a = source[a_cell];
    edge.b = source[b_cell];
    edge.points.push_back(graph->nodes[edge.a].position_m);
    for (size_t k = 1; k + 1 < cells.size(); ++k) {
      const int cx = static_cast<int>(cells[k] % w), cy = static_cast<int>(cells[k] / w);
      edge.points.push_back(grid.CellCenterWorld(cx, cy));
      min_clear = std::min(min_clear, static_cast<double>(clearance_m[cells[k]]));
    }
    edge.points.push_back(graph->nodes[edge.b].position_m);
    for (size_t k = 1; k < edge.points.size(); ++k) {
      edge.length_m += (edge.points[k] - edge.points[k - 1]).norm();
    }
    graph->edges.push_back(edge);
    ++report.bridges;
  }
  report.components_after = report.components_before - report.bridges;  // small ones too
  report.min_bridge_clearance_m = report.bridges > 0 ? min_clear : 0.0;
  return report;
}

}  // namespace navfeat::sim::plan
