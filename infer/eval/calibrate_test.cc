#include "infer/eval/calibrate.h"

#include <gtest/gtest.h>

#include <string>

#include "common/atomic_file.h"
#include "common/error.h"
#include "infer/eval/test_points.h"
#include "nn/network.h"

namespace navfeat::infer::eval {
namespace {

std::string GridError(const std::string& text) {
  try {
    ParseThresholdGrid(text);
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}

TEST(ParseThresholdGrid, ProbabilitiesInOrder) {
  EXPECT_EQ(ParseThresholdGrid("0.3,0.5,1"), (std::vector<float>{0.3f, 0.5f, 1.0f}));
  EXPECT_EQ(ParseThresholdGrid("0"), std::vector<float>{0.0f});
  EXPECT_EQ(GridError("0.3,1.5"), "--grid 0.3,1.5: \"1.5\" is not a probability in [0, 1]");
  EXPECT_EQ(GridError("0.3,,0.5"), "--grid 0.3,,0.5: \"\" is not a probability in [0, 1]");
  EXPECT_EQ(GridError("0.3x"), "--grid 0.3x: \"0.3x\" is not a probability in [0, 1]");
  EXPECT_EQ(GridError("0.3,"), "--grid 0.3,: thresholds expected");
  EXPECT_EQ(GridError(""), "--grid : thresholds expected");
}

// test_points.h's curve: F1 is 2/3 over (0.2, 0.3], lower elsewhere.
TEST(ChooseOnFrames, BestF1PerClassAndHalfWhereNothingMatches) {
  const ChosenThresholds c = ChooseOnFrames(test_points::OpenRoomCurve());
  EXPECT_FLOAT_EQ(c.thresholds[1], 0.30f);  // the highest of the tied best
  EXPECT_EQ(c.thresholds[0], 0.5f);
  EXPECT_EQ(c.thresholds[2], 0.5f);
  EXPECT_EQ(c.uncalibrated,
            (std::vector<FeatureClass>{FeatureClass::kClosedRoom, FeatureClass::kCorridor}));
}

MapExperimentResult Tracked(Counts closed, Counts open, Counts corridor) {
  MapExperimentResult r;
  r.unexplored_summary[0].total = closed;
  r.unexplored_summary[1].total = open;
  r.unexplored_summary[2].total = corridor;
  return r;
}

TEST(ChooseOnGrid, BestSummedF1OfTheGridPerClass) {
  // closed: F1 0.625, 0.833, 0.667 -> 0.6; open: 0.5, 0.5, 0.333 -> 0.6 (tie: the higher);
  // corridor: no true positive anywhere -> 0.5, not calibrated.
  const std::vector<MapExperimentResult> r = {Tracked({5, 5, 1}, {2, 2, 2}, {0, 3, 4}),
                                              Tracked({5, 1, 1}, {2, 2, 2}, {0, 1, 4}),
                                              Tracked({3, 0, 3}, {1, 0, 3}, {0, 0, 4})};
  const ChosenThresholds c = ChooseOnGrid({0.3f, 0.6f, 0.9f}, r);
  EXPECT_EQ(c.thresholds, (nn::ClassThresholds{0.6f, 0.6f, 0.5f}));
  EXPECT_EQ(c.uncalibrated, std::vector<FeatureClass>{FeatureClass::kCorridor});
  EXPECT_THROW(ChooseOnGrid({0.3f}, r), common::Error);
}

class WriteWithThresholdsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string stem = ::testing::TempDir() + "/calibrate_" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name();
    in_ = stem + "_in.nvw";
    out_ = stem + "_out.nvw";
    expected_ = stem + "_expected.nvw";
    net_.Init(5);
  }
  std::string in_, out_, expected_;
  nn::Network net_{nn::NetworkConfig::Tiny(1)};
  const nn::ClassThresholds tracked_{0.1f, 0.2f, 0.3f}, frame_{0.4f, 0.5f, 0.6f},
      chosen_{0.7f, 0.8f, 0.9f};
};

TEST_F(WriteWithThresholdsTest, ReplacesOneSetAndKeepsTheRest) {
  nn::SaveWeights(in_, net_, nn::ModelKind::kMap, tracked_, "record line", frame_);
  WriteWithThresholds(in_, out_, chosen_, /*tracked=*/true);
  nn::SaveWeights(expected_, net_, nn::ModelKind::kMap, chosen_, "record line", frame_);
  EXPECT_EQ(common::ReadFile(out_), common::ReadFile(expected_));
  WriteWithThresholds(in_, out_, chosen_, /*tracked=*/false);
  nn::SaveWeights(expected_, net_, nn::ModelKind::kMap, tracked_, "record line", chosen_);
  EXPECT_EQ(common::ReadFile(out_), common::ReadFile(expected_));
}

TEST_F(WriteWithThresholdsTest, ModelKindOnlyWhereTheFileHasNone) {
  nn::SaveWeights(in_, net_);  // no kind, no thresholds
  WriteWithThresholds(in_, out_, chosen_, /*tracked=*/false, nn::ModelKind::kLaser);
  EXPECT_EQ(nn::ReadWeightsModel(out_), nn::ModelKind::kLaser);
  EXPECT_EQ(nn::ReadWeightsFrameThresholds(out_), chosen_);
  EXPECT_FALSE(nn::ReadWeightsThresholds(out_).has_value());
  nn::SaveWeights(in_, net_, nn::ModelKind::kMap);
  WriteWithThresholds(in_, out_, chosen_, /*tracked=*/true, nn::ModelKind::kLaser);
  EXPECT_EQ(nn::ReadWeightsModel(out_), nn::ModelKind::kMap);
}

}  // namespace
}  // namespace navfeat::infer::eval
