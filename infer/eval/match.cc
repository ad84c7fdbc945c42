#include "infer/eval/match.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace navfeat::infer::eval {

Matching MatchGreedy(const std::vector<ScoredPoint>& detections,
                     const std::vector<ScoredPoint>& labels, const MatchOptions& options) {
  Matching m;
  m.label_of_detection.assign(detections.size(), -1);
  m.detection_of_label.assign(labels.size(), -1);
  std::vector<int> order(detections.size());
  std::iota(order.begin(), order.end(), 0);
  // Stable: equal probabilities keep their input order, so the result is deterministic.
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return detections[a].probability > detections[b].probability;
  });
  const double r2 = options.radius_m * options.radius_m;
  for (int d : order) {
    int best = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (size_t l = 0; l < labels.size(); ++l) {
      if (m.detection_of_label[l] >= 0 || labels[l].cls != detections[d].cls) continue;
      const double d2 = (labels[l].position_m - detections[d].position_m).squaredNorm();
      if (d2 <= r2 && d2 < best_d2) {  // strict: ties keep the lower label index
        best = static_cast<int>(l);
        best_d2 = d2;
      }
    }
    if (best >= 0) {
      m.label_of_detection[d] = best;
      m.detection_of_label[best] = d;
    }
  }
  return m;
}

double Counts::precision() const {
  return tp + fp == 0 ? std::nan("") : static_cast<double>(tp) / static_cast<double>(tp + fp);
}

double Counts::recall() const {
  return tp + fn == 0 ? std::nan("") : static_cast<double>(tp) / static_cast<double>(tp + fn);
}

double Counts::f1() const {
  if (tp == 0) return fp + fn == 0 ? std::nan("") : 0.0;
  const double p = precision(), r = recall();
  return 2.0 * p * r / (p + r);
}

ClassCounts CountMatches(const std::vector<ScoredPoint>& detections,
                         const std::vector<ScoredPoint>& labels, const Matching& matching) {
  ClassCounts c{};
  for (size_t d = 0; d < detections.size(); ++d) {
    Counts& k = c[static_cast<int>(detections[d].cls)];
    (matching.label_of_detection[d] >= 0 ? k.tp : k.fp) += 1;
  }
  for (size_t l = 0; l < labels.size(); ++l) {
    if (matching.detection_of_label[l] < 0) c[static_cast<int>(labels[l].cls)].fn += 1;
  }
  return c;
}

void ScoredMatches::Add(const std::vector<ScoredPoint>& detections,
                        const std::vector<ScoredPoint>& labels, const MatchOptions& options) {
  const Matching m = MatchGreedy(detections, labels, options);
  for (size_t d = 0; d < detections.size(); ++d) {
    entries_[static_cast<int>(detections[d].cls)].push_back(
        {detections[d].probability, m.label_of_detection[d] >= 0});
  }
  for (const ScoredPoint& l : labels) ++labels_[static_cast<int>(l.cls)];
}

Counts ScoredMatches::At(FeatureClass cls, double threshold) const {
  Counts c;
  const int k = static_cast<int>(cls);
  for (const Entry& e : entries_[k]) {
    if (e.probability < threshold) continue;
    (e.matched ? c.tp : c.fp) += 1;
  }
  c.fn = labels_[k] - c.tp;
  return c;
}

ClassCounts ScoredMatches::AllAt(double threshold) const {
  ClassCounts c{};
  for (int k = 0; k < kNumClasses; ++k) c[k] = At(static_cast<FeatureClass>(k), threshold);
  return c;
}

}  // namespace navfeat::infer::eval
