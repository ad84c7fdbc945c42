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
#ifndef NAVFEAT_INFER_EVAL_FRAMES_H_
#define NAVFEAT_INFER_EVAL_FRAMES_H_

#include <functional>
#include <optional>
#include <vector>

#include "dataset/frame.h"
#include "dataset/manifest.h"
#include "dataset/targets.h"
#include "infer/detector.h"
#include "infer/eval/match.h"

namespace navfeat::infer::eval {

struct FrameLabels {
  std::vector<ScoredPoint> labels;  // in the view, robot frame, in the frame's order
  std::vector<bool> collided;       // per label: lost to a same-cell label
  std::array<int64_t, kNumClasses> collided_per_class{};
};

// The labels of `frame` in the view of `grid`, with targets.h's same-cell rule applied.
FrameLabels LabelsInView(const std::vector<dataset::FrameFeature>& features,
                         const dataset::GridOptions& grid);

// Robot-frame detections as match.h points.
std::vector<ScoredPoint> ToScoredPoints(const std::vector<Detection>& detections);

struct FrameEvalOptions {
  MatchOptions match;
  dataset::GridOptions grid;
  double min_threshold = 0.0;  // detections below are dropped (the detector's own floor)
  size_t stride = 1;           // every stride-th frame of the split
  size_t max_frames = 0;       // 0: all
};

struct FrameEvaluation {
  ScoredMatches matches;
  std::array<int64_t, kNumClasses> collided{};  // labels in view lost to same-cell labels
  size_t frames = 0;
  double detect_seconds = 0.0;  // wall time inside Detect(), for the frame rate
  void Add(const std::vector<ScoredPoint>& detections, const FrameLabels& labels,
           const MatchOptions& options);
};

// Runs `detector` on the frames (global indices into `dataset`) and accumulates.
// `progress(done, total)` is called after each frame when given.
FrameEvaluation EvaluateFrames(const dataset::Dataset& dataset, const std::vector<size_t>& frames,
                               FeatureDetector& detector, const FrameEvalOptions& options,
                               const std::function<void(size_t, size_t)>& progress = {});

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_FRAMES_H_
