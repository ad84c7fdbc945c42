#include "sim/plan/route.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <tuple>

#include "common/error.h"

namespace navfeat::sim::plan {
namespace {

std::vector<int> Component(const CorridorGraph& g, int start) {
  const auto inc = g.Incidence();
  std::vector<int> comp(g.nodes.size(), 0), stack{start};
  comp[start] = 1;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    for (int e : inc[v]) {
      const int w = g.edges[e].a == v ? g.edges[e].b : g.edges[e].a;
      if (!comp[w]) comp[w] = 1, stack.push_back(w);
    }
  }
  return comp;
}

void CheckStart(const CorridorGraph& g, int start) {
  if (g.edges.empty()) throw common::Error("the corridor graph has no edge to drive along");
  if (start < 0 || start >= static_cast<int>(g.nodes.size())) {
    std::ostringstream msg;
    msg << "route start node " << start << " is not in the corridor graph (" << g.nodes.size()
        << " nodes)";
    throw common::Error(msg.str());
  }
}

// Hierholzer's algorithm over edge copies (`copies` holds an original edge index per
// copy); returns the closed or open walk from `start` as (node, arriving copy) pairs.
Route EulerWalk(const CorridorGraph& g, const std::vector<int>& copies, int start) {
  std::vector<std::vector<int>> adj(g.nodes.size());
  for (int c = 0; c < static_cast<int>(copies.size()); ++c) {
    const GraphEdge& e = g.edges[copies[c]];
    adj[e.a].push_back(c);
    if (e.b != e.a) adj[e.b].push_back(c);
  }
  std::vector<size_t> next(g.nodes.size(), 0);
  std::vector<bool> used(copies.size(), false);
  std::vector<std::pair<int, int>> stack{{start, -1}}, walk;
  while (!stack.empty()) {
    const int v = stack.back().first;
    while (next[v] < adj[v].size() && used[adj[v][next[v]]]) ++next[v];
    if (next[v] == adj[v].size()) {
      walk.push_back(stack.back());
      stack.pop_back();
      continue;
    }
    const int c = adj[v][next[v]];
    used[c] = true;
    const GraphEdge& e = g.edges[copies[c]];
    stack.emplace_back(e.a == v ? e.b : e.a, c);
  }
  std::reverse(walk.begin(), walk.end());
  Route route;
  route.nodes.push_back(walk.front().first);
  route.path_m.push_back(g.nodes[walk.front().first].position_m);
  for (size_t i = 1; i < walk.size(); ++i) {
    const int from = walk[i - 1].first, to = walk[i].first, edge = copies[walk[i].second];
    route.nodes.push_back(to);
    route.edges.push_back(edge);
    std::vector<Eigen::Vector2d> pts = g.edges[edge].points;
    // A ring (from == to) is driven as stored; otherwise orient it from -> to.
    if (g.edges[edge].a != from) std::reverse(pts.begin(), pts.end());
    route.path_m.insert(route.path_m.end(), pts.begin() + 1, pts.end());
    route.length_m += g.edges[edge].length_m;
  }
  return route;
}

// Dijkstra over the graph from `src`: distance and arriving edge per node.
void ShortestPaths(const CorridorGraph& g, const std::vector<std::vector<int>>& inc, int src,
                   std::vector<double>* dist, std::vector<int>* via) {
  dist->assign(g.nodes.size(), std::numeric_limits<double>::infinity());
  via->assign(g.nodes.size(), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  (*dist)[src] = 0.0;
  open.emplace(0.0, src);
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (d > (*dist)[v]) continue;
    for (int e : inc[v]) {
      const int w = g.edges[e].a == v ? g.edges[e].b : g.edges[e].a;
      const double nd = d + g.edges[e].length_m;
      if (nd < (*dist)[w]) (*dist)[w] = nd, (*via)[w] = e, open.emplace(nd, w);
    }
  }
}

}  // namespace

int DefaultStartNode(const CorridorGraph& g) {
  if (g.edges.empty()) throw common::Error("the corridor graph has no edge to drive along");
  std::vector<int> comp_id(g.nodes.size(), -1);
  std::vector<double> comp_len;
  for (int v = 0; v < static_cast<int>(g.nodes.size()); ++v) {
    if (comp_id[v] >= 0) continue;
    const std::vector<int> comp = Component(g, v);
    for (int w = 0; w < static_cast<int>(g.nodes.size()); ++w) {
      if (comp[w]) comp_id[w] = static_cast<int>(comp_len.size());
    }
    comp_len.push_back(0.0);
  }
  for (const GraphEdge& e : g.edges) comp_len[comp_id[e.a]] += e.length_m;
  const int best =
      static_cast<int>(std::max_element(comp_len.begin(), comp_len.end()) - comp_len.begin());
  int first = -1;
  for (int v = 0; v < static_cast<int>(g.nodes.size()); ++v) {
    if (comp_id[v] != best) continue;
    if (first < 0) first = v;
    if (g.nodes[v].kind == NodeKind::kDeadEnd) return v;
  }
  return first;
}

Route EveryEdgeTwiceRoute(const CorridorGraph& g, int start) {
  CheckStart(g, start);
  const std::vector<int> comp = Component(g, start);
  std::vector<int> copies;
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    if (comp[g.edges[e].a]) copies.insert(copies.end(), {e, e});
  }
  if (copies.empty()) throw common::Error("the route start node has no corridor to drive along");
  return EulerWalk(g, copies, start);
}

Route CoverageRoute(const CorridorGraph& g, int start) {
  CheckStart(g, start);
  const std::vector<int> comp = Component(g, start);
  const auto inc = g.Incidence();
  std::vector<int> copies;
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    if (comp[g.edges[e].a]) copies.push_back(e);
  }
  if (copies.empty()) throw common::Error("the route start node has no corridor to drive along");
  std::vector<int> odd;
  for (int v = 0; v < static_cast<int>(g.nodes.size()); ++v) {
    if (comp[v] && inc[v].size() % 2 == 1 && v != start) odd.push_back(v);
  }
  // Greedy pairing by path length; with an odd start one node stays unpaired (the end).
  std::vector<std::vector<double>> dist(odd.size());
  std::vector<std::vector<int>> via(odd.size());
  for (size_t i = 0; i < odd.size(); ++i) ShortestPaths(g, inc, odd[i], &dist[i], &via[i]);
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t i = 0; i < odd.size(); ++i) {
    for (size_t j = i + 1; j < odd.size(); ++j) pairs.emplace_back(dist[i][odd[j]], i, j);
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> matched(odd.size(), false);
  for (const auto& [d, i, j] : pairs) {
    if (matched[i] || matched[j]) continue;
    matched[i] = matched[j] = true;
    for (int v = odd[j]; v != odd[i];) {  // duplicate the edges of the pairing path
      const int e = via[i][v];
      copies.push_back(e);
      v = g.edges[e].a == v ? g.edges[e].b : g.edges[e].a;
    }
  }
  return EulerWalk(g, copies, start);
}

std::vector<int> EdgeTraversalCounts(const CorridorGraph& g, const Route& route) {
  std::vector<int> counts(g.edges.size(), 0);
  for (int e : route.edges) ++counts[e];
  return counts;
}

}  // namespace navfeat::sim::plan
