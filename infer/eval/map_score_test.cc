#include "infer/eval/map_score.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "infer/eval/report.h"

namespace navfeat::infer::eval {
namespace {

common::map::MapLabels Labels() {
  common::map::MapLabels l;
  auto add = [&](FeatureClass c, double x, double y) {
    common::map::Feature f;
    f.cls = c;
    f.position_m = {x, y};
    l.features.push_back(f);
  };
  add(FeatureClass::kClosedRoom, 1, 1);   // 0: test region
  add(FeatureClass::kOpenRoom, 3, 1);     // 1: test region
  add(FeatureClass::kCorridor, 5, 1);     // 2: test region, never in view
  add(FeatureClass::kClosedRoom, 15, 1);  // 3: train region
  common::map::SplitRegion test, train;
  test.split = common::map::Split::kTest;
  test.polygon_m = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  train.split = common::map::Split::kTrain;
  train.polygon_m = {{10, 0}, {20, 0}, {20, 10}, {10, 10}};
  l.regions = {test, train};
  return l;
}

TrackedFeature T(FeatureClass c, double x, double y, double p, bool final = true) {
  TrackedFeature f;
  f.cls = c;
  f.position_m = {x, y};
  f.class_probability[static_cast<int>(c)] = p;
  f.final = final;
  return f;
}

TEST(TrackedToWorldTest, TransformAndFinality) {
  // SLAM origin at world (10, 0), turned by 90°: map (1, 0) -> world (10, 1).
  const std::vector<TrackedFeature> fs = {T(FeatureClass::kOpenRoom, 1, 0, 0.7),
                                          T(FeatureClass::kCorridor, 0, 2, 0.4, false)};
  const std::vector<ScoredPoint> w = TrackedToWorld(fs, Pose2(10, 0, M_PI / 2));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[0].position_m.x(), 10.0, 1e-12);
  EXPECT_NEAR(w[0].position_m.y(), 1.0, 1e-12);
  EXPECT_FLOAT_EQ(w[0].probability, 0.7f);
  EXPECT_NEAR(w[1].position_m.x(), 8.0, 1e-12);
  EXPECT_EQ(TrackedToWorld(fs, Pose2(), true).size(), 1u);
}

TEST(ScoreMapTest, SplitAndViewFilters) {
  const std::vector<ScoredPoint> feats = {
      {FeatureClass::kClosedRoom, 0.9f, {1.3, 1.0}},   // TP (label 0)
      {FeatureClass::kCorridor, 0.8f, {3.0, 1.0}},     // FP: the open-room label is another class
      {FeatureClass::kClosedRoom, 0.9f, {15.0, 1.0}},  // train region: not counted
      {FeatureClass::kCorridor, 0.6f, {5.2, 1.0}},     // FP: its label was never in view
  };
  MapScoreOptions o;
  o.split = common::map::Split::kTest;
  const MapScore s = ScoreMap(feats, Labels(), {true, true, false, true}, o);
  EXPECT_EQ(s.labels.size(), 2u);
  EXPECT_EQ(s.features.size(), 3u);
  EXPECT_EQ(s.counts[0], (Counts{1, 0, 0}));
  EXPECT_EQ(s.counts[1], (Counts{0, 0, 1}));
  EXPECT_EQ(s.counts[2], (Counts{0, 2, 0}));
  // No split, every label: the train-region feature is a TP, the corridor one too.
  const MapScore all = ScoreMap(feats, Labels(), {});
  EXPECT_EQ(all.counts[0], (Counts{2, 0, 0}));
  EXPECT_EQ(all.counts[2], (Counts{1, 1, 0}));
  EXPECT_THROW(ScoreMap(feats, Labels(), {true}), std::exception);
}

TEST(ScoreMapTest, FeatureMatchIndexesTheInputLists) {
  const std::vector<ScoredPoint> feats = {
      {FeatureClass::kClosedRoom, 0.9f, {15.0, 1.0}},  // 0: train region, not counted
      {FeatureClass::kCorridor, 0.6f, {5.2, 1.0}},     // 1: FP, its label was never in view
      {FeatureClass::kClosedRoom, 0.9f, {1.3, 1.0}},   // 2: TP, label 0
  };
  MapScoreOptions o;
  o.split = common::map::Split::kTest;
  const MapScore s = ScoreMap(feats, Labels(), {true, true, false, true}, o);
  EXPECT_EQ(s.feature_index, (std::vector<int>{1, 2}));
  EXPECT_EQ(s.label_index, (std::vector<int>{0, 1}));
  const FeatureMatch m = ToFeatureMatch(s, feats.size(), 4);
  EXPECT_EQ(m.label_of_feature, (std::vector<int>{-1, -1, 0}));
  EXPECT_EQ(m.feature_of_label, (std::vector<int>{2, -1, -1, -1}));
  EXPECT_EQ(m.tp, (std::array<int, 3>{1, 0, 0}));
  EXPECT_EQ(m.fp, (std::array<int, 3>{0, 0, 1}));
  EXPECT_EQ(m.fn, (std::array<int, 3>{0, 1, 0}));
  EXPECT_THROW(ToFeatureMatch(s, 2, 4), common::Error);  // feature 2 is not in a list of 2
}

TEST(ScoreMapTest, RunsAggregateToMeanAndStd) {
  // Three runs of the same map: 1, 2 and 0 of two closed rooms found, no false positives.
  const common::map::MapLabels l = Labels();
  std::vector<ClassCounts> runs;
  for (const std::vector<ScoredPoint>& f : std::vector<std::vector<ScoredPoint>>{
           {{FeatureClass::kClosedRoom, 0.9f, {1, 1}}},
           {{FeatureClass::kClosedRoom, 0.9f, {1, 1}}, {FeatureClass::kClosedRoom, 0.9f, {15, 1}}},
           {}}) {
    runs.push_back(ScoreMap(f, l, {}).counts);
  }
  const auto s = SummariseRuns(runs);
  EXPECT_DOUBLE_EQ(s[0].recall.mean, 0.5);
  EXPECT_DOUBLE_EQ(s[0].recall.std, 0.5);
  EXPECT_EQ(s[0].precision.n, 2);  // the empty run has no precision
  EXPECT_DOUBLE_EQ(s[0].precision.mean, 1.0);
}

}  // namespace
}  // namespace navfeat::infer::eval
