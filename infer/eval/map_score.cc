#include "infer/eval/map_score.h"

#include "common/error.h"

namespace navfeat::infer::eval {

std::vector<ScoredPoint> TrackedToWorld(const std::vector<TrackedFeature>& features,
                                        const Pose2& world_from_map, bool only_final) {
  return TrackedToWorld(
      features, [&](const Eigen::Vector2d&) { return world_from_map; }, only_final);
}

std::vector<ScoredPoint> TrackedToWorld(
    const std::vector<TrackedFeature>& features,
    const std::function<Pose2(const Eigen::Vector2d& p_map)>& world_from_map_at, bool only_final) {
  std::vector<ScoredPoint> out;
  for (const TrackedFeature& f : features) {
    if (only_final && !f.final) continue;
    out.push_back({f.cls, static_cast<float>(f.class_probability[static_cast<int>(f.cls)]),
                   world_from_map_at(f.position_m).Apply(f.position_m)});
  }
  return out;
}

MapScore ScoreMap(const std::vector<ScoredPoint>& features_world,
                  const common::map::MapLabels& labels, const std::vector<bool>& label_in_view,
                  const MapScoreOptions& options) {
  if (!label_in_view.empty() && label_in_view.size() != labels.features.size()) {
    throw common::Error("ScoreMap: " + std::to_string(label_in_view.size()) +
                        " in-view flags for " + std::to_string(labels.features.size()) + " labels");
  }
  MapScore s;
  auto in_split = [&](const Eigen::Vector2d& p) {
    return !options.split || labels.SplitAt(p) == options.split;
  };
  for (size_t i = 0; i < labels.features.size(); ++i) {
    const common::map::Feature& f = labels.features[i];
    if (!label_in_view.empty() && !label_in_view[i]) continue;
    if (!in_split(f.position_m)) continue;
    s.labels.push_back({f.cls, 1.0f, f.position_m});
    s.label_index.push_back(static_cast<int>(i));
  }
  for (size_t i = 0; i < features_world.size(); ++i) {
    if (!in_split(features_world[i].position_m)) continue;
    s.features.push_back(features_world[i]);
    s.feature_index.push_back(static_cast<int>(i));
  }
  s.matching = MatchGreedy(s.features, s.labels, options.match);
  s.counts = CountMatches(s.features, s.labels, s.matching);
  return s;
}

FeatureMatch ToFeatureMatch(const MapScore& score, size_t num_features, size_t num_labels) {
  return FeatureMatchOf(score.matching, score.counts, score.feature_index, score.label_index,
                        num_features, num_labels);
}

}  // namespace navfeat::infer::eval
