#include "infer/eval/detector_args.h"

#include <gtest/gtest.h>

#include <string>

#include "common/error.h"
#include "nn/network.h"

namespace navfeat::infer::eval {
namespace {

template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}

TEST(ParseDetectorList, NamesKindsAndTheCommonOptions) {
  DetectorArgs common;
  common.threshold = 0.4;
  common.set = {"door.max_m=1.2"};
  const std::vector<NamedDetector> d =
      ParseDetectorList({"map=a.nvw", "classical", "mine=b.nvw"}, common);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].name, "map");
  EXPECT_EQ(d[0].args.detector, "network");
  EXPECT_EQ(d[0].args.weights, "a.nvw");
  EXPECT_EQ(d[0].args.model, "map");   // a kind's name is also the kind the file must hold
  EXPECT_TRUE(d[0].args.set.empty());  // --set is the classical detector's
  EXPECT_EQ(d[0].args.threshold, 0.4);
  EXPECT_EQ(d[1].name, "classical");
  EXPECT_EQ(d[1].args.detector, "classical");
  EXPECT_TRUE(d[1].args.weights.empty());
  EXPECT_EQ(d[1].args.set, std::vector<std::string>{"door.max_m=1.2"});
  EXPECT_EQ(d[2].name, "mine");
  EXPECT_EQ(d[2].args.model, "");
}

TEST(ParseDetectorList, BadEntriesNameThemselves) {
  for (const char* e : {"map", "=a.nvw", "map="}) {
    EXPECT_EQ(ErrorOf([&] { ParseDetectorList({e}, {}); }),
              std::string("--detectors ") + e + ": expected classical or NAME=WEIGHTS");
  }
  EXPECT_EQ(ErrorOf([] {
              ParseDetectorList({"a=x.nvw", "a=y.nvw"}, {});
            }),
            "--detectors: a given twice");
}

TEST(MakeDetector, OptionsMustFitTheDetector) {
  DetectorArgs c;
  c.detector = "classical";
  EXPECT_EQ(MakeDetector(c, std::nullopt)->Name(), "classical");
  c.weights = "w.nvw";
  EXPECT_EQ(ErrorOf([&] { MakeDetector(c, std::nullopt); }),
            "--weights is for --detector network only");
  DetectorArgs n;
  EXPECT_EQ(ErrorOf([&] { MakeDetector(n, std::nullopt); }),
            "--detector network needs --weights FILE (.nvw)");
  n.weights = "w.nvw";
  n.set = {"door.max_m=1"};
  EXPECT_EQ(ErrorOf([&] { MakeDetector(n, std::nullopt); }),
            "--set is for --detector classical only");
  c.weights.clear();
  c.set = {"door.widest=1"};
  EXPECT_NE(ErrorOf([&] { MakeDetector(c, std::nullopt); }).find("unknown key"), std::string::npos);
}

TEST(OperatingPoint, ThresholdElseFrameElseTrackedElseHalf) {
  const std::string path = ::testing::TempDir() + "/detector_args_op.nvw";
  nn::Network net(nn::NetworkConfig::Tiny(1));
  net.Init(1);
  const nn::ClassThresholds tracked{0.9f, 0.8f, 0.7f}, frame{0.3f, 0.2f, 0.1f};
  nn::SaveWeights(path, net, nn::ModelKind::kMap, tracked, "", frame);
  DetectorArgs a;
  a.weights = path;
  EXPECT_EQ(OperatingPoint(a), frame);
  EXPECT_EQ(TrackedOperatingPoint(a), tracked);
  nn::SaveWeights(path, net, nn::ModelKind::kMap, tracked);  // no frame thresholds
  EXPECT_EQ(OperatingPoint(a), tracked);
  nn::SaveWeights(path, net, nn::ModelKind::kMap);  // none
  EXPECT_EQ(OperatingPoint(a), (nn::ClassThresholds{0.5f, 0.5f, 0.5f}));
  EXPECT_EQ(TrackedOperatingPoint(a), (nn::ClassThresholds{0.5f, 0.5f, 0.5f}));
  a.threshold = 0.25;  // --threshold wins over the file
  nn::SaveWeights(path, net, nn::ModelKind::kMap, tracked, "", frame);
  EXPECT_EQ(OperatingPoint(a), (nn::ClassThresholds{0.25f, 0.25f, 0.25f}));
  EXPECT_EQ(TrackedOperatingPoint(a), (nn::ClassThresholds{0.25f, 0.25f, 0.25f}));
  DetectorArgs c;
  c.detector = "classical";
  EXPECT_EQ(OperatingPoint(c), (nn::ClassThresholds{0.5f, 0.5f, 0.5f}));
}

}  // namespace
}  // namespace navfeat::infer::eval
