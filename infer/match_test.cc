#include "infer/match.h"

#include <gtest/gtest.h>

#include <cmath>

namespace navfeat::infer {
namespace {

constexpr FeatureClass kClosed = FeatureClass::kClosedRoom;
constexpr FeatureClass kOpen = FeatureClass::kOpenRoom;
constexpr FeatureClass kCorridor = FeatureClass::kCorridor;

ScoredPoint P(FeatureClass c, double x, double y, float p = 1.0f) { return {c, p, {x, y}}; }

TEST(MatchGreedyTest, WithinRadiusInclusive) {
  // 0.5 m exactly matches, 0.5001 m does not.
  const std::vector<ScoredPoint> labels = {P(kClosed, 0, 0), P(kClosed, 10, 0)};
  const std::vector<ScoredPoint> dets = {P(kClosed, 0.5, 0), P(kClosed, 10, 0.5001)};
  const Matching m = MatchGreedy(dets, labels);
  EXPECT_EQ(m.label_of_detection, (std::vector<int>{0, -1}));
  EXPECT_EQ(m.detection_of_label, (std::vector<int>{0, -1}));
  const ClassCounts c = CountMatches(dets, labels, m);
  EXPECT_EQ(c[0], (Counts{1, 1, 1}));
  EXPECT_EQ(c[1], (Counts{0, 0, 0}));
}

TEST(MatchGreedyTest, HigherProbabilityWinsEvenIfFarther) {
  const std::vector<ScoredPoint> labels = {P(kOpen, 0, 0)};
  const std::vector<ScoredPoint> dets = {P(kOpen, 0.1, 0, 0.6f), P(kOpen, 0.4, 0, 0.9f)};
  const Matching m = MatchGreedy(dets, labels);
  EXPECT_EQ(m.label_of_detection, (std::vector<int>{-1, 0}));
  EXPECT_EQ(CountMatches(dets, labels, m)[1], (Counts{1, 1, 0}));
}

TEST(MatchGreedyTest, NearestUnmatchedLabelOfTheSameClass) {
  // The first detection takes the nearest label (0.2), the second the remaining one.
  const std::vector<ScoredPoint> labels = {P(kCorridor, 0.3, 0), P(kCorridor, 0.2, 0),
                                           P(kClosed, 0.0, 0)};
  const std::vector<ScoredPoint> dets = {P(kCorridor, 0.0, 0, 0.9f), P(kCorridor, 0.25, 0, 0.8f)};
  const Matching m = MatchGreedy(dets, labels);
  EXPECT_EQ(m.label_of_detection, (std::vector<int>{1, 0}));
  const ClassCounts c = CountMatches(dets, labels, m);
  EXPECT_EQ(c[2], (Counts{2, 0, 0}));
  EXPECT_EQ(c[0], (Counts{0, 0, 1}));  // the closed-room label right under a corridor hit
}

TEST(MatchGreedyTest, OtherClassNeverMatches) {
  const std::vector<ScoredPoint> labels = {P(kClosed, 0, 0)};
  const std::vector<ScoredPoint> dets = {P(kOpen, 0, 0)};
  const ClassCounts c = CountMatches(dets, labels, MatchGreedy(dets, labels));
  EXPECT_EQ(c[0], (Counts{0, 0, 1}));
  EXPECT_EQ(c[1], (Counts{0, 1, 0}));
}

TEST(MatchGreedyTest, OneToOneAndEqualProbabilityKeepsInputOrder) {
  const std::vector<ScoredPoint> labels = {P(kClosed, 0, 0)};
  const std::vector<ScoredPoint> dets = {P(kClosed, 0.3, 0, 0.5f), P(kClosed, 0.1, 0, 0.5f),
                                         P(kClosed, 0.0, 0.1, 0.5f)};
  const Matching m = MatchGreedy(dets, labels);
  EXPECT_EQ(m.label_of_detection, (std::vector<int>{0, -1, -1}));
  EXPECT_EQ(CountMatches(dets, labels, m)[0], (Counts{1, 2, 0}));
}

TEST(MatchGreedyTest, RadiusOption) {
  const std::vector<ScoredPoint> labels = {P(kClosed, 0, 0)};
  const std::vector<ScoredPoint> dets = {P(kClosed, 0.8, 0)};
  EXPECT_EQ(MatchGreedy(dets, labels).label_of_detection[0], -1);
  EXPECT_EQ(MatchGreedy(dets, labels, {1.0}).label_of_detection[0], 0);
}

TEST(CountsTest, Metrics) {
  const Counts c{3, 1, 2};
  EXPECT_DOUBLE_EQ(c.precision(), 0.75);
  EXPECT_DOUBLE_EQ(c.recall(), 0.6);
  EXPECT_DOUBLE_EQ(c.f1(), 2 * 0.75 * 0.6 / 1.35);
  EXPECT_TRUE(std::isnan(Counts{}.precision()));
  EXPECT_TRUE(std::isnan(Counts{}.recall()));
  EXPECT_TRUE(std::isnan(Counts{}.f1()));
  EXPECT_EQ((Counts{0, 2, 0}).f1(), 0.0);
  EXPECT_EQ((Counts{0, 0, 2}).f1(), 0.0);
  EXPECT_EQ((Counts{0, 0, 2}).recall(), 0.0);
  Counts sum{1, 2, 3};
  sum += Counts{10, 20, 30};
  EXPECT_EQ(sum, (Counts{11, 22, 33}));
}

// Two frames with competing detections of every class.
struct TwoFrames {
  std::vector<std::vector<ScoredPoint>> dets, labels;
  TwoFrames() {
    labels.push_back({P(kClosed, 0, 0), P(kClosed, 1, 0), P(kOpen, 3, 3), P(kCorridor, -2, 1)});
    dets.push_back({P(kClosed, 0.2, 0, 0.3f), P(kClosed, 0.1, 0, 0.7f), P(kClosed, 1.4, 0, 0.9f),
                    P(kOpen, 3, 3.2, 0.2f), P(kOpen, 0, 3, 0.8f), P(kCorridor, -2, 1.1, 0.55f)});
    labels.push_back({P(kOpen, 0, 0), P(kCorridor, 2, 2), P(kCorridor, 2.6, 2)});
    dets.push_back({P(kOpen, 0.45, 0, 0.45f), P(kCorridor, 2.28, 2, 0.95f),
                    P(kCorridor, 2.31, 2, 0.35f), P(kClosed, 5, 5, 0.65f)});
  }
};

TEST(ScoredMatchesTest, ExactCountsAtThresholds) {
  const TwoFrames f;
  ScoredMatches s;
  for (size_t k = 0; k < f.dets.size(); ++k) s.Add(f.dets[k], f.labels[k]);
  EXPECT_EQ(s.labels(kClosed), 2);
  EXPECT_EQ(s.labels(kOpen), 2);
  EXPECT_EQ(s.labels(kCorridor), 3);
  // Threshold 0: closed: 0.9 -> label 1 (0.4 m), 0.7 -> label 0, 0.3 unmatched, 0.65 far.
  EXPECT_EQ(s.At(kClosed, 0.0), (Counts{2, 2, 0}));
  EXPECT_EQ(s.At(kOpen, 0.0), (Counts{2, 1, 0}));
  // 0.95 -> (2, 2) at 0.28 m, 0.35 -> (2.6, 2) at 0.29 m.
  EXPECT_EQ(s.At(kCorridor, 0.0), (Counts{3, 0, 0}));
  EXPECT_EQ(s.At(kClosed, 0.5), (Counts{2, 1, 0}));
  EXPECT_EQ(s.At(kOpen, 0.5), (Counts{0, 1, 2}));
  EXPECT_EQ(s.At(kCorridor, 0.5), (Counts{2, 0, 1}));
  EXPECT_EQ(s.At(kCorridor, 0.96), (Counts{0, 0, 3}));
}

TEST(ScoredMatchesTest, SweepEqualsMatchingAtEachThreshold) {
  const TwoFrames f;
  ScoredMatches s;
  for (size_t k = 0; k < f.dets.size(); ++k) s.Add(f.dets[k], f.labels[k]);
  for (double t = 0.0; t <= 1.0; t += 0.05) {
    ClassCounts direct{};
    for (size_t k = 0; k < f.dets.size(); ++k) {
      std::vector<ScoredPoint> kept;
      for (const ScoredPoint& d : f.dets[k]) {
        if (d.probability >= t) kept.push_back(d);
      }
      const ClassCounts c = CountMatches(kept, f.labels[k], MatchGreedy(kept, f.labels[k]));
      for (int j = 0; j < kNumClasses; ++j) direct[j] += c[j];
    }
    EXPECT_EQ(s.AllAt(t), direct) << "threshold " << t;
  }
}

// Observable-labels scoring: labels 1, 2 and 5 are not counted.
struct WithUncounted {
  std::vector<ScoredPoint> labels = {
      P(kClosed, 0, 0),      // 0 counted
      P(kClosed, 2, 0),      // 1 uncounted
      P(kOpen, 5, 0),        // 2 uncounted
      P(kOpen, 8, 0),        // 3 counted, never detected: FN
      P(kClosed, 10, 0),     // 4 counted
      P(kClosed, 10.3, 0)};  // 5 uncounted, nearer to detection 6 than label 4
  std::vector<bool> counted = {true, false, false, true, true, false};
  std::vector<ScoredPoint> dets = {
      P(kClosed, 0.1, 0, 0.9f),     // 0 -> label 0: TP
      P(kClosed, 2.2, 0, 0.8f),     // 1 -> uncounted label 1: ignored
      P(kClosed, 2.1, 0, 0.7f),     // 2 label 1 already taken (one-to-one): FP
      P(kClosed, 4.0, 0, 0.6f),     // 3 nothing near: FP
      P(kOpen, 5.3, 0, 0.5f),       // 4 -> uncounted label 2: ignored
      P(kOpen, 0.2, 0, 0.4f),       // 5 at a closed-room label, other class: FP
      P(kClosed, 10.25, 0, 0.3f)};  // 6 counted label 4 first (stage 1): TP
};

TEST(MatchCountedTest, UncountedLabelsExcuseOnlyTheirOwnMatches) {
  const WithUncounted f;
  const Matching m = MatchCounted(f.dets, f.labels, f.counted);
  EXPECT_EQ(m.label_of_detection, (std::vector<int>{0, 1, -1, -1, 2, -1, 4}));
  std::vector<bool> ignored;
  for (size_t d = 0; d < f.dets.size(); ++d) ignored.push_back(IsIgnored(m, f.counted, d));
  EXPECT_EQ(ignored, (std::vector<bool>{false, true, false, false, true, false, false}));
  const ClassCounts c = CountMatches(f.dets, f.labels, m, f.counted);
  EXPECT_EQ(c[0], (Counts{2, 2, 0}));
  EXPECT_EQ(c[1], (Counts{0, 1, 1}));
  EXPECT_EQ(c[2], (Counts{0, 0, 0}));
  // Every label counted: the plain matching (detection 6 takes the nearer label 5).
  const Matching all = MatchCounted(f.dets, f.labels, {});
  EXPECT_EQ(all.label_of_detection, MatchGreedy(f.dets, f.labels).label_of_detection);
  EXPECT_EQ(CountMatches(f.dets, f.labels, all)[0], (Counts{3, 2, 1}));  // label 4 missed
}

TEST(MatchCountedTest, SweepEqualsMatchingAtEachThreshold) {
  const WithUncounted f;
  ScoredMatches s;
  s.Add(f.dets, f.labels, {}, f.counted);
  EXPECT_EQ(s.labels(kClosed), 2);
  EXPECT_EQ(s.labels(kOpen), 1);
  EXPECT_EQ(s.At(kClosed, 0.75), (Counts{1, 0, 1}));
  EXPECT_EQ(s.IgnoredAt(kClosed, 0.75), 1);
  EXPECT_EQ(s.IgnoredAt(kOpen, 0.0), 1);
  for (double t = 0.0; t <= 1.0; t += 0.05) {
    std::vector<ScoredPoint> kept;
    for (const ScoredPoint& d : f.dets) {
      if (d.probability >= t) kept.push_back(d);
    }
    const Matching m = MatchCounted(kept, f.labels, f.counted);
    EXPECT_EQ(s.AllAt(t), CountMatches(kept, f.labels, m, f.counted)) << "threshold " << t;
    int64_t ignored = 0;
    for (size_t d = 0; d < kept.size(); ++d) {
      ignored += kept[d].cls == kClosed && IsIgnored(m, f.counted, d);
    }
    EXPECT_EQ(s.IgnoredAt(kClosed, t), ignored) << "threshold " << t;
  }
}

}  // namespace
}  // namespace navfeat::infer
