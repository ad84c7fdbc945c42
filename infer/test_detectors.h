// Test detectors shared by the infer tests (header only; no library code).
#ifndef NAVFEAT_INFER_TEST_DETECTORS_H_
#define NAVFEAT_INFER_TEST_DETECTORS_H_

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/map/labels.h"
#include "infer/detector.h"

namespace navfeat::infer {

// Reports the labelled features inside the 8 x 8 m crop around the pose it is given, as
// certain detections: the plumbing without a network. The labels' world positions are used
// as positions in the pose's frame (a simulated run's SLAM map starts at the true start
// pose; a static map is the world). With `true_pose` (scan time -> the robot's true world
// pose, e.g. from an earlier run of the same seed) the labels are seen from that pose: the
// robot-frame detections of a perfect detector, whatever the frame's SLAM pose.
class OracleDetector : public FeatureDetector {
 public:
  explicit OracleDetector(common::map::MapLabels labels, std::map<double, Pose2> true_pose = {})
      : labels_(std::move(labels)), true_pose_(std::move(true_pose)) {}
  std::vector<Detection> Detect(const DetectorInput& in) override {
    ++calls;
    std::vector<dataset::Detection> found;
    const Pose2 seen_from = true_pose_.empty() ? in.robot_pose : true_pose_.at(in.time_s);
    for (const common::map::Feature& f : labels_.features) {
      const Eigen::Vector2d p = seen_from.Inverse().Apply(f.position_m);
      if (std::abs(p.x()) >= 4 || std::abs(p.y()) >= 4) continue;
      dataset::Detection d;
      d.cls = f.cls;
      d.probability = 1.0f;
      d.class_probability[static_cast<int>(f.cls)] = 1.0f;
      d.position_m = p;
      found.push_back(d);
    }
    EXPECT_GT(in.gmap.height_px, 0);
    EXPECT_FALSE(in.scan.ranges_m.empty());
    if (on_input) on_input(in);
    return PlaceDetections(found, in.robot_pose);
  }
  std::string Name() const override { return "oracle"; }
  int calls = 0;
  std::function<void(const DetectorInput&)> on_input;  // sees every frame (a test's checks)

 private:
  common::map::MapLabels labels_;
  std::map<double, Pose2> true_pose_;
};

}  // namespace navfeat::infer

#endif  // NAVFEAT_INFER_TEST_DETECTORS_H_
