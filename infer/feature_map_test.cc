#include "infer/feature_map.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/error.h"

namespace navfeat::infer {
namespace {

TrackedFeature Feature(int id, FeatureClass cls, double p, double x, double y) {
  TrackedFeature f;
  f.id = id;
  f.cls = cls;
  f.class_probability[static_cast<int>(cls)] = p;
  f.position_m = {x, y};
  return f;
}

LabelPoint Label(FeatureClass cls, double x, double y, bool counted = true) {
  LabelPoint l;
  l.cls = cls;
  l.position_m = {x, y};
  l.counted = counted;
  return l;
}

TEST(MatchFeatures, GreedyByProbabilitySameClassWithinRadius) {
  using C = FeatureClass;
  const std::vector<TrackedFeature> f = {
      Feature(1, C::kClosedRoom, 0.6, 0.0, 0.0),  // nearest label 0.1 m, but 2 is surer
      Feature(2, C::kClosedRoom, 0.9, 0.3, 0.0),  // takes label 0 (0.2 m)
      Feature(3, C::kCorridor, 0.8, 5.0, 0.0),    // 0.5 m exactly: matches
      Feature(4, C::kOpenRoom, 0.8, 10.0, 0.0)};  // label of another class: fp
  const std::vector<LabelPoint> l = {Label(C::kClosedRoom, 0.1, 0.0), Label(C::kCorridor, 5.5, 0.0),
                                     Label(C::kClosedRoom, 10.0, 0.1),
                                     Label(C::kCorridor, 20.0, 0.0, false)};
  const FeatureMatch m = MatchFeatures(f, l, 0.5);
  EXPECT_EQ(m.label_of_feature, (std::vector<int>{-1, 0, 1, -1}));
  EXPECT_EQ(m.feature_of_label, (std::vector<int>{1, 2, -1, -1}));
  EXPECT_EQ(m.tp, (std::array<int, 3>{1, 0, 1}));
  EXPECT_EQ(m.fp, (std::array<int, 3>{1, 1, 0}));
  // Label 2 was in view and missed; label 3 was never in view: not a miss.
  EXPECT_EQ(m.fn, (std::array<int, 3>{1, 0, 0}));
  EXPECT_EQ(m.total_tp(), 2);
  EXPECT_EQ(m.total_fp(), 2);
  EXPECT_EQ(m.total_fn(), 1);
  // 0.51 m is too far.
  EXPECT_EQ(
      MatchFeatures({Feature(1, C::kCorridor, 1, 0, 0)}, {Label(C::kCorridor, 0.51, 0)}).total_tp(),
      0);
  // A feature on a label never in view is a false positive, as in Experiments Two / Three.
  const FeatureMatch unseen = MatchFeatures({Feature(1, C::kCorridor, 0.9, 20.0, 0.0)}, l, 0.5);
  EXPECT_EQ(unseen.fp, (std::array<int, 3>{0, 0, 1}));
  EXPECT_EQ(unseen.feature_of_label, (std::vector<int>{-1, -1, -1, -1}));
  // Equal probabilities: the lower id matches first, whatever the order of the list.
  const FeatureMatch tie = MatchFeatures(
      {Feature(7, C::kOpenRoom, 0.5, 0.2, 0.0), Feature(3, C::kOpenRoom, 0.5, 0.3, 0.0)},
      {Label(C::kOpenRoom, 0.0, 0.0)}, 0.5);
  EXPECT_EQ(tie.label_of_feature, (std::vector<int>{-1, 0}));
}

RunResult SmallRun() {
  RunResult run;
  common::map::MapInfo info;
  info.resolution_m = 0.5;
  run.slam_map = common::map::OccupancyGrid(20, 10, info, common::map::kFree);
  run.features = {Feature(1, FeatureClass::kClosedRoom, 0.7, 2.25, 1.25),
                  Feature(2, FeatureClass::kCorridor, 0.6, 7.25, 3.75)};
  run.world_from_map = Pose2(1.0, 0.0, 0.0);
  run.source = "m.yaml";
  run.detector = "oracle";
  run.features[0].support = 2.5;
  run.tracker.support = {2, 1.5};
  Sentence s;
  s.time_s = 3.0;
  s.text = "closed-room on the left";
  s.feature_ids = {1};
  run.sentences = {s};
  return run;
}

// Detections 0, 1, 2 of a matching are features 4, 0, 2 of 5; its labels 0, 1 are labels 3, 1
// of 4. Detection 0 took label 1, detection 2 label 0, detection 1 none.
TEST(FeatureMatchOf, MapsSubsetIndicesToTheWholeLists) {
  Matching matching;
  matching.label_of_detection = {1, -1, 0};
  matching.detection_of_label = {2, 0};
  ClassCounts counts{};
  counts[1] = {2, 1, 3};
  const FeatureMatch m = FeatureMatchOf(matching, counts, {4, 0, 2}, {3, 1}, 5, 4);
  EXPECT_EQ(m.label_of_feature, (std::vector<int>{-1, -1, 3, -1, 1}));
  EXPECT_EQ(m.feature_of_label, (std::vector<int>{-1, 4, -1, 2}));
  EXPECT_EQ(m.tp, (std::array<int, 3>{0, 2, 0}));
  EXPECT_EQ(m.fp, (std::array<int, 3>{0, 1, 0}));
  EXPECT_EQ(m.fn, (std::array<int, 3>{0, 3, 0}));
  // An index outside its list is an error, not a write out of bounds.
  EXPECT_THROW(FeatureMatchOf(matching, counts, {4, 0, 2}, {3, 1}, 4, 4), common::Error);
  EXPECT_THROW(FeatureMatchOf(matching, counts, {4, 0, 2}, {3, 1}, 5, 3), common::Error);
  EXPECT_THROW(FeatureMatchOf(matching, counts, {4, 0}, {3, 1}, 5, 4), common::Error);
}

TEST(FeatureMap, JsonHoldsFeaturesSentencesAndScore) {
  const RunResult run = SmallRun();
  const std::vector<LabelPoint> labels = {Label(FeatureClass::kClosedRoom, 2.3, 1.2)};
  const FeatureMatch m = MatchFeatures(run.features, labels);
  const nlohmann::json j = nlohmann::json::parse(FeatureMapJson(run, &labels, &m));
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["frame"], "slam_map");
  ASSERT_EQ(j["features"].size(), 2u);
  EXPECT_EQ(j["features"][0]["class"], "closed_room");
  EXPECT_DOUBLE_EQ(j["features"][0]["position_m"][0].get<double>(), 2.25);
  EXPECT_DOUBLE_EQ(j["features"][0]["position_world_m"][0].get<double>(), 3.25);
  EXPECT_EQ(j["features"][1]["label"], nullptr);
  EXPECT_DOUBLE_EQ(j["features"][0]["support"].get<double>(), 2.5);
  EXPECT_EQ(j["tracker"]["track_support"], "frames=2+support=1.5");
  EXPECT_EQ(j["tracker"]["min_frames"], 2);
  EXPECT_DOUBLE_EQ(j["tracker"]["min_support"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["tracker"]["lifetime_s"].get<double>(), 30.0);
  EXPECT_EQ(j["sentences"][0]["text"], "closed-room on the left");
  EXPECT_EQ(j["score"]["closed_room"]["tp"], 1);
  EXPECT_EQ(j["score"]["corridor"]["fp"], 1);
  // Without labels: no score.
  EXPECT_FALSE(nlohmann::json::parse(FeatureMapJson(run, nullptr, nullptr)).contains("score"));
  // The document is the file before it is written.
  EXPECT_EQ(FeatureMapDocument(run, &labels, &m).dump(1) + "\n", FeatureMapJson(run, &labels, &m));
}

// Feature 1 at (2.25, 1.25) m = grid (4.5, 2.5) -> pixel (9, 15) at scale 2 on a 20 px
// high map; drawn in its class colour. Feature 2 unmatched gets the red cross.
TEST(FeatureMap, PngDrawsFeaturesInClassColours) {
  const RunResult run = SmallRun();
  const std::vector<LabelPoint> labels = {Label(FeatureClass::kClosedRoom, 2.3, 1.2),
                                          Label(FeatureClass::kOpenRoom, 5.0, 2.0)};
  const FeatureMatch m = MatchFeatures(run.features, labels);
  const cv::Mat img = RenderRun(run, &labels, &m, 2);
  ASSERT_GE(img.cols, 40);
  ASSERT_EQ(img.rows, 20 + 40);  // the map, then the legend band
  const cv::Vec3b green = img.at<cv::Vec3b>(15, 9);
  const cv::Scalar want = ClassColor(FeatureClass::kClosedRoom);
  EXPECT_EQ(green, cv::Vec3b(want[0], want[1], want[2]));
  const cv::Vec3b cross = img.at<cv::Vec3b>(5 - 4, 29 - 4);  // on the × of feature 2 (29, 5)
  EXPECT_EQ(cross, cv::Vec3b(0, 0, 230));
  EXPECT_EQ(ClassColor(FeatureClass::kOpenRoom), cv::Scalar(220, 90, 20));
}

// A trajectory step longer than max_step_m is not drawn: (1, 1) -> (4, 1) m crosses pixel
// (10, 16) (x 2.5 m, y 1 m at scale 2 on the 20 px high map) only when drawn.
TEST(FeatureMap, PngLeavesOutLongTrajectorySteps) {
  RunResult run = SmallRun();
  run.features.clear();
  run.trajectory = {{0.0, Pose2(1, 1, 0), false}, {1.0, Pose2(4, 1, 0), false}};
  const cv::Vec3b white(254, 254, 254);  // a free cell; the orange line is anti-aliased
  EXPECT_NE(RenderRun(run, nullptr, nullptr, 2).at<cv::Vec3b>(16, 10), white);
  EXPECT_NE(RenderRun(run, nullptr, nullptr, 2, 3.0).at<cv::Vec3b>(16, 10), white);
  EXPECT_EQ(RenderRun(run, nullptr, nullptr, 2, 2.9).at<cv::Vec3b>(16, 10), white);
}

}  // namespace
}  // namespace navfeat::infer
