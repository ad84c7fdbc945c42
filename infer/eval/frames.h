// Experiment One (Nikdel & Vaughan, Table III): frame-level precision / recall / F1 of a
// detector on the recorded frames of one split, without tracking.
//
// Every frame goes through the detector as the runtime would see it (infer::InputFromFrame:
// the estimated pose, the raw scan, the GMap local map; the network builds its inputs with
// the training code and no augmentation). Detections are kept down to `min_threshold` so
// one pass yields the whole precision-recall sweep (match.h). Labels: the frame's features
// inside the detector's 8 x 8 m view (dataset::LocateInGrid: the cell grid's extent, top and
// left edges inside), robot frame. A label that shares its target cell with a label nearer
// the cell centre cannot be a training target (dataset/targets.h): such "collided" labels
// still count (an unmatched one is a false negative: the user misses that feature), and
// are counted separately so the ceiling on recall is visible.
//
// Observable labels (the second score, docs/benchmarks.md): each in-view label is also
// judged by dataset::LabelObservable on the model's own inputs for this frame, built as the
// training loader builds an unaugmented sample (dataset::MakeSample with the identity
// Similarity at the detector's input size over the 8 m crop; 160 px for the classical
// detector, which has none), in the images the model reads (ObservabilityFor). The
// "observable" matching drops the unobservable labels and ignores the detections that would
// match only one of them (match.h, MatchCounted); the "all labels in view" score is unchanged.
#ifndef NAVFEAT_INFER_EVAL_FRAMES_H_
#define NAVFEAT_INFER_EVAL_FRAMES_H_

#include <functional>
#include <optional>
#include <vector>

#include "dataset/augment.h"
#include "dataset/frame.h"
#include "dataset/manifest.h"
#include "dataset/observability.h"
#include "dataset/targets.h"
#include "infer/detector.h"
#include "infer/match.h"

namespace navfeat::infer::eval {

struct FrameLabels {
  std::vector<ScoredPoint> labels;  // in the view, robot frame, in the frame's order
  std::vector<int> feature_index;   // per label: its index in the frame's features
  std::vector<bool> collided;       // per label: lost to a same-cell label
  std::array<int64_t, kNumClasses> collided_per_class{};
  std::vector<bool> observable;  // per label (MarkObservable); empty: all observable
  std::array<int64_t, kNumClasses> unobservable_per_class{};
};

// The labels of `frame` in the view of `grid`, with targets.h's same-cell rule applied.
FrameLabels LabelsInView(const std::vector<dataset::FrameFeature>& features,
                         const dataset::GridOptions& grid);

// Which input images decide observability, and how they are built.
struct ObservabilityCheck {
  dataset::ObservedIn observed_in = dataset::ObservedIn::kAll;  // kAll: every label observable
  dataset::InputOptions input{8.0, 160};
  dataset::ObservabilityOptions rule;
};

// The check for a detector: a network's input size and kind (laser -> kLaser, map -> kGmap,
// combined -> kLaserOrGmap); the classical detector (any other) kLaserOrGmap at 160 px.
ObservabilityCheck ObservabilityFor(const FeatureDetector& detector,
                                    double crop_m = dataset::kNetworkViewM);

// The unaugmented network inputs of `frame` (dataset::MakeSample, identity transform).
dataset::Sample UnaugmentedInputs(const dataset::Frame& frame, const dataset::InputOptions& input);

// Fills labels.observable / unobservable_per_class from `sample`'s images (MakeSample's
// images of the same frame at check.input).
void MarkObservable(const dataset::Sample& sample, const ObservabilityCheck& check,
                    FrameLabels& labels);

// Robot-frame detections as match.h points.
std::vector<ScoredPoint> ToScoredPoints(const std::vector<Detection>& detections);

struct FrameEvalOptions {
  MatchOptions match;
  dataset::GridOptions grid;
  ObservabilityCheck observability;  // for the "observable labels" score
  double min_threshold = 0.0;        // detections below are dropped (the detector's own floor)
  size_t stride = 1;                 // every stride-th frame of the split
  size_t max_frames = 0;             // 0: all
};

struct FrameEvaluation {
  ScoredMatches matches;                            // all labels in view
  ScoredMatches observable_matches;                 // observable labels only (MatchCounted)
  std::array<int64_t, kNumClasses> collided{};      // labels in view lost to same-cell labels
  std::array<int64_t, kNumClasses> unobservable{};  // labels in view not observable
  size_t frames = 0;
  double detect_seconds = 0.0;  // wall time inside Detect(), for the frame rate
  void Add(const std::vector<ScoredPoint>& detections, const FrameLabels& labels,
           const MatchOptions& options);
};

// Every stride-th of `frames` (stride 0 = 1), at most max_frames of them (0: all).
std::vector<size_t> ChooseFrames(const std::vector<size_t>& frames, size_t stride,
                                 size_t max_frames);

// Runs `detector` on the frames (global indices into `dataset`) and accumulates.
// `progress(done, total)` is called after each frame when given.
FrameEvaluation EvaluateFrames(const dataset::Dataset& dataset, const std::vector<size_t>& frames,
                               FeatureDetector& detector, const FrameEvalOptions& options,
                               const std::function<void(size_t, size_t)>& progress = {});

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_FRAMES_H_
