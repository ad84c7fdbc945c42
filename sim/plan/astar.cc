#include "sim/plan/astar.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace navfeat::sim::plan {
namespace {

double Octile(const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
  const int dx = std::abs(a.x() - b.x()), dy = std::abs(a.y() - b.y());
  return std::max(dx, dy) + (M_SQRT2 - 1.0) * std::min(dx, dy);
}

}  // namespace

std::optional<CellPath> AStar(const CellMask& traversable, const Eigen::Vector2i& start,
                              const Eigen::Vector2i& goal, const AStarOptions& options) {
  if (!traversable.at(start.x(), start.y()) || !traversable.at(goal.x(), goal.y())) {
    return std::nullopt;
  }
  const int w = traversable.width;
  const size_t n = static_cast<size_t>(w) * traversable.height;
  const auto index = [w](int ix, int iy) { return static_cast<size_t>(iy) * w + ix; };
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int64_t> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  // (f, insertion counter, cell): the counter makes ties resolve in a fixed order.
  using Entry = std::tuple<double, uint64_t, size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  uint64_t counter = 0;
  const size_t s = index(start.x(), start.y()), t = index(goal.x(), goal.y());
  g[s] = 0.0;
  open.emplace(Octile(start, goal), counter++, s);
  const auto cell_penalty = [&](size_t i) {
    if (options.wall_penalty <= 0.0 || options.clearance_m == nullptr) return 0.0;
    const double c = (*options.clearance_m)[i];
    return options.wall_penalty * std::max(0.0, 1.0 - c / options.comfort_clearance_m);
  };
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const auto [f, order, i] = open.top();
    open.pop();
    (void)f;
    (void)order;
    if (closed[i]) continue;
    closed[i] = 1;
    if (i == t) break;
    const int ix = static_cast<int>(i % w), iy = static_cast<int>(i / w);
    for (int k = 0; k < 8; ++k) {
      const int jx = ix + kDx[k], jy = iy + kDy[k];
      if (!traversable.at(jx, jy)) continue;
      if (k >= 4 && (!traversable.at(jx, iy) || !traversable.at(ix, jy))) continue;
      const size_t j = index(jx, jy);
      if (closed[j]) continue;
      const double step = k >= 4 ? M_SQRT2 : 1.0;
      const double cand = g[i] + step * (1.0 + cell_penalty(j));
      if (cand < g[j]) {
        g[j] = cand;
        parent[j] = static_cast<int64_t>(i);
        open.emplace(cand + Octile({jx, jy}, goal), counter++, j);
      }
    }
  }
  if (!closed[t]) return std::nullopt;
  CellPath path;
  path.cost = g[t];
  for (int64_t i = static_cast<int64_t>(t); i >= 0; i = parent[i]) {
    path.cells.emplace_back(static_cast<int>(i % w), static_cast<int>(i / w));
    if (static_cast<size_t>(i) == s) break;
  }
  std::reverse(path.cells.begin(), path.cells.end());
  return path;
}

}  // namespace navfeat::sim::plan
