// Matching detections to labels, and the counts behind precision / recall / F1
// (Experiments One to Three of Nikdel & Vaughan: "the closest ground-truth point to every
// predicted object with a maximum distance of 0.5 meters").
//
// The rule (docs/benchmarks.md): detections are taken in order of decreasing probability
// (ties: input order); each one matches the nearest still unmatched label of its own class
// within `radius_m` (a distance of exactly radius_m matches; ties: the lower label index).
// One-to-one: a label is matched at most once, a detection at most once. A matched
// detection is a true positive, an unmatched one a false positive, an unmatched label a
// false negative. The classes are independent (a closed-room detection never matches an
// open-room label), so the greedy order only matters within a class.
//
// Threshold sweeps: because the greedy order is by probability, the matching of the
// detections with p >= t is exactly the first part of the matching of all of them. So one
// matching at the lowest threshold gives the counts at every higher threshold
// (`ScoredMatches`); `MatchGreedy` at threshold t gives the same counts (tested).
//
// Labels that do not count ("observable labels" scores, frames.h): `counted[l]` false marks
// a label that is neither to be found nor a reason for a false positive — e.g. one the
// network cannot see in its input. MatchCounted matches in two stages: (1) the rule above
// against the counted labels only; (2) the detections left unmatched, by the same rule,
// against the uncounted labels. A detection matched in stage 1 is a true positive, one
// matched in stage 2 is ignored (neither true nor false positive: it would match only an
// uncounted label), an unmatched one a false positive; an unmatched counted label is a
// false negative, an uncounted label is never one. Both stages are greedy by probability,
// so the threshold-prefix property (below) holds for the ignored detections too. With
// every label counted this is MatchGreedy.
//
// Positions are in any one frame shared by detections and labels (robot frame for frames,
// the map frame for tracked features), metres.
#ifndef NAVFEAT_INFER_MATCH_H_
#define NAVFEAT_INFER_MATCH_H_

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "common/map/labels.h"

namespace navfeat::infer {

using common::map::FeatureClass;
using common::map::kNumClasses;

struct ScoredPoint {
  FeatureClass cls = FeatureClass::kClosedRoom;
  float probability = 1.0f;  // P(cls); labels: unused
  Eigen::Vector2d position_m{0, 0};
};

struct MatchOptions {
  double radius_m = 0.5;
};

struct Matching {
  std::vector<int> label_of_detection;  // index into labels, -1 if unmatched
  std::vector<int> detection_of_label;  // index into detections, -1 if unmatched
};

// Greedy one-to-one matching, rule above. Every detection takes part (filter by threshold
// before).
Matching MatchGreedy(const std::vector<ScoredPoint>& detections,
                     const std::vector<ScoredPoint>& labels, const MatchOptions& options = {});

// Two-stage matching with uncounted labels (rule above); `counted` empty = all count.
// Matching holds the matched label of either stage; IsIgnored tells stage 2's apart.
Matching MatchCounted(const std::vector<ScoredPoint>& detections,
                      const std::vector<ScoredPoint>& labels, const std::vector<bool>& counted,
                      const MatchOptions& options = {});
// Whether detection d of `m` matched an uncounted label (stage 2).
bool IsIgnored(const Matching& m, const std::vector<bool>& counted, size_t d);

struct Counts {
  int64_t tp = 0, fp = 0, fn = 0;
  Counts& operator+=(const Counts& o) {
    tp += o.tp;
    fp += o.fp;
    fn += o.fn;
    return *this;
  }
  bool operator==(const Counts&) const = default;
  // tp / (tp + fp); NaN without detections.
  double precision() const;
  // tp / (tp + fn); NaN without labels.
  double recall() const;
  // 2PR / (P + R); 0 when tp == 0 and there are detections or labels, NaN with neither.
  double f1() const;
};
using ClassCounts = std::array<Counts, kNumClasses>;

// Per-class counts of a matching; with `counted` (non-empty), MatchCounted's rule:
// detections matched to uncounted labels and uncounted labels do not count.
ClassCounts CountMatches(const std::vector<ScoredPoint>& detections,
                         const std::vector<ScoredPoint>& labels, const Matching& matching,
                         const std::vector<bool>& counted = {});

// The matched / unmatched detections of one class with their probabilities, accumulated
// over frames (or runs), and the number of labels: counts at any threshold >= the lowest
// one the detections were matched at.
class ScoredMatches {
 public:
  // Matches `detections` (all, at the lowest threshold) to `labels` and records them;
  // `counted` (non-empty): MatchCounted's rule, only counted labels are recorded.
  void Add(const std::vector<ScoredPoint>& detections, const std::vector<ScoredPoint>& labels,
           const MatchOptions& options = {}, const std::vector<bool>& counted = {});
  // Counts of the detections with probability >= threshold.
  Counts At(FeatureClass cls, double threshold) const;
  ClassCounts AllAt(double threshold) const;
  // Detections with probability >= threshold that matched only an uncounted label.
  int64_t IgnoredAt(FeatureClass cls, double threshold) const;
  int64_t labels(FeatureClass cls) const { return labels_[static_cast<int>(cls)]; }

 private:
  enum class Outcome : uint8_t { kFalsePositive, kTruePositive, kIgnored };
  struct Entry {
    float probability;
    Outcome outcome;
  };
  std::array<std::vector<Entry>, kNumClasses> entries_;
  std::array<int64_t, kNumClasses> labels_{};
};

}  // namespace navfeat::infer

#endif  // NAVFEAT_INFER_MATCH_H_
