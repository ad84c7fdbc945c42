#include "slam/sim_truth.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::slam {

using nlohmann::json;

std::vector<TrajectoryPoint> ParseRunTruth(const std::string& text, const std::string& name) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw common::FileError(name, "", std::string("expected JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("frames") || !j["frames"].is_array()) {
    throw common::FileError(name, "key 'frames'", "expected an array of frames");
  }
  std::vector<TrajectoryPoint> out;
  const json& frames = j["frames"];
  for (size_t i = 0; i < frames.size(); ++i) {
    const json& f = frames[i];
    const std::string where = "frames[" + std::to_string(i) + "]";
    if (!f.is_object() || !f.contains("t") || !f["t"].is_number() || !f.contains("true") ||
        !f["true"].is_array() || f["true"].size() != 3) {
      throw common::FileError(name, where, "expected \"t\": number and \"true\": [x, y, yaw]");
    }
    for (const json& v : f["true"]) {
      if (!v.is_number()) throw common::FileError(name, where, "expected numbers in \"true\"");
    }
    out.push_back(
        {f["t"].get<double>(),
         Pose2(f["true"][0].get<double>(), f["true"][1].get<double>(), f["true"][2].get<double>()),
         false});
  }
  if (out.empty()) throw common::FileError(name, "key 'frames'", "expected at least one frame");
  return out;
}

std::vector<TrajectoryPoint> ReadRunTruth(const std::string& run_json_path) {
  return ParseRunTruth(common::ReadFile(run_json_path), run_json_path);
}

AteStats ComputeAte(const std::vector<TrajectoryPoint>& estimate,
                    const std::vector<TrajectoryPoint>& truth, const Pose2& world_from_map) {
  AteStats s;
  std::vector<double> errors;
  size_t j = 0;  // both are in time order: one merge pass
  for (const TrajectoryPoint& e : estimate) {
    while (j + 1 < truth.size() && truth[j + 1].time_s <= e.time_s + 0.005) ++j;
    if (j >= truth.size() || std::abs(truth[j].time_s - e.time_s) > 0.005) continue;
    errors.push_back(
        ((world_from_map * e.pose).translation() - truth[j].pose.translation()).norm());
  }
  s.matched = static_cast<int>(errors.size());
  if (errors.empty()) return s;
  s.final_m = errors.back();
  double sq = 0;
  for (double d : errors) {
    sq += d * d;
    s.mean_m += d;
  }
  s.rms_m = std::sqrt(sq / errors.size());
  s.mean_m /= errors.size();
  std::sort(errors.begin(), errors.end());
  s.median_m = errors[(errors.size() - 1) / 2];
  s.max_m = errors.back();
  return s;
}

std::vector<Relation> MakeTruthRelations(const std::vector<TrajectoryPoint>& truth,
                                         const TruthRelationOptions& o) {
  std::vector<Relation> out;
  const size_t n = truth.size();
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    k = std::max(k, i + 1);
    // (1e-9: timestamps written with rounding must not skip a scan.)
    while (k < n && truth[k].time_s - truth[i].time_s < o.short_dt_s - 1e-9) ++k;
    if (k < n) {
      out.push_back({truth[i].time_s, truth[k].time_s, truth[i].pose.Between(truth[k].pose)});
    }
  }
  for (size_t i = 0; i < n; i += std::max(1, o.loop_stride)) {
    for (size_t m = i + 1; m < n; ++m) {
      if (truth[m].time_s - truth[i].time_s < o.loop_min_dt_s - 1e-9) continue;
      if ((truth[m].pose.translation() - truth[i].pose.translation()).norm() <= o.loop_max_dist_m) {
        out.push_back({truth[i].time_s, truth[m].time_s, truth[i].pose.Between(truth[m].pose)});
        break;
      }
    }
  }
  return out;
}

}  // namespace navfeat::slam
