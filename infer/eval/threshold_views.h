// Several detection thresholds of one network on the same runs, for the network's cost of
// one: a SharedDetections runs the detector once per input (at its lowest threshold) and
// ThresholdViews over it keep, per class, the detections at or above their own threshold.
// Used by `navfeat eval thresholds --labels`, which picks the thresholds of the best tracked
// F1: each view feeds its own tracker in the pipeline (infer/pipeline.h).
//
// "Once per input": an input equal to the last one (time, pose, scan and local map, compared
// by value) gets the cached detections, so the views may be called in any order, and the
// explored pass (same times, another map) is never mistaken for the unexplored one.
#ifndef NAVFEAT_INFER_EVAL_THRESHOLD_VIEWS_H_
#define NAVFEAT_INFER_EVAL_THRESHOLD_VIEWS_H_

#include <memory>
#include <string>
#include <vector>

#include "infer/detector.h"
#include "nn/weights_file.h"

namespace navfeat::infer::eval {

class SharedDetections {
 public:
  explicit SharedDetections(std::unique_ptr<FeatureDetector> base) : base_(std::move(base)) {}
  const std::vector<Detection>& Detect(const DetectorInput& input);
  std::string Name() const { return base_->Name(); }
  int base_calls() const { return base_calls_; }

 private:
  std::unique_ptr<FeatureDetector> base_;
  bool cached_ = false;
  DetectorInput last_;
  std::vector<Detection> detections_;
  int base_calls_ = 0;
};

class ThresholdView : public FeatureDetector {
 public:
  ThresholdView(std::shared_ptr<SharedDetections> shared, const nn::ClassThresholds& t)
      : shared_(std::move(shared)), thresholds_(t) {}
  std::vector<Detection> Detect(const DetectorInput& input) override;
  std::string Name() const override;

 private:
  std::shared_ptr<SharedDetections> shared_;
  nn::ClassThresholds thresholds_;
};

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_THRESHOLD_VIEWS_H_
