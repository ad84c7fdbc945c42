#include "infer/match.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace navfeat::infer {

namespace {

// The greedy rule over the detections `dets` (in probability order, ties by index) and the
// labels `labs` (indices into detections / labels), writing into `m`.
void MatchSubset(const std::vector<ScoredPoint>& detections, const std::vector<int>& dets,
                 const std::vector<ScoredPoint>& labels, const std::vector<int>& labs,
                 const MatchOptions& options, Matching& m) {
  std::vector<int> order = dets;
  // Stable: equal probabilities keep their input order, so the result is deterministic.
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return detections[a].probability > detections[b].probability;
  });
  const double r2 = options.radius_m * options.radius_m;
  for (int d : order) {
    int best = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int l : labs) {
      if (m.detection_of_label[l] >= 0 || labels[l].cls != detections[d].cls) continue;
      const double d2 = (labels[l].position_m - detections[d].position_m).squaredNorm();
      if (d2 <= r2 && d2 < best_d2) {  // strict: ties keep the lower label index
        best = l;
        best_d2 = d2;
      }
    }
    if (best >= 0) {
      m.label_of_detection[d] = best;
      m.detection_of_label[best] = d;
    }
  }
}

bool Counted(const std::vector<bool>& counted, size_t l) { return counted.empty() || counted[l]; }

}  // namespace

Matching MatchGreedy(const std::vector<ScoredPoint>& detections,
                     const std::vector<ScoredPoint>& labels, const MatchOptions& options) {
  return MatchCounted(detections, labels, {}, options);
}

Matching MatchCounted(const std::vector<ScoredPoint>& detections,
                      const std::vector<ScoredPoint>& labels, const std::vector<bool>& counted,
                      const MatchOptions& options) {
  Matching m;
  m.label_of_detection.assign(detections.size(), -1);
  m.detection_of_label.assign(labels.size(), -1);
  std::vector<int> dets(detections.size()), stage1, stage2;
  std::iota(dets.begin(), dets.end(), 0);
  for (size_t l = 0; l < labels.size(); ++l) {
    (Counted(counted, l) ? stage1 : stage2).push_back(static_cast<int>(l));
  }
  MatchSubset(detections, dets, labels, stage1, options, m);
  if (stage2.empty()) return m;
  std::vector<int> left;
  for (int d : dets) {
    if (m.label_of_detection[d] < 0) left.push_back(d);
  }
  MatchSubset(detections, left, labels, stage2, options, m);
  return m;
}

bool IsIgnored(const Matching& m, const std::vector<bool>& counted, size_t d) {
  const int l = m.label_of_detection[d];
  return l >= 0 && !Counted(counted, static_cast<size_t>(l));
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
                         const std::vector<ScoredPoint>& labels, const Matching& matching,
                         const std::vector<bool>& counted) {
  ClassCounts c{};
  for (size_t d = 0; d < detections.size(); ++d) {
    if (IsIgnored(matching, counted, d)) continue;
    Counts& k = c[static_cast<int>(detections[d].cls)];
    (matching.label_of_detection[d] >= 0 ? k.tp : k.fp) += 1;
  }
  for (size_t l = 0; l < labels.size(); ++l) {
    if (Counted(counted, l) && matching.detection_of_label[l] < 0) {
      c[static_cast<int>(labels[l].cls)].fn += 1;
    }
  }
  return c;
}

void ScoredMatches::Add(const std::vector<ScoredPoint>& detections,
                        const std::vector<ScoredPoint>& labels, const MatchOptions& options,
                        const std::vector<bool>& counted) {
  const Matching m = MatchCounted(detections, labels, counted, options);
  for (size_t d = 0; d < detections.size(); ++d) {
    const Outcome o = IsIgnored(m, counted, d)       ? Outcome::kIgnored
                      : m.label_of_detection[d] >= 0 ? Outcome::kTruePositive
                                                     : Outcome::kFalsePositive;
    entries_[static_cast<int>(detections[d].cls)].push_back({detections[d].probability, o});
  }
  for (size_t l = 0; l < labels.size(); ++l) {
    if (Counted(counted, l)) ++labels_[static_cast<int>(labels[l].cls)];
  }
}

Counts ScoredMatches::At(FeatureClass cls, double threshold) const {
  Counts c;
  const int k = static_cast<int>(cls);
  for (const Entry& e : entries_[k]) {
    if (e.probability < threshold || e.outcome == Outcome::kIgnored) continue;
    (e.outcome == Outcome::kTruePositive ? c.tp : c.fp) += 1;
  }
  c.fn = labels_[k] - c.tp;
  return c;
}

int64_t ScoredMatches::IgnoredAt(FeatureClass cls, double threshold) const {
  int64_t n = 0;
  for (const Entry& e : entries_[static_cast<int>(cls)]) {
    n += e.probability >= threshold && e.outcome == Outcome::kIgnored;
  }
  return n;
}

ClassCounts ScoredMatches::AllAt(double threshold) const {
  ClassCounts c{};
  for (int k = 0; k < kNumClasses; ++k) c[k] = At(static_cast<FeatureClass>(k), threshold);
  return c;
}

}  // namespace navfeat::infer
