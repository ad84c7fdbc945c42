// Hand-made labels and detections for the infer/eval tests (robot frame, metres).
#ifndef NAVFEAT_INFER_EVAL_TEST_POINTS_H_
#define NAVFEAT_INFER_EVAL_TEST_POINTS_H_

#include "dataset/frame.h"
#include "infer/detector.h"
#include "infer/match.h"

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

inline ScoredPoint P(FeatureClass c, double x, float p = 1.0f) { return {c, p, {x, 0.0}}; }

// Open-room labels at x = 0, 10, 20, 30; detections hit three of them at falling
// probabilities (0.9, 0.7, 0.3) and miss at 0.95, 0.5, 0.2. F1: 0.6 up to 0.2, 2/3 over
// (0.2, 0.3], 0.5 to 0.5, 4/7 to 0.7, 1/3 to 0.9, no true positive above.
inline ScoredMatches OpenRoomCurve() {
  ScoredMatches s;
  const FeatureClass o = FeatureClass::kOpenRoom;
  s.Add({P(o, 0.1, 0.9f), P(o, 10.2, 0.7f), P(o, 20, 0.3f), P(o, 5, 0.95f), P(o, 15, 0.5f),
         P(o, 25, 0.2f)},
        {P(o, 0), P(o, 10), P(o, 20), P(o, 30)});
  return s;
}

}  // namespace navfeat::infer::eval::test_points

#endif  // NAVFEAT_INFER_EVAL_TEST_POINTS_H_
