// The outputs of `navfeat run`: the tracked features scored against the labels, the
// feature map as JSON (format in docs/runtime.md) and the run's PNG.
//
// Scoring rule (the paper's: the closest ground-truth point to every predicted feature, at
// most 0.5 m): infer/match.h's MatchGreedy, the one rule of every score, over the tracked
// features (probability = their class's mean P, ties: lower id) and the counted labels:
// those in the detector's field of view and in sight at some detector frame
// (RunResult::label_in_view, LabelInSight). A matched feature is a true positive, an
// unmatched one a false positive (×), an unmatched counted label a false negative (○).
// Labels the robot never saw (behind walls included) take no part: they are no misses, and
// a feature on one is a false positive, as in Experiments Two / Three (eval/map_score.h).
//
// Frames: labels are in the world frame; they are moved into the SLAM map frame before
// matching, by default per place with the local alignment of infer/alignment.h (a label
// sits where the SLAM map drew its door, drift or not), with Alignment::kGlobal by
// world_from_map.Inverse(). The PNG shows the SLAM map (north up, one
// pixel per map cell, scaled), the SLAM trajectory, and the features: closed-room green,
// open-room blue, corridor purple.
#ifndef NAVFEAT_INFER_FEATURE_MAP_H_
#define NAVFEAT_INFER_FEATURE_MAP_H_

#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "infer/alignment.h"
#include "infer/match.h"
#include "infer/pipeline.h"
#include "infer/tracker.h"

namespace navfeat::infer {

struct LabelPoint {
  FeatureClass cls = FeatureClass::kClosedRoom;
  Eigen::Vector2d position_m{0, 0};  // SLAM map frame
  bool counted = true;               // a miss counts (it was in view)
  std::string id;
};

struct FeatureMatch {
  std::vector<int> label_of_feature;    // per feature, -1 if none
  std::vector<int> feature_of_label;    // per label, -1 if none
  std::array<int, 3> tp{}, fp{}, fn{};  // per class
  int total_tp() const { return tp[0] + tp[1] + tp[2]; }
  int total_fp() const { return fp[0] + fp[1] + fp[2]; }
  int total_fn() const { return fn[0] + fn[1] + fn[2]; }
};

// The local alignment of a simulated run: its final SLAM trajectory against its true one
// (one pose each per scan). Throws Error if the run has no true trajectory of that length.
LocalAlignment LocalAlignmentOf(const RunResult& run);

// The labels of a simulated run in its SLAM map frame, `counted` from label_in_view.
std::vector<LabelPoint> LabelsInMapFrame(const RunResult& run,
                                         Alignment alignment = Alignment::kLocal);

// A matching between subsets as a FeatureMatch of the whole lists: detection d of `matching`
// is feature feature_index[d] of num_features, its label l is label label_index[l] of
// num_labels; tp / fp / fn from `counts`. Throws common::Error if an index is outside its list.
FeatureMatch FeatureMatchOf(const Matching& matching, const ClassCounts& counts,
                            const std::vector<int>& feature_index,
                            const std::vector<int>& label_index, size_t num_features,
                            size_t num_labels);

FeatureMatch MatchFeatures(const std::vector<TrackedFeature>& features,
                           const std::vector<LabelPoint>& labels, double radius_m = 0.5);

// BGR of a class: closed-room green, open-room blue, corridor purple.
cv::Scalar ClassColor(FeatureClass cls);

// The JSON document of a run (docs/runtime.md); `match` and `labels` may be null.
std::string FeatureMapJson(const RunResult& run, const std::vector<LabelPoint>* labels,
                           const FeatureMatch* match);
// The same document before it is written, for a command to add its own keys (navfeat
// detect).
nlohmann::ordered_json FeatureMapDocument(const RunResult& run,
                                          const std::vector<LabelPoint>* labels,
                                          const FeatureMatch* match);

// The PNG image (BGR) of a run; `labels` / `match` may be null (no ×, ○). Trajectory steps
// longer than `max_step_m` are not drawn (navfeat detect's walk jumps between graph parts).
cv::Mat RenderRun(const RunResult& run, const std::vector<LabelPoint>* labels,
                  const FeatureMatch* match, int scale = 2, double max_step_m = INFINITY);

}  // namespace navfeat::infer

#endif  // NAVFEAT_INFER_FEATURE_MAP_H_
