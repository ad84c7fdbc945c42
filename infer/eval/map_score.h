// Experiments Two and Three (Nikdel & Vaughan, Tables IV and V): scoring the sparse map of
// tracked features of one run against the map's labels.
//
// Rule (docs/benchmarks.md): the tracked features of the run's end (Tracker::Map(): the
// features frozen when they left the field of view, plus those still live when the run
// ended) are taken to the labels' (world) frame and matched to the labels with match.h's
// rule (0.5 m, one-to-one, greedy by the feature's P(class), same class). Counted labels:
// those that were in the field of view at some detector frame of the run (the robot cannot
// report what it never saw) and, with a split given, lie in that split's region; counted
// features: those in that region (a feature on the boundary belongs to the region its
// position is in). Precision, recall and F1 are per run; over runs their mean ± std
// (report.h).
//
// Frames: tracked features are in the SLAM map frame and are taken to the labels' (world)
// frame, by default with the local alignment of infer/alignment.h (the nearest scan's
// world_from_map, so that SLAM drift is not scored as detection error), or with
// Alignment::kGlobal by the one world_from_map of the SLAM origin, p_world =
// world_from_map.Apply(p_map) (slam/pose2.h).
#ifndef NAVFEAT_INFER_EVAL_MAP_SCORE_H_
#define NAVFEAT_INFER_EVAL_MAP_SCORE_H_

#include <functional>
#include <optional>
#include <vector>

#include "common/map/labels.h"
#include "infer/alignment.h"
#include "infer/feature_map.h"
#include "infer/match.h"
#include "infer/tracker.h"
#include "slam/pose2.h"

namespace navfeat::infer::eval {

struct MapScoreOptions {
  MatchOptions match;
  std::optional<common::map::Split> split;  // none: every label / feature
  bool only_final = false;  // true: only features that left the view (Experiment Two strict)
  Alignment alignment = Alignment::kLocal;  // how features reach the world frame
  // Closed rooms on plain walls (wall_score.h): wall and features this far from every label.
  double plain_wall_margin_m = 1.0;
};

// Tracked features as match.h points in the world frame, P = the mean P(class) of the
// feature's class.
std::vector<ScoredPoint> TrackedToWorld(const std::vector<TrackedFeature>& features,
                                        const Pose2& world_from_map, bool only_final = false);
// The same with a world_from_map per place (LocalAlignment::WorldFromMapAt).
std::vector<ScoredPoint> TrackedToWorld(
    const std::vector<TrackedFeature>& features,
    const std::function<Pose2(const Eigen::Vector2d& p_map)>& world_from_map_at,
    bool only_final = false);

struct MapScore {
  ClassCounts counts{};
  std::vector<ScoredPoint> features;  // the counted ones (world frame)
  std::vector<ScoredPoint> labels;    // the counted ones (world frame)
  Matching matching;                  // between those two
  std::vector<int> feature_index;     // per counted feature, its index in features_world
  std::vector<int> label_index;       // per counted label, its index in labels.features
};

// `label_in_view[i]` for labels.features[i] (empty: every label counts).
MapScore ScoreMap(const std::vector<ScoredPoint>& features_world,
                  const common::map::MapLabels& labels, const std::vector<bool>& label_in_view,
                  const MapScoreOptions& options = {});

// The score in the form infer/feature_map.h's writers draw and list (features.json's
// `score`, × and ○ in the PNG): per feature of features_world its matched label's index in
// labels.features (-1: none; also for features outside the split), per label its feature,
// and the counts. `num_features` / `num_labels`: the sizes of those two lists.
FeatureMatch ToFeatureMatch(const MapScore& score, size_t num_features, size_t num_labels);

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_MAP_SCORE_H_
