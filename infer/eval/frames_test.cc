#include "infer/eval/frames.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "dataset/shard.h"
#include "infer/eval/classical.h"
#include "infer/eval/test_points.h"
#include "nn/network.h"

namespace navfeat::infer::eval {
namespace {

using test_points::D;
using test_points::F;

TEST(LabelsInViewTest, ViewAndSameCellRule) {
  // 5 x 5 cells of 1.6 m over 8 x 8 m; cell (2, 2) is the centre cell, centred on the robot.
  const std::vector<dataset::FrameFeature> fs = {
      F(FeatureClass::kCorridor, 0.5, 0.0),     // cell (2, 2), 0.5 m from its centre
      F(FeatureClass::kOpenRoom, 0.1, 0.1),     // same cell, nearer: wins
      F(FeatureClass::kClosedRoom, 4.5, 0.0),   // outside the view
      F(FeatureClass::kClosedRoom, 4.0, 0.0),   // top edge: inside (row 0)
      F(FeatureClass::kClosedRoom, -4.0, 0.0),  // bottom edge: outside
  };
  const FrameLabels l = LabelsInView(fs, {});
  ASSERT_EQ(l.labels.size(), 3u);
  EXPECT_EQ(l.labels[0].cls, FeatureClass::kCorridor);
  EXPECT_EQ(l.labels[1].cls, FeatureClass::kOpenRoom);
  EXPECT_EQ(l.labels[2].position_m, Eigen::Vector2d(4.0, 0.0));
  EXPECT_EQ(l.collided, (std::vector<bool>{true, false, false}));
  EXPECT_EQ(l.feature_index, (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(l.collided_per_class, (std::array<int64_t, 3>{0, 0, 1}));
}

TEST(LabelsInViewTest, EqualDistanceGoesToTheLowerClass) {
  const FrameLabels l = LabelsInView(
      {F(FeatureClass::kCorridor, 0.3, 0.0), F(FeatureClass::kClosedRoom, -0.3, 0.0)}, {});
  EXPECT_EQ(l.collided, (std::vector<bool>{true, false}));
}

// A detector that returns the same robot-frame detections for every frame.
class FixedDetector : public FeatureDetector {
 public:
  explicit FixedDetector(std::vector<Detection> d) : d_(std::move(d)) {}
  std::vector<Detection> Detect(const DetectorInput&) override {
    ++calls;
    return d_;
  }
  std::string Name() const override { return "fixed"; }
  int calls = 0;

 private:
  std::vector<Detection> d_;
};

TEST(EvaluateFramesTest, ExactCountsOverADataset) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("navfeat_eval_frames_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::vector<dataset::Frame> frames(3);
  for (size_t k = 0; k < frames.size(); ++k) {
    frames[k].map = "m";
    frames[k].step = static_cast<uint32_t>(k);
    frames[k].gmap.height_px = frames[k].gmap.width_px = 4;
    frames[k].gmap.cells.assign(16, 0);
  }
  frames[0].features = {F(FeatureClass::kClosedRoom, 1.0, 1.0)};
  frames[1].features = {F(FeatureClass::kClosedRoom, 1.0, 1.0), F(FeatureClass::kCorridor, 2, 2)};
  frames[2].features = {F(FeatureClass::kOpenRoom, 1.0, 1.0)};
  dataset::WriteShard((dir / "s.nvfd").string(), frames);
  dataset::WriteManifest(dir.string(), {{"s.nvfd", 3}});
  const dataset::Dataset data(dir.string());

  FixedDetector det(
      {D(FeatureClass::kClosedRoom, 1.2, 1.0, 0.9f), D(FeatureClass::kCorridor, -2.0, 0.0, 0.3f)});
  FrameEvalOptions o;
  size_t last_done = 0;
  const FrameEvaluation e =
      EvaluateFrames(data, {0, 1, 2}, det, o, [&](size_t done, size_t) { last_done = done; });
  EXPECT_EQ(det.calls, 3);
  EXPECT_EQ(last_done, 3u);
  EXPECT_EQ(e.frames, 3u);
  EXPECT_EQ(e.matches.At(FeatureClass::kClosedRoom, 0.5), (Counts{2, 1, 0}));
  EXPECT_EQ(e.matches.At(FeatureClass::kOpenRoom, 0.5), (Counts{0, 0, 1}));
  EXPECT_EQ(e.matches.At(FeatureClass::kCorridor, 0.0), (Counts{0, 3, 1}));
  EXPECT_EQ(e.matches.At(FeatureClass::kCorridor, 0.5), (Counts{0, 0, 1}));

  // min_threshold drops the low detections; stride and max_frames pick frames 0 and 2.
  o.min_threshold = 0.5;
  o.stride = 2;
  const FrameEvaluation s = EvaluateFrames(data, {0, 1, 2}, det, o);
  EXPECT_EQ(s.frames, 2u);
  EXPECT_EQ(s.matches.At(FeatureClass::kCorridor, 0.0), (Counts{0, 0, 0}));
  EXPECT_EQ(s.matches.At(FeatureClass::kClosedRoom, 0.0), (Counts{1, 1, 0}));
  o.stride = 1;
  o.max_frames = 1;
  EXPECT_EQ(EvaluateFrames(data, {0, 1, 2}, det, o).frames, 1u);
  std::filesystem::remove_all(dir);
}

TEST(ObservabilityForTest, KindAndInputSize) {
  const ObservabilityCheck classical = ObservabilityFor(ClassicalDetector(ClassicalOptions{}));
  EXPECT_EQ(classical.observed_in, dataset::ObservedIn::kLaserOrGmap);
  EXPECT_EQ(classical.input.size_px, 160);
  EXPECT_EQ(classical.input.crop_m, 8.0);
  NetworkDetectorOptions o;
  o.kind = ModelKind::kMap;
  const NetworkDetector map(std::make_unique<nn::Network>(nn::NetworkConfig::Tiny(1)), o);
  const ObservabilityCheck m = ObservabilityFor(map);
  EXPECT_EQ(m.observed_in, dataset::ObservedIn::kGmap);
  EXPECT_EQ(m.input.size_px, nn::NetworkConfig::Tiny(1).input_size);
  o.kind = ModelKind::kLaser;
  const NetworkDetector laser(std::make_unique<nn::Network>(nn::NetworkConfig::Tiny(1)), o);
  EXPECT_EQ(ObservabilityFor(laser).observed_in, dataset::ObservedIn::kLaser);
  o.kind = ModelKind::kCombined;
  const NetworkDetector both(std::make_unique<nn::Network>(nn::NetworkConfig::Tiny(2)), o);
  EXPECT_EQ(ObservabilityFor(both).observed_in, dataset::ObservedIn::kLaserOrGmap);
}

TEST(EvaluateFramesTest, ObservableLabelsScoredBesideAllLabels) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("navfeat_eval_frames_obs_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // A free 4 x 4 m GMap around the robot: beyond 2 m everything reads unknown, so with the
  // GMap rule the labels at x = 3 m are not observable, those at 1 m are.
  dataset::Frame frame;
  frame.map = "m";
  frame.gmap.height_px = frame.gmap.width_px = 80;
  frame.gmap.cells.assign(80 * 80, 0);
  frame.features = {F(FeatureClass::kClosedRoom, 1.0, 1.0), F(FeatureClass::kClosedRoom, 3.0, 0.0),
                    F(FeatureClass::kOpenRoom, 3.0, -3.0), F(FeatureClass::kCorridor, -1.0, 0.0)};
  dataset::WriteShard((dir / "s.nvfd").string(), {frame});
  dataset::WriteManifest(dir.string(), {{"s.nvfd", 1}});
  const dataset::Dataset data(dir.string());

  FixedDetector det({D(FeatureClass::kClosedRoom, 1.2, 1.0, 0.9f),   // TP
                     D(FeatureClass::kClosedRoom, 3.1, 0.0, 0.8f),   // unobservable label: ignored
                     D(FeatureClass::kClosedRoom, 2.9, 0.1, 0.7f),   // its duplicate: FP
                     D(FeatureClass::kOpenRoom, -3.0, 3.0, 0.6f)});  // nothing there: FP
  FrameEvalOptions o;
  o.observability.observed_in = dataset::ObservedIn::kGmap;
  o.observability.input = {8.0, 40};
  const FrameEvaluation e = EvaluateFrames(data, {0}, det, o);
  EXPECT_EQ(e.matches.At(FeatureClass::kClosedRoom, 0.0), (Counts{2, 1, 0}));
  EXPECT_EQ(e.matches.At(FeatureClass::kOpenRoom, 0.0), (Counts{0, 1, 1}));
  EXPECT_EQ(e.matches.At(FeatureClass::kCorridor, 0.0), (Counts{0, 0, 1}));
  EXPECT_EQ(e.observable_matches.At(FeatureClass::kClosedRoom, 0.0), (Counts{1, 1, 0}));
  EXPECT_EQ(e.observable_matches.IgnoredAt(FeatureClass::kClosedRoom, 0.0), 1);
  EXPECT_EQ(e.observable_matches.At(FeatureClass::kOpenRoom, 0.0), (Counts{0, 1, 0}));
  EXPECT_EQ(e.observable_matches.At(FeatureClass::kCorridor, 0.0), (Counts{0, 0, 1}));
  EXPECT_EQ(e.unobservable, (std::array<int64_t, 3>{1, 1, 0}));
  // Without the check every label is observable: the two scores agree.
  const FrameEvaluation all = EvaluateFrames(data, {0}, det, FrameEvalOptions{});
  EXPECT_EQ(all.observable_matches.AllAt(0.0), all.matches.AllAt(0.0));
  EXPECT_EQ(all.unobservable, (std::array<int64_t, 3>{0, 0, 0}));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace navfeat::infer::eval
