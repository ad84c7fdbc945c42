#include "infer/alignment.h"

#include "common/error.h"

namespace navfeat::infer {

Alignment ParseAlignment(const std::string& text) {
  if (text == "local") return Alignment::kLocal;
  if (text == "global") return Alignment::kGlobal;
  throw common::Error("alignment \"" + text + "\": expected local or global");
}

const char* ToString(Alignment a) { return a == Alignment::kLocal ? "local" : "global"; }

LocalAlignment::LocalAlignment(std::vector<Pose2> slam_map, std::vector<Pose2> true_world)
    : slam_map_(std::move(slam_map)), true_world_(std::move(true_world)) {
  if (slam_map_.empty() || slam_map_.size() != true_world_.size()) {
    throw common::Error("LocalAlignment: " + std::to_string(slam_map_.size()) + " SLAM poses for " +
                        std::to_string(true_world_.size()) +
                        " true poses (expected as many, at least one)");
  }
}

// Linear: a run has a few thousand scans and is scored once, for ~100 features.
size_t LocalAlignment::Nearest(const std::vector<Pose2>& poses, const Eigen::Vector2d& p) {
  size_t best = 0;
  double best_d2 = INFINITY;
  for (size_t i = 0; i < poses.size(); ++i) {
    const double d2 = (poses[i].translation() - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

Pose2 LocalAlignment::WorldFromMapAt(const Eigen::Vector2d& p_map) const {
  const size_t i = Nearest(slam_map_, p_map);
  return true_world_[i] * slam_map_[i].Inverse();
}

Pose2 LocalAlignment::MapFromWorldAt(const Eigen::Vector2d& p_world) const {
  const size_t i = Nearest(true_world_, p_world);
  return slam_map_[i] * true_world_[i].Inverse();
}

}  // namespace navfeat::infer
