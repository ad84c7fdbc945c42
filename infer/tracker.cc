#include "infer/tracker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>
#include <string>
#include <tuple>
#include <unordered_map>

#include "common/error.h"

namespace navfeat::infer {

using common::Error;

bool InFieldOfView(const FieldOfView& view, const Pose2& robot, const Eigen::Vector2d& p_m) {
  const Eigen::Vector2d r = robot.Inverse().Apply(p_m);
  if (std::abs(r.x()) > view.half_extent_m || std::abs(r.y()) > view.half_extent_m) return false;
  if (r.norm() > view.max_range_m) return false;
  return std::abs(std::atan2(r.y(), r.x())) <= view.fan_half_angle_rad;
}

Tracker::Tracker(const TrackerOptions& options) : options_(options) {
  const TrackLink& link = options_.link;
  for (double r : link.same_class_m) {
    if (!(r > 0.0) || !std::isfinite(r)) {
      throw Error("tracker: link lengths must be positive and finite, got " + std::to_string(r) +
                  " m (" + TrackLinkName(link) + ")");
    }
  }
  if (!(link.cross_class_m >= 0.0) ||
      link.cross_class_m > *std::min_element(link.same_class_m.begin(), link.same_class_m.end())) {
    throw Error(
        "tracker: the cross-class link must be >= 0 and no longer than any same-class "
        "link, got " +
        TrackLinkName(link));
  }
  for (double r : link.mode_m) {
    if (!(r >= 0.0) || !std::isfinite(r)) {
      throw Error("tracker: mode split radii must be finite and >= 0 (0: off), got " +
                  TrackLinkName(link));
    }
  }
  if (!(options_.lifetime_s > 0.0)) {
    throw Error("tracker: lifetime_s must be positive, got " + std::to_string(options_.lifetime_s));
  }
  if (options_.support.min_frames < 1) {
    throw Error("tracker: support.min_frames must be at least 1, got " +
                std::to_string(options_.support.min_frames));
  }
  if (!(options_.support.min_support >= 0.0) || !std::isfinite(options_.support.min_support)) {
    throw Error("tracker: support.min_support must be finite and >= 0, got " +
                std::to_string(options_.support.min_support));
  }
}

TrackSupport ParseTrackSupport(const std::string& text) {
  const std::string expected = "track support \"" + text +
                               "\": expected paper, frames=N, support=S or frames=N+support=S "
                               "(N >= 1 frames, S >= 0)";
  TrackSupport rule = TrackSupport::Paper();
  if (text == "paper") return rule;
  bool frames = false, support = false;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t plus = std::min(text.find('+', start), text.size());
    const std::string part = text.substr(start, plus - start);
    const size_t eq = part.find('=');
    if (eq == std::string::npos) throw Error(expected);
    const std::string key = part.substr(0, eq), value = part.substr(eq + 1);
    size_t used = 0;
    try {
      if (key == "frames" && !frames) {
        rule.min_frames = std::stoi(value, &used);
        frames = true;
      } else if (key == "support" && !support) {
        rule.min_support = std::stod(value, &used);
        support = true;
      } else {
        throw Error(expected);
      }
    } catch (const std::logic_error&) {  // stoi / stod: not a number, out of range
      throw Error(expected);
    }
    if (used != value.size() || rule.min_frames < 1 || !(rule.min_support >= 0.0) ||
        !std::isfinite(rule.min_support)) {
      throw Error(expected);
    }
    start = plus + 1;
  }
  return rule;
}

std::string TrackSupportName(const TrackSupport& support) {
  if (support == TrackSupport::Paper()) return "paper";
  std::string name;
  if (support.min_frames != 1) name = "frames=" + std::to_string(support.min_frames);
  if (support.min_support != 0.0) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", support.min_support);
    name += std::string(name.empty() ? "" : "+") + "support=" + buf;
  }
  return name;
}

TrackLink ParseTrackLink(const std::string& text) {
  const std::string expected =
      "track link \"" + text +
      "\": expected paper, class, or '+'-joined same=R, closed=R, open=R, corridor=R, cross=R, "
      "closed-modes=R, open-modes=R, corridor-modes=R (lengths in m: R > 0, cross >= 0 and no "
      "longer than a same-class link)";
  TrackLink link = TrackLink::Paper();
  if (text == "paper") return link;
  std::set<std::string> seen;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t plus = std::min(text.find('+', start), text.size());
    const std::string part = text.substr(start, plus - start);
    start = plus + 1;
    if (part == "class" && seen.insert("cross").second) {
      link.cross_class_m = 0.0;
      continue;
    }
    const size_t eq = part.find('=');
    if (eq == std::string::npos) throw Error(expected);
    const std::string key = part.substr(0, eq), value = part.substr(eq + 1);
    double r = 0.0;
    size_t used = 0;
    try {
      r = std::stod(value, &used);
    } catch (const std::logic_error&) {  // not a number, out of range
      throw Error(expected);
    }
    if (used != value.size() || !std::isfinite(r) || !seen.insert(key).second)
      throw Error(expected);
    if (const int c = key == "closed-modes"     ? 0
                      : key == "open-modes"     ? 1
                      : key == "corridor-modes" ? 2
                                                : -1;
        c >= 0 && r > 0.0) {
      link.mode_m[c] = r;
    } else if (key == "cross" && r >= 0.0) {
      link.cross_class_m = r;
    } else if (key == "same" && r > 0.0 && !seen.count("closed") && !seen.count("open") &&
               !seen.count("corridor")) {
      link.same_class_m.fill(r);
    } else if (const int c = key == "closed"     ? 0
                             : key == "open"     ? 1
                             : key == "corridor" ? 2
                                                 : -1;
               c >= 0 && r > 0.0 && !seen.count("same")) {
      link.same_class_m[c] = r;
    } else {
      throw Error(expected);
    }
  }
  const double shortest = *std::min_element(link.same_class_m.begin(), link.same_class_m.end());
  // An unnamed cross link follows the shortest same-class one down (same=0.8 alone is valid).
  if (!seen.count("cross")) link.cross_class_m = std::min(link.cross_class_m, shortest);
  if (link.cross_class_m > shortest) throw Error(expected);
  return link;
}

std::string TrackLinkName(const TrackLink& link) {
  if (link == TrackLink::Paper()) return "paper";
  const auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  const std::array<double, 3>& s = link.same_class_m;
  std::string name;
  if (s[0] == s[1] && s[1] == s[2]) {
    if (s[0] != 1.0) name = "same=" + num(s[0]);
  } else {
    name = "closed=" + num(s[0]) + "+open=" + num(s[1]) + "+corridor=" + num(s[2]);
  }
  if (link.cross_class_m != 1.0) {
    name += std::string(name.empty() ? "" : "+") + "cross=" + num(link.cross_class_m);
  }
  const char* const modes[3] = {"closed-modes=", "open-modes=", "corridor-modes="};
  for (int c = 0; c < 3; ++c) {
    if (link.mode_m[c] > 0.0)
      name += std::string(name.empty() ? "" : "+") + modes[c] + num(link.mode_m[c]);
  }
  return name;
}

namespace {

// Union-find whose root is always the smallest index, so components come out the same
// whatever order the links are found in.
int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

void Union(std::vector<int>& parent, int a, int b) {
  a = Find(parent, a);
  b = Find(parent, b);
  if (a == b) return;
  if (a < b) std::swap(a, b);
  parent[a] = b;
}

struct CellHash {
  size_t operator()(const std::pair<int64_t, int64_t>& c) const {
    return std::hash<int64_t>()(c.first * 73856093) ^ std::hash<int64_t>()(c.second * 19349663);
  }
};

}  // namespace

namespace {

using Cell = std::pair<int64_t, int64_t>;
using CellMap = std::unordered_map<Cell, std::vector<int>, CellHash>;

// Points hashed into cells of side a hair under r / sqrt(2): any two points of one cell are
// closer than r. A partner within r lies at most 2 cells away.
CellMap HashCells(const std::vector<Eigen::Vector2d>& p, const std::vector<int>& members,
                  double r) {
  const double side = r / std::sqrt(2.0) * (1.0 - 1e-12);
  CellMap cells;
  for (int i : members) {
    cells[{static_cast<int64_t>(std::floor(p[i].x() / side)),
           static_cast<int64_t>(std::floor(p[i].y() / side))}]
        .push_back(i);
  }
  return cells;
}

// Joins groups a and b (each already one component) by the first pair within sqrt(r2);
// none searched once they are in one component.
void LinkGroups(const std::vector<Eigen::Vector2d>& p, const std::vector<int>& a,
                const std::vector<int>& b, double r2, std::vector<int>& parent) {
  if (Find(parent, a[0]) == Find(parent, b[0])) return;
  for (int i : a) {
    for (int j : b) {
      if ((p[i] - p[j]).squaredNorm() <= r2) {
        Union(parent, i, j);
        return;
      }
    }
  }
}

// Calls visit(cell, neighbour) once for each pair of distinct cells up to 2 apart.
template <typename Visit>
void ForNeighbourCells(const CellMap& cells, Visit visit) {
  for (const auto& [cell, members] : cells) {
    for (int64_t dx = -2; dx <= 2; ++dx) {
      for (int64_t dy = -2; dy <= 2; ++dy) {
        if (dx < 0 || (dx == 0 && dy <= 0)) continue;  // each pair of cells once
        const auto it = cells.find({cell.first + dx, cell.second + dy});
        if (it != cells.end()) visit(members, it->second);
      }
    }
  }
}

}  // namespace

// Linear in the points: a feature gathers hundreds of points in 30 s, so pairwise checks
// would be quadratic. Same-class links: per class (all points as one class under the
// paper's rule), one cell grid of that class's length, a cell joined without checks and two
// cells by their first pair in reach. Cross-class links: one grid of the cross length over
// all points; within a cell the points of one class are already joined (cross <= same), so
// the class groups of a cell and of its neighbours are joined by their first pair in reach.
std::vector<std::vector<int>> Tracker::Cluster() const {
  const int n = static_cast<int>(points_.size());
  const TrackLink& link = options_.link;
  std::vector<Eigen::Vector2d> pos(n);
  for (int i = 0; i < n; ++i) pos[i] = points_[i].position_m;
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);

  // One length for every pair of points (the paper's rule, or any single length): one pass.
  const std::array<double, 3>& same = link.same_class_m;
  const bool by_class =
      !(same[0] == same[1] && same[1] == same[2] && link.cross_class_m == same[0]);
  std::array<std::vector<int>, 3> of_class;
  for (int i = 0; i < n; ++i)
    of_class[by_class ? static_cast<int>(points_[i].cls) : 0].push_back(i);
  for (int c = 0; c < 3; ++c) {
    if (of_class[c].empty()) continue;
    const double r = link.same_class_m[c];
    const CellMap cells = HashCells(pos, of_class[c], r);
    for (const auto& [cell, members] : cells) {
      for (int j : members) Union(parent, members[0], j);
    }
    ForNeighbourCells(cells, [&](const std::vector<int>& a, const std::vector<int>& b) {
      LinkGroups(pos, a, b, r * r, parent);
    });
  }

  if (by_class && link.cross_class_m > 0.0) {
    std::vector<int> all(n);
    std::iota(all.begin(), all.end(), 0);
    const double r2 = link.cross_class_m * link.cross_class_m;
    // Each cell's points split by class, in arrival order.
    const auto groups = [&](const std::vector<int>& members) {
      std::array<std::vector<int>, 3> g;
      for (int i : members) g[static_cast<int>(points_[i].cls)].push_back(i);
      return g;
    };
    const CellMap cells = HashCells(pos, all, link.cross_class_m);
    for (const auto& [cell, members] : cells) {
      const auto g = groups(members);
      for (int a = 0; a < 3; ++a) {
        for (int b = a + 1; b < 3; ++b) {
          if (!g[a].empty() && !g[b].empty()) Union(parent, g[a][0], g[b][0]);
        }
      }
    }
    ForNeighbourCells(cells, [&](const std::vector<int>& ma, const std::vector<int>& mb) {
      const auto ga = groups(ma), gb = groups(mb);
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
          if (a != b && !ga[a].empty() && !gb[b].empty()) LinkGroups(pos, ga[a], gb[b], r2, parent);
        }
      }
    });
  }
  // Points are kept in arrival order, so a root's cluster index follows its earliest point.
  std::vector<int> cluster_of_root(n, -1);
  std::vector<std::vector<int>> clusters;
  for (int i = 0; i < n; ++i) {
    const int root = Find(parent, i);
    if (cluster_of_root[root] < 0) {
      cluster_of_root[root] = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    clusters[cluster_of_root[root]].push_back(i);
  }
  return clusters;
}

double Tracker::PointWeight(const Point& p) {
  return std::max(1e-6, static_cast<double>(p.probability[static_cast<int>(p.cls)]));
}

namespace {

// Points of one cluster for the mean shift: positions, weights and a grid of side h.
struct ModeInput {
  std::vector<Eigen::Vector2d> pos;
  std::vector<double> w;
  double h = 0.0;
  std::unordered_map<Cell, std::vector<int>, CellHash> grid;
  Cell CellOf(const Eigen::Vector2d& p) const {
    return {static_cast<int64_t>(std::floor(p.x() / h)),
            static_cast<int64_t>(std::floor(p.y() / h))};
  }
};

// One flat-kernel mean shift step from m: the weighted mean of the points within h (found in
// the 3 x 3 grid cells around m, summed in point order so that the result does not depend on
// the grid).
Eigen::Vector2d MeanShiftStep(const ModeInput& in, const Eigen::Vector2d& m,
                              std::vector<int>& near) {
  near.clear();
  const Cell c = in.CellOf(m);
  for (int64_t dx = -1; dx <= 1; ++dx) {
    for (int64_t dy = -1; dy <= 1; ++dy) {
      const auto it = in.grid.find({c.first + dx, c.second + dy});
      if (it == in.grid.end()) continue;
      for (int k : it->second) {
        if ((in.pos[k] - m).squaredNorm() <= in.h * in.h) near.push_back(k);
      }
    }
  }
  std::sort(near.begin(), near.end());
  Eigen::Vector2d acc(0, 0);
  double sum_w = 0.0;
  for (int k : near) {
    acc += in.w[k] * in.pos[k];
    sum_w += in.w[k];
  }
  return acc / sum_w;  // a window centred on a point, or on a mean of points, holds one
}

// Mean shift from every point in order: the modes and, per point, the mode it climbs to. A
// path that comes within h / 8 of a mode found before stops there (it would climb the same
// hill); a mode within h / 2 of an earlier one is that one.
void ClimbToModes(const ModeInput& in, std::vector<Eigen::Vector2d>& modes,
                  std::vector<int>& mode_of) {
  const double h2 = in.h * in.h;
  std::vector<int> near;
  for (size_t k0 = 0; k0 < in.pos.size(); ++k0) {
    Eigen::Vector2d m = in.pos[k0];
    for (int iter = 0; iter < 50; ++iter) {
      const Eigen::Vector2d next = MeanShiftStep(in, m, near);
      bool done = (next - m).squaredNorm() < 1e-8;
      m = next;
      for (const Eigen::Vector2d& q : modes) {
        if ((q - m).squaredNorm() <= h2 / 64) {
          m = q;
          done = true;
          break;
        }
      }
      if (done) break;
    }
    size_t k = 0;
    while (k < modes.size() && (modes[k] - m).squaredNorm() > h2 / 4) ++k;
    if (k == modes.size()) modes.push_back(m);
    mode_of.push_back(static_cast<int>(k));
  }
}

// A flat kernel stalls on sparse points (a point halfway between two mouths is a mode of its
// own): a mode weighing less than a quarter of the heaviest joins the nearest mode that does
// not. Returns, per mode, the mode it ends in.
std::vector<int> JoinLightModes(const std::vector<Eigen::Vector2d>& modes,
                                const std::vector<double>& weight) {
  const double major = 0.25 * *std::max_element(weight.begin(), weight.end());
  std::vector<int> to(modes.size());
  for (size_t k = 0; k < modes.size(); ++k) {
    to[k] = static_cast<int>(k);
    if (weight[k] >= major) continue;
    double best = INFINITY;
    for (size_t j = 0; j < modes.size(); ++j) {
      const double d2 = (modes[j] - modes[k]).squaredNorm();
      if (weight[j] >= major && d2 < best) best = d2, to[k] = static_cast<int>(j);
    }
  }
  return to;
}

}  // namespace

std::vector<std::vector<int>> Tracker::SplitAtModes(std::vector<std::vector<int>> clusters) const {
  const std::array<double, 3>& radius = options_.link.mode_m;
  if (radius[0] <= 0.0 && radius[1] <= 0.0 && radius[2] <= 0.0) return clusters;
  std::vector<std::vector<int>> out;
  for (std::vector<int>& cluster : clusters) {
    std::array<double, 3> sum{0.0, 0.0, 0.0};
    Eigen::Vector2d mean(0, 0);
    for (int i : cluster) {
      for (int c = 0; c < 3; ++c) sum[c] += points_[i].probability[c];
      mean += points_[i].position_m;
    }
    mean /= static_cast<double>(cluster.size());
    const int cls = static_cast<int>(std::max_element(sum.begin(), sum.end()) - sum.begin());
    const double h = radius[cls];
    double spread2 = 0.0;
    for (int i : cluster) spread2 = std::max(spread2, (points_[i].position_m - mean).squaredNorm());
    if (h <= 0.0 || spread2 <= h * h) {
      out.push_back(std::move(cluster));
      continue;
    }
    ModeInput in;
    in.h = h;
    for (int i : cluster) {
      in.pos.push_back(points_[i].position_m);
      in.w.push_back(PointWeight(points_[i]));
      in.grid[in.CellOf(in.pos.back())].push_back(static_cast<int>(in.pos.size()) - 1);
    }
    std::vector<Eigen::Vector2d> modes;
    std::vector<int> mode_of;
    ClimbToModes(in, modes, mode_of);
    std::vector<double> weight(modes.size(), 0.0);
    for (size_t k = 0; k < mode_of.size(); ++k) weight[mode_of[k]] += in.w[k];
    const std::vector<int> to = JoinLightModes(modes, weight);
    std::vector<std::vector<int>> parts(modes.size());
    for (size_t k = 0; k < cluster.size(); ++k) parts[to[mode_of[k]]].push_back(cluster[k]);
    for (std::vector<int>& part : parts) {
      if (!part.empty()) out.push_back(std::move(part));  // in arrival order already
    }
  }
  // In the order of their earliest point (every part lists its points in arrival order).
  std::sort(out.begin(), out.end(),
            [](const std::vector<int>& a, const std::vector<int>& b) { return a[0] < b[0]; });
  return out;
}

TrackedFeature Tracker::Summarise(const std::vector<int>& cluster) const {
  TrackedFeature f;
  f.num_points = static_cast<int>(cluster.size());
  std::array<double, 3> sum{0.0, 0.0, 0.0};
  std::vector<int64_t> frames;
  f.last_seen_s = -INFINITY;
  for (int i : cluster) {
    const Point& p = points_[i];
    for (int c = 0; c < 3; ++c) sum[c] += p.probability[c];
    f.support += p.probability[static_cast<int>(p.cls)];
    frames.push_back(p.frame);
    f.last_seen_s = std::max(f.last_seen_s, p.time_s);
  }
  int best = 0;
  for (int c = 0; c < 3; ++c) {
    f.class_probability[c] = sum[c] / f.num_points;
    if (f.class_probability[c] > f.class_probability[best]) best = c;
  }
  f.cls = static_cast<FeatureClass>(best);
  std::sort(frames.begin(), frames.end());
  f.num_frames = static_cast<int>(std::unique(frames.begin(), frames.end()) - frames.begin());

  Eigen::Vector2d acc(0, 0);
  int count = 0;
  for (int i : cluster) {
    if (points_[i].cls != f.cls) continue;
    acc += points_[i].position_m;
    ++count;
  }
  if (count > 0) {
    f.position_m = acc / count;
    return f;
  }
  // No point voted for the winner on its own: weight every point by its P(winner).
  double weight = 0.0;
  for (int i : cluster) {
    const double w = points_[i].probability[best];
    acc += w * points_[i].position_m;
    weight += w;
  }
  if (weight > 0.0) {
    f.position_m = acc / weight;
  } else {
    for (int i : cluster) acc += points_[i].position_m;
    f.position_m = acc / f.num_points;
  }
  return f;
}

std::vector<int> Tracker::AssignIds(const std::vector<std::vector<int>>& clusters, double time_s) {
  const int n = static_cast<int>(clusters.size());
  std::vector<int> id(n, 0);
  // (old id, -shared points, cluster): oldest id first, then the bigger share, then the
  // cluster with the earlier first point.
  std::vector<std::tuple<int, int, int>> pairs;
  for (int c = 0; c < n; ++c) {
    std::map<int, int> shared;
    for (int i : clusters[c]) {
      if (points_[i].id != 0) ++shared[points_[i].id];
    }
    for (const auto& [old_id, count] : shared) pairs.emplace_back(old_id, -count, c);
  }
  std::sort(pairs.begin(), pairs.end());
  std::set<int> taken;
  for (const auto& [old_id, neg_count, c] : pairs) {
    if (id[c] != 0 || taken.count(old_id)) continue;
    id[c] = old_id;
    taken.insert(old_id);
  }

  // Ids that found no cluster: merged into an older one (points remain) or expired.
  std::vector<char> with_points(next_id_, 0);
  for (const Point& p : points_) with_points[p.id] = 1;
  for (auto it = states_.begin(); it != states_.end();) {
    if (taken.count(it->first)) {
      ++it;
      continue;
    }
    // A final confirmed feature without points goes to the map; an unconfirmed one is
    // dropped like a feature that never left the view.
    if (!with_points[it->first] && it->second.final && it->second.confirmed) {
      archive_[it->first] = it->second.frozen;
    }
    it = states_.erase(it);
  }

  for (int c = 0; c < n; ++c) {
    if (id[c] != 0) continue;
    // A revisit: the nearest archived final feature within the radius gives back its id.
    const TrackedFeature* best = nullptr;
    const TrackedFeature summary = Summarise(clusters[c]);
    const double r = options_.link.same_class_m[static_cast<int>(summary.cls)];
    double best_d2 = r * r;
    for (const auto& [old_id, f] : archive_) {
      const double d2 = (f.position_m - summary.position_m).squaredNorm();
      if (d2 <= best_d2 && (best == nullptr || d2 < best_d2)) {
        best = &f;
        best_d2 = d2;
      }
    }
    if (best != nullptr) {
      id[c] = best->id;
      State& s = states_[best->id];
      s.created_s = best->first_seen_s;
      s.cls = best->cls;
      s.class_since_s = best->class_since_s;
      s.confirmed = best->confirmed;  // only confirmed features are archived
      archive_.erase(best->id);
    } else {
      id[c] = next_id_++;
      State& s = states_[id[c]];
      s.created_s = time_s;
      s.cls = summary.cls;
      s.class_since_s = time_s;
    }
  }
  return id;
}

const std::vector<TrackedFeature>& Tracker::Update(
    double time_s, const Pose2& robot, const std::vector<dataset::Detection>& detections) {
  if (!std::isfinite(time_s) || time_s < last_time_s_) {
    throw Error("tracker: update time " + std::to_string(time_s) +
                " s is not finite or earlier than the last one (" + std::to_string(last_time_s_) +
                " s)");
  }
  last_time_s_ = time_s;
  ++frame_;

  // A point lives lifetime_s: it is gone once its age reaches it.
  std::erase_if(points_, [&](const Point& p) { return time_s - p.time_s >= options_.lifetime_s; });
  for (const dataset::Detection& d : detections) {
    if (!d.position_m.allFinite()) throw Error("tracker: detection with a non-finite position");
    points_.push_back(
        {robot.Apply(d.position_m), d.class_probability, d.cls, time_s, frame_, next_seq_++, 0});
  }

  // Confirmation is kept through merges and splits: the ids confirmed so far, before
  // AssignIds ends the ids that found no cluster.
  std::set<int> confirmed_ids;
  for (const auto& [id, s] : states_) {
    if (s.confirmed) confirmed_ids.insert(id);
  }
  const std::vector<std::vector<int>> clusters = SplitAtModes(Cluster());
  const std::vector<int> ids = AssignIds(clusters, time_s);
  features_.clear();
  tentative_.clear();
  for (size_t c = 0; c < clusters.size(); ++c) {
    State& s = states_.at(ids[c]);
    for (int i : clusters[c]) {
      if (confirmed_ids.count(points_[i].id)) s.confirmed = true;
      points_[i].id = ids[c];
    }
    TrackedFeature f = Summarise(clusters[c]);
    if (f.num_frames >= options_.support.min_frames && f.support >= options_.support.min_support) {
      s.confirmed = true;
    }
    f.confirmed = s.confirmed;
    f.id = ids[c];
    f.first_seen_s = s.created_s;
    if (f.cls != s.cls) {
      s.cls = f.cls;
      s.class_since_s = time_s;
    }
    f.class_since_s = s.class_since_s;
    f.in_view = InFieldOfView(options_.view, robot, f.position_m);
    if (f.in_view) {
      s.final = false;
    } else if (!s.final) {
      // It just left the view: freeze it as the paper's final estimate.
      s.final = true;
      f.final = true;
      s.frozen = f;
    }
    // A track confirmed while final reports its frozen values, now confirmed.
    s.frozen.confirmed = s.confirmed;
    (s.confirmed ? features_ : tentative_).push_back(s.final ? s.frozen : f);
  }
  const auto by_id = [](const TrackedFeature& a, const TrackedFeature& b) { return a.id < b.id; };
  std::sort(features_.begin(), features_.end(), by_id);
  std::sort(tentative_.begin(), tentative_.end(), by_id);
  return features_;
}

std::vector<TrackedFeature> Tracker::Map() const {
  std::vector<TrackedFeature> all = features_;
  for (const auto& [id, f] : archive_) all.push_back(f);
  std::sort(all.begin(), all.end(),
            [](const TrackedFeature& a, const TrackedFeature& b) { return a.id < b.id; });
  return all;
}

void Tracker::ApplyCorrection(const Pose2& new_from_old) {
  for (Point& p : points_) p.position_m = new_from_old.Apply(p.position_m);
  for (auto& [id, s] : states_) s.frozen.position_m = new_from_old.Apply(s.frozen.position_m);
  for (auto& [id, f] : archive_) f.position_m = new_from_old.Apply(f.position_m);
  for (TrackedFeature& f : features_) f.position_m = new_from_old.Apply(f.position_m);
  for (TrackedFeature& f : tentative_) f.position_m = new_from_old.Apply(f.position_m);
}

}  // namespace navfeat::infer
