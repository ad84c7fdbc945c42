// Doors from the raw scan (classical.h): split-and-merge wall segments, then door-wide gaps
// between collinear neighbours, open (beams pass) or closed (a set-back panel segment).
#include <algorithm>
#include <cmath>

#include "infer/eval/classical.h"

namespace navfeat::infer::eval {
namespace {

double PointLineDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double n = d.norm();
  if (n < 1e-12) return (p - a).norm();
  return std::abs(d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x())) / n;
}

// Recursive split of hits[lo..hi] (inclusive) at the farthest point from the chord.
void Split(const std::vector<std::pair<int, Eigen::Vector2d>>& hits, int lo, int hi,
           const ScanDoorOptions& o, std::vector<std::pair<int, int>>& out) {
  if (hi - lo + 1 < o.min_points) return;
  int worst = -1;
  double worst_d = 0.0;
  for (int k = lo + 1; k < hi; ++k) {
    const double d = PointLineDistance(hits[k].second, hits[lo].second, hits[hi].second);
    if (d > worst_d) {
      worst_d = d;
      worst = k;
    }
  }
  if (worst >= 0 && worst_d > o.split_tolerance_m) {
    Split(hits, lo, worst, o, out);
    Split(hits, worst, hi, o, out);
    return;
  }
  out.push_back({lo, hi});
}

double Angle(const Eigen::Vector2d& d) { return std::atan2(d.y(), d.x()); }
double AngleDiff(double a, double b) {
  double d = std::fmod(std::abs(a - b), M_PI);  // lines: direction modulo 180°
  return std::min(d, M_PI - d);
}

}  // namespace

std::vector<std::pair<int, Eigen::Vector2d>> ScanHits(const dataset::LaserScan& scan,
                                                      double max_range_m) {
  std::vector<std::pair<int, Eigen::Vector2d>> out;
  const double c = std::cos(scan.sensor_pose.z()), s = std::sin(scan.sensor_pose.z());
  for (size_t k = 0; k < scan.ranges_m.size(); ++k) {
    const float r = scan.ranges_m[k];
    if (!std::isfinite(r) || r < scan.range_min_m || r >= scan.range_max_m || r > max_range_m) {
      continue;
    }
    const Eigen::Vector2d p_s(r * std::cos(scan.angles_rad[k]), r * std::sin(scan.angles_rad[k]));
    out.push_back(
        {static_cast<int>(k), Eigen::Vector2d(scan.sensor_pose.x() + c * p_s.x() - s * p_s.y(),
                                              scan.sensor_pose.y() + s * p_s.x() + c * p_s.y())});
  }
  return out;
}

std::vector<WallSegment> FitWallSegments(const std::vector<std::pair<int, Eigen::Vector2d>>& hits,
                                         const ScanDoorOptions& options) {
  std::vector<WallSegment> out;
  size_t start = 0;
  for (size_t k = 1; k <= hits.size(); ++k) {
    // A run ends at a jump between neighbours (an edge of an object or a gap).
    if (k < hits.size() &&
        (hits[k].second - hits[k - 1].second).norm() <= options.max_point_gap_m) {
      continue;
    }
    std::vector<std::pair<int, int>> split;
    Split(hits, static_cast<int>(start), static_cast<int>(k) - 1, options, split);
    // Merge step: splitting at noisy points over-segments walls near the sensor; neighbours
    // whose points all lie within the tolerance of the joint chord are one wall again.
    std::vector<std::pair<int, int>> pieces;
    for (const auto& piece : split) {
      if (!pieces.empty()) {
        const int lo = pieces.back().first, hi = piece.second;
        bool fits = true;
        for (int q = lo + 1; q < hi && fits; ++q) {
          fits = PointLineDistance(hits[q].second, hits[lo].second, hits[hi].second) <=
                 options.split_tolerance_m;
        }
        if (fits) {
          pieces.back().second = hi;
          continue;
        }
      }
      pieces.push_back(piece);
    }
    for (const auto& [lo, hi] : pieces) {
      WallSegment s;
      s.a = hits[lo].second;
      s.b = hits[hi].second;
      s.first_beam = hits[lo].first;
      s.last_beam = hits[hi].first;
      out.push_back(s);
    }
    start = k;
  }
  return out;
}

std::vector<ClassicalHit> DetectDoorsInScan(const dataset::LaserScan& scan,
                                            const ScanDoorOptions& o) {
  const auto hits = ScanHits(scan, o.max_range_m);
  const std::vector<WallSegment> segs = FitWallSegments(hits, o);
  std::vector<ClassicalHit> out;
  // The robot (sensor) side of a wall line: its far side is "behind the wall".
  const Eigen::Vector2d eye(scan.sensor_pose.x(), scan.sensor_pose.y());
  for (size_t i = 0; i < segs.size(); ++i) {
    const WallSegment& a = segs[i];
    if (a.length_m() < o.min_segment_m) continue;
    const Eigen::Vector2d dir = (a.b - a.a).normalized();
    Eigen::Vector2d normal(-dir.y(), dir.x());
    if (normal.dot(a.a - eye) < 0) normal = -normal;  // pointing away from the robot
    // The next flanking wall segment on the same line, within a door width and a bit.
    for (size_t j = i + 1; j < segs.size() && j <= i + 12; ++j) {
      const WallSegment& c = segs[j];
      if (c.length_m() < o.min_segment_m) continue;
      if (AngleDiff(Angle(c.b - c.a), Angle(dir)) > o.parallel_tolerance_rad) continue;
      const double off_a = normal.dot(c.a - a.a), off_b = normal.dot(c.b - a.a);
      if (std::abs(off_a) > o.collinear_tolerance_m || std::abs(off_b) > o.collinear_tolerance_m) {
        continue;
      }
      // The gap along the line between a's end and c's start.
      const double along = dir.dot(c.a - a.b);
      if (along < o.min_door_m - 0.1) continue;  // the same wall, split
      if (along > o.max_door_m + 0.1) break;     // further ones are further still
      const Eigen::Vector2d mid = 0.5 * (a.b + c.a);
      // What the beams in the gap saw: set back a little (panel) or far (open).
      int n_gap = 0, n_far = 0;
      double depth_sum = 0.0;
      int n_panel = 0;
      for (const auto& [beam, p] : hits) {
        if (beam <= a.last_beam || beam >= c.first_beam) continue;
        const double t = dir.dot(p - a.b);
        if (t < 0.02 || t > along - 0.02) continue;  // not in front of the gap
        ++n_gap;
        const double depth = normal.dot(p - a.a);
        if (depth >= o.closed_min_depth_m && depth <= o.closed_max_depth_m) {
          depth_sum += depth;
          ++n_panel;
        } else if (depth >= o.open_min_depth_m) {
          ++n_far;
        }
      }
      const int beams_between = c.first_beam - a.last_beam - 1;
      const int n_nohit = beams_between - n_gap;  // max range / outside max_range_m: open
      const double width_fit =
          1.0 - std::clamp(std::abs(along - 0.95) / (o.max_door_m - 0.95 + 0.1), 0.0, 1.0);
      if (n_panel >= 4 && n_panel >= 0.7 * std::max(1, n_gap)) {
        const double depth = depth_sum / n_panel;
        out.push_back({FeatureClass::kClosedRoom,
                       static_cast<float>(0.5 + 0.5 * width_fit * std::min(1.0, n_panel / 10.0)),
                       mid + normal * depth});
      } else if (n_far + n_nohit >= 2 && n_far + n_nohit >= 0.7 * std::max(1, beams_between)) {
        out.push_back({FeatureClass::kOpenRoom, static_cast<float>(0.5 + 0.5 * width_fit),
                       mid + normal * o.wall_half_thickness_m});
      }
      break;  // only the nearest collinear neighbour forms a gap with a
    }
  }
  return out;
}

}  // namespace navfeat::infer::eval
