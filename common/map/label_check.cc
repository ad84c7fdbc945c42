#include "common/map/label_check.h"

#include <cmath>
#include <map>
#include <sstream>

namespace navfeat::common::map {
namespace {

std::string Fmt(const Eigen::Vector2d& p) {
  std::ostringstream o;
  o.precision(3);
  o << std::fixed << "(" << p.x() << ", " << p.y() << ")";
  return o.str();
}

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool OnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

bool InsideExtent(const OccupancyGrid& g, const Eigen::Vector2d& p) {
  const Eigen::Vector2d q = g.WorldToGrid(p);
  return q.x() >= 0 && q.y() >= 0 && q.x() <= g.width() && q.y() <= g.height();
}

}  // namespace

double NearestOccupiedM(const OccupancyGrid& g, const Eigen::Vector2d& p, double radius_m) {
  const Eigen::Vector2i c = g.WorldToCell(p);
  const int r = static_cast<int>(std::ceil(radius_m / g.resolution_m())) + 1;
  double best = INFINITY;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const int ix = c.x() + dx, iy = c.y() + dy;
      if (!g.Contains(ix, iy) || !g.IsOccupied(ix, iy)) continue;
      // Distance to the cell's square, not its centre: a jamb lies on the wall's face.
      const Eigen::Vector2d q = g.WorldToGrid(p);
      const double ex = std::max({ix - q.x(), 0.0, q.x() - (ix + 1)});
      const double ey = std::max({iy - q.y(), 0.0, q.y() - (iy + 1)});
      best = std::min(best, std::hypot(ex, ey) * g.resolution_m());
    }
  }
  return best <= radius_m ? best : INFINITY;
}

bool SegmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  const double d1 = Cross(c, d, a), d2 = Cross(c, d, b);
  const double d3 = Cross(a, b, c), d4 = Cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  return (d1 == 0 && OnSegment(c, d, a)) || (d2 == 0 && OnSegment(c, d, b)) ||
         (d3 == 0 && OnSegment(a, b, c)) || (d4 == 0 && OnSegment(a, b, d));
}

bool IsSimplePolygon(const std::vector<Eigen::Vector2d>& poly) {
  const size_t n = poly.size();
  if (n < 3) return false;
  for (size_t i = 0; i < n; ++i) {
    if (poly[i] == poly[(i + 1) % n]) return false;  // zero-length edge
  }
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      const Eigen::Vector2d &a = poly[i], &b = poly[(i + 1) % n];
      const Eigen::Vector2d &c = poly[j], &d = poly[(j + 1) % n];
      if (!adjacent) {
        if (SegmentsIntersect(a, b, c, d)) return false;
      } else {
        // Adjacent edges share one vertex; they must not fold back onto each other.
        const Eigen::Vector2d& shared = (j == i + 1) ? b : a;
        const Eigen::Vector2d& p = (j == i + 1) ? a : b;
        const Eigen::Vector2d& q = (j == i + 1) ? d : c;
        if (Cross(shared, p, q) == 0 && (p - shared).dot(q - shared) > 0) return false;
      }
    }
  }
  return true;
}

std::vector<std::string> CheckLabels(const OccupancyGrid& g, const MapLabels& labels,
                                     const CheckOptions& opt) {
  std::vector<std::string> out;
  std::map<std::string, size_t> first_index;
  std::map<std::string, int> corridors_per_intersection;
  for (size_t i = 0; i < labels.features.size(); ++i) {
    const Feature& f = labels.features[i];
    const std::string who = "feature '" + f.id + "' (" + ToString(f.cls) + ")";
    auto fail = [&](const std::string& what) { out.push_back(who + ": " + what); };
    if (auto [it, fresh] = first_index.emplace(f.id, i); !fresh) {
      fail("duplicate id (features[" + std::to_string(it->second) + "] and features[" +
           std::to_string(i) + "])");
    }
    if (f.cls == FeatureClass::kCorridor) {
      if (f.intersection.empty()) fail("names no intersection");
      ++corridors_per_intersection[f.intersection];
    }
    const Eigen::Vector2i cell = g.WorldToCell(f.position_m);
    if (!g.Contains(cell.x(), cell.y())) {
      fail("position " + Fmt(f.position_m) + " is outside the map");
      continue;
    }
    const bool occupied = g.IsOccupied(cell.x(), cell.y());
    if (f.cls == FeatureClass::kCorridor) {
      if (!g.IsFree(cell.x(), cell.y())) {
        fail("position " + Fmt(f.position_m) + " is not on free space (cell value " +
             std::to_string(g.at(cell.x(), cell.y())) + ")");
      }
      continue;
    }
    if (!f.door) {
      fail("has no door geometry (jamb_a, jamb_b)");
      if (occupied) fail("position " + Fmt(f.position_m) + " is inside a wall");
      continue;
    }
    const Doorway& d = *f.door;
    if (occupied && !d.panel_in_map) {
      fail("position " + Fmt(f.position_m) +
           " is inside a wall (set door.panel_in_map if a door panel is drawn there)");
    }
    const double w = d.width_m();
    if (w < opt.min_door_width_m || w > opt.max_door_width_m) {
      std::ostringstream o;
      o.precision(2);
      o << std::fixed << "doorway width " << w << " m is implausible (expected "
        << opt.min_door_width_m << ".." << opt.max_door_width_m << " m)";
      fail(o.str());
    }
    const Eigen::Vector2d mid = 0.5 * (d.jamb_a_m + d.jamb_b_m);
    if ((f.position_m - mid).norm() > opt.position_tolerance_m) {
      fail("position " + Fmt(f.position_m) + " is not the jambs' midpoint " + Fmt(mid));
    }
    for (const auto& [name, p] : {std::pair{"jamb_a", d.jamb_a_m}, {"jamb_b", d.jamb_b_m}}) {
      if (!InsideExtent(g, p)) {
        fail(std::string(name) + " " + Fmt(p) + " is outside the map");
      } else if (!std::isfinite(NearestOccupiedM(g, p, opt.jamb_wall_radius_m))) {
        std::ostringstream o;
        o << name << " " << Fmt(p) << " has no wall within " << opt.jamb_wall_radius_m << " m";
        fail(o.str());
      }
    }
  }
  for (const Feature& f : labels.features) {
    if (f.cls != FeatureClass::kCorridor || f.intersection.empty()) continue;
    if (corridors_per_intersection[f.intersection] < 2) {
      out.push_back("feature '" + f.id + "' (corridor): intersection '" + f.intersection +
                    "' has no other corridor label (an intersection joins 2 or more branches)");
    }
  }
  for (size_t i = 0; i < labels.regions.size(); ++i) {
    const SplitRegion& r = labels.regions[i];
    const std::string who =
        "region " + std::to_string(i) + " (" + std::string(ToString(r.split)) + ")";
    if (r.polygon_m.size() < 3) {
      out.push_back(who + ": polygon has " + std::to_string(r.polygon_m.size()) +
                    " vertices (expected at least 3)");
      continue;
    }
    if (!IsSimplePolygon(r.polygon_m)) out.push_back(who + ": polygon intersects itself");
    for (size_t k = 0; k < r.polygon_m.size(); ++k) {
      if (!InsideExtent(g, r.polygon_m[k])) {
        out.push_back(who + ": vertex " + std::to_string(k) + " " + Fmt(r.polygon_m[k]) +
                      " is outside the map");
      }
    }
  }
  return out;
}

LabelCounts CountLabels(const MapLabels& labels) {
  LabelCounts counts{};
  for (const Feature& f : labels.features) {
    const std::optional<Split> s = labels.SplitAt(f.position_m);
    counts[s ? static_cast<int>(*s) : kNoSplit][static_cast<int>(f.cls)]++;
  }
  return counts;
}

}  // namespace navfeat::common::map
