#include "slam/tuning.h"

#include <utility>

#include "common/error.h"

namespace navfeat::slam {

void ApplySets(const std::vector<std::string>& sets, Options* o) {
  const std::vector<std::pair<std::string, double*>> knobs = {
      {"update_distance_m", &o->update_distance_m},
      {"update_angle_rad", &o->update_angle_rad},
      {"field_sigma_cells", &o->log_odds.field_sigma_cells},
      {"front_window_xy_m", &o->front_end.window_xy_m},
      {"front_window_yaw_rad", &o->front_end.window_yaw_rad},
      {"front_prior_weight", &o->front_end.prior_weight},
      {"front_min_score", &o->front_end.min_score},
      {"front_prior_xy", &o->front_end.prior_xy_per_m2},
      {"front_prior_yaw", &o->front_end.prior_yaw_per_rad2},
      {"front_prior_loss", &o->front_end.prior_max_score_loss},
      {"degenerate_ratio", &o->front_end.degenerate_ratio},
      {"loop_min_score", &o->loop_match.min_score},
      {"loop_window_xy_m", &o->loop_match.window_xy_m},
      {"loop_search_radius_m", &o->loop_search_radius_m},
      {"match_sigma_xy_m", &o->match_sigma_xy_m},
      {"match_sigma_yaw_rad", &o->match_sigma_yaw_rad},
      {"loop_sigma_xy_m", &o->loop_sigma_xy_m},
      {"loop_sigma_yaw_rad", &o->loop_sigma_yaw_rad},
      {"kernel_width", &o->optimizer.kernel_width},
      {"insert_range_m", &o->insert_range_m},
      {"match_range_m", &o->match_range_m},
      {"jump_distance_m", &o->jump_distance_m},
      {"jump_angle_rad", &o->jump_angle_rad},
      {"slip_yaw_factor", &o->slip_yaw_factor},
  };
  const std::vector<std::pair<std::string, int*>> int_knobs = {
      {"submap_keyframes", &o->submap_keyframes},
      {"optimize_interval_keyframes", &o->optimize_interval_keyframes},
      {"loop_max_candidates", &o->loop_max_candidates},
      {"front_candidates", &o->front_end.candidates},
      {"front_search_stride", &o->front_end.search_stride},
      {"loop_search_stride", &o->loop_match.search_stride},
  };
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    const std::string name = s.substr(0, eq);
    bool found = false;
    try {
      for (const auto& [n, p] : knobs) {
        if (n == name && eq != std::string::npos) *p = std::stod(s.substr(eq + 1)), found = true;
      }
      for (const auto& [n, p] : int_knobs) {
        if (n == name && eq != std::string::npos) *p = std::stoi(s.substr(eq + 1)), found = true;
      }
    } catch (const std::exception&) {
      found = false;
    }
    if (!found) {
      std::string all;
      for (const auto& k : knobs) all += " " + k.first;
      for (const auto& k : int_knobs) all += " " + k.first;
      throw common::Error("--set " + s + ": expected NAME=NUMBER with NAME one of" + all);
    }
  }
}

std::vector<std::string> SplitSets(const std::string& list) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start < list.size()) {
    size_t end = list.find(',', start);
    if (end == std::string::npos) end = list.size();
    if (end > start) out.push_back(list.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace navfeat::slam
