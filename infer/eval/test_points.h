// Hand-made labels and detections for the infer/eval tests (robot frame, metres).
#ifndef NAVFEAT_INFER_EVAL_TEST_POINTS_H_
#define NAVFEAT_INFER_EVAL_TEST_POINTS_H_

#include "dataset/frame.h"
#include "infer/detector.h"

namespace navfeat::infer::eval::test_points {

inline dataset::FrameFeature F(FeatureClass c, double x, double y) {
  dataset::FrameFeature f;
  f.cls = c;
  f.position_m = {x, y};
  return f;
}

inline Detection D(FeatureClass c, double x, double y, float p) {
  Detection d;
  d.cls = c;
  d.probability = p;
  d.position_robot_m = {x, y};
  return d;
}

}  // namespace navfeat::infer::eval::test_points

#endif  // NAVFEAT_INFER_EVAL_TEST_POINTS_H_
