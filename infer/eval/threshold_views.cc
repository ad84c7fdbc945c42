#include "infer/eval/threshold_views.h"

#include <cstdio>

namespace navfeat::infer::eval {

namespace {
bool SameInput(const DetectorInput& a, const DetectorInput& b) {
  return a.time_s == b.time_s && a.robot_pose.x_m == b.robot_pose.x_m &&
         a.robot_pose.y_m == b.robot_pose.y_m && a.robot_pose.yaw_rad == b.robot_pose.yaw_rad &&
         a.scan == b.scan && a.gmap == b.gmap;
}
}  // namespace

const std::vector<Detection>& SharedDetections::Detect(const DetectorInput& input) {
  if (!cached_ || !SameInput(input, last_)) {
    detections_ = base_->Detect(input);
    last_ = input;
    cached_ = true;
    ++base_calls_;
  }
  return detections_;
}

std::vector<Detection> ThresholdView::Detect(const DetectorInput& input) {
  std::vector<Detection> out;
  for (const Detection& d : shared_->Detect(input)) {
    if (d.probability >= thresholds_[static_cast<int>(d.cls)]) out.push_back(d);
  }
  return out;
}

std::string ThresholdView::Name() const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "@%.2f,%.2f,%.2f", thresholds_[0], thresholds_[1], thresholds_[2]);
  return shared_->Name() + buf;
}

}  // namespace navfeat::infer::eval
