#include "infer/eval/classical.h"

#include <algorithm>

namespace navfeat::infer::eval {

std::vector<Detection> ClassicalDetector::Detect(const DetectorInput& input) {
  std::vector<ClassicalHit> hits = DetectDoorsInScan(input.scan, options_.doors);
  if (input.gmap.width_px > 0) {
    const std::vector<ClassicalHit> c = DetectCorridorMouths(
        FuseInputs(input, options_.use_laser, options_.use_map), options_.corridors);
    hits.insert(hits.end(), c.begin(), c.end());
  }
  // Best first, so a merge keeps the best-scored candidate (stable: ties keep their order).
  std::stable_sort(hits.begin(), hits.end(),
                   [](const ClassicalHit& a, const ClassicalHit& b) { return a.score > b.score; });
  std::vector<ClassicalHit> kept;
  const double r2 = options_.merge_radius_m * options_.merge_radius_m;
  for (const ClassicalHit& h : hits) {
    if (h.score < options_.threshold) continue;
    int row, col;
    double x, y;
    if (!dataset::LocateInGrid(h.position_m, options_.grid, row, col, x, y)) continue;
    const bool dup = std::any_of(kept.begin(), kept.end(), [&](const ClassicalHit& k) {
      return k.cls == h.cls && (k.position_m - h.position_m).squaredNorm() < r2;
    });
    if (!dup) kept.push_back(h);
  }
  std::vector<dataset::Detection> robot;
  for (const ClassicalHit& h : kept) {
    dataset::Detection d;
    d.cls = h.cls;
    d.probability = h.score;
    d.class_probability[static_cast<int>(h.cls)] = h.score;
    d.position_m = h.position_m;
    double x, y;
    dataset::LocateInGrid(h.position_m, options_.grid, d.row, d.col, x, y);
    robot.push_back(d);
  }
  return PlaceDetections(robot, input.robot_pose);
}

}  // namespace navfeat::infer::eval
