#include "slam/trajectory_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::slam {

namespace {

// Splits into lines, skipping '#' comments and blank lines; calls f(line_number, fields).
template <typename F>
void ForEachLine(const std::string& text, F&& f) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    f(n, line);
  }
}

std::vector<double> Numbers(const std::string& line, size_t count, const std::string& name, int n,
                            const char* layout) {
  std::istringstream in(line);
  std::vector<double> v;
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0' || !std::isfinite(x)) {
      throw common::FileError(name, "line " + std::to_string(n),
                              "expected a number, got '" + tok + "' (layout: " + layout + ")");
    }
    v.push_back(x);
  }
  if (v.size() != count) {
    throw common::FileError(name, "line " + std::to_string(n),
                            "expected " + std::to_string(count) + " fields (" + layout + "), got " +
                                std::to_string(v.size()));
  }
  return v;
}

}  // namespace

std::string FormatTrajectory(const std::vector<TrajectoryPoint>& trajectory) {
  std::string out =
      "# navfeat slam trajectory: robot pose per scan in the SLAM map frame\n"
      "# time_s x_m y_m yaw_rad keyframe\n";
  char buf[128];
  for (const TrajectoryPoint& p : trajectory) {
    std::snprintf(buf, sizeof(buf), "%.6f %.6f %.6f %.6f %d\n", p.time_s, p.pose.x_m, p.pose.y_m,
                  p.pose.yaw_rad, p.keyframe ? 1 : 0);
    out += buf;
  }
  return out;
}

void WriteTrajectory(const std::string& path, const std::vector<TrajectoryPoint>& trajectory) {
  common::WriteFileAtomically(path, FormatTrajectory(trajectory));
}

std::vector<TrajectoryPoint> ParseTrajectory(const std::string& text, const std::string& name) {
  std::vector<TrajectoryPoint> out;
  ForEachLine(text, [&](int n, const std::string& line) {
    const auto v = Numbers(line, 5, name, n, "time_s x_m y_m yaw_rad keyframe");
    out.push_back({v[0], Pose2(v[1], v[2], v[3]), v[4] != 0});
  });
  return out;
}

std::vector<TrajectoryPoint> ReadTrajectory(const std::string& path) {
  return ParseTrajectory(common::ReadFile(path), path);
}

std::vector<Relation> ParseRelations(const std::string& text, const std::string& name) {
  std::vector<Relation> out;
  ForEachLine(text, [&](int n, const std::string& line) {
    const auto v = Numbers(line, 8, name, n, "t1 t2 dx dy dz droll dpitch dyaw");
    out.push_back({v[0], v[1], Pose2(v[2], v[3], v[7])});
  });
  return out;
}

std::vector<Relation> ReadRelations(const std::string& path) {
  return ParseRelations(common::ReadFile(path), path);
}

RelationStats EvaluateRelations(const std::vector<TrajectoryPoint>& trajectory,
                                const std::vector<Relation>& relations, double max_time_gap_s,
                                double long_relation_s) {
  std::vector<TrajectoryPoint> sorted = trajectory;
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  auto find = [&](double t) -> const TrajectoryPoint* {
    auto it = std::lower_bound(sorted.begin(), sorted.end(), t,
                               [](const TrajectoryPoint& p, double x) { return p.time_s < x; });
    const TrajectoryPoint* best = nullptr;
    if (it != sorted.end()) best = &*it;
    if (it != sorted.begin() && (!best || t - (it - 1)->time_s < best->time_s - t))
      best = &*(it - 1);
    if (best && std::abs(best->time_s - t) <= max_time_gap_s) return best;
    return nullptr;
  };
  RelationStats s;
  s.relations = static_cast<int>(relations.size());
  std::vector<double> et, er;
  double short_t = 0, short_r = 0, long_t = 0, long_r = 0;
  for (const Relation& r : relations) {
    const TrajectoryPoint* a = find(r.t1_s);
    const TrajectoryPoint* b = find(r.t2_s);
    if (!a || !b) continue;
    const Pose2 e = r.delta.Inverse() * a->pose.Between(b->pose);
    et.push_back(e.translation().norm());
    er.push_back(std::abs(e.yaw_rad));
    if (std::abs(r.t2_s - r.t1_s) < long_relation_s) {
      ++s.short_used;
      short_t += et.back();
      short_r += er.back();
    } else {
      long_t += et.back();
      long_r += er.back();
    }
  }
  s.used = static_cast<int>(et.size());
  auto mean_std = [](const std::vector<double>& v, double* mean, double* sd) {
    if (v.empty()) return;
    double m = 0;
    for (double x : v) m += x;
    m /= v.size();
    double q = 0;
    for (double x : v) q += (x - m) * (x - m);
    *mean = m;
    *sd = std::sqrt(q / v.size());
  };
  mean_std(et, &s.trans_mean_m, &s.trans_std_m);
  mean_std(er, &s.rot_mean_rad, &s.rot_std_rad);
  // Nearest-rank quantiles: the q-quantile is the ceil(q n)-th smallest value.
  auto quantiles = [](std::vector<double> v, double* median, double* p90, double* max) {
    if (v.empty()) return;
    std::sort(v.begin(), v.end());
    auto rank = [&](double q) {
      const size_t k = static_cast<size_t>(std::ceil(q * v.size()));
      return v[std::clamp<size_t>(k, 1, v.size()) - 1];
    };
    *median = rank(0.5);
    *p90 = rank(0.9);
    *max = v.back();
  };
  quantiles(et, &s.trans_median_m, &s.trans_p90_m, &s.trans_max_m);
  quantiles(er, &s.rot_median_rad, &s.rot_p90_rad, &s.rot_max_rad);
  if (s.short_used > 0) {
    s.short_trans_mean_m = short_t / s.short_used;
    s.short_rot_mean_rad = short_r / s.short_used;
  }
  if (s.used > s.short_used) {
    s.long_trans_mean_m = long_t / (s.used - s.short_used);
    s.long_rot_mean_rad = long_r / (s.used - s.short_used);
  }
  return s;
}

}  // namespace navfeat::slam
