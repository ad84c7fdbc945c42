#include "infer/detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <type_traits>

#include "common/error.h"
#include "dataset/augment.h"
#include "nn/inference.h"
#include "nn/network.h"
#include "nn/weights_file.h"

namespace navfeat::infer {
namespace {

constexpr int kG = 5;  // the reference 5 x 5 grid

// A raw [6, 5, 5] output of zeros, then set cell (r, c) channel k.
std::vector<float> Raw() { return std::vector<float>(6 * kG * kG, 0.0f); }
void Set(std::vector<float>& raw, int k, int r, int c, float v) { raw[(k * kG + r) * kG + c] = v; }

TEST(ActivateOutput, SigmoidAndSoftmaxPerCell) {
  std::vector<float> raw = Raw();
  Set(raw, 0, 1, 2, std::log(3.0f));   // sigmoid = 0.75
  Set(raw, 1, 1, 2, 0.0f);             // x = 0.5
  Set(raw, 2, 1, 2, -std::log(3.0f));  // y = 0.25
  Set(raw, 3, 1, 2, 0.0f);
  Set(raw, 4, 1, 2, std::log(2.0f));  // class scores 1 : 2 : 1 -> 0.25, 0.5, 0.25
  Set(raw, 5, 1, 2, 0.0f);
  std::vector<float> cells(kG * kG * 6);
  ActivateOutput(raw.data(), kG, cells.data());
  const float* c = &cells[(1 * kG + 2) * 6];
  EXPECT_NEAR(c[0], 0.75f, 1e-6);
  EXPECT_NEAR(c[1], 0.5f, 1e-6);
  EXPECT_NEAR(c[2], 0.25f, 1e-6);
  EXPECT_NEAR(c[3], 0.25f, 1e-6);
  EXPECT_NEAR(c[4], 0.5f, 1e-6);
  EXPECT_NEAR(c[5], 0.25f, 1e-6);
  // An untouched cell: sigmoid(0) = 0.5, uniform classes.
  EXPECT_FLOAT_EQ(cells[0], 0.5f);
  EXPECT_NEAR(cells[3], 1.0f / 3, 1e-6);
}

TEST(ActivateOutput, HugeScoresDoNotOverflow) {
  std::vector<float> raw = Raw();
  Set(raw, 3, 0, 0, 1000.0f);
  Set(raw, 4, 0, 0, 999.0f);
  std::vector<float> cells(kG * kG * 6);
  ActivateOutput(raw.data(), kG, cells.data());
  EXPECT_NEAR(cells[3], 1.0f / (1.0f + std::exp(-1.0f)), 1e-6);
  EXPECT_NEAR(cells[5], 0.0f, 1e-6);
}

// Decoding a hand-made output: P = 0.75 * 0.5 = 0.375 for the open room of cell (1, 2),
// at x = 0.5, y = 0.25 in the cell: robot x = 4 - (1 + 0.25) * 1.6 = 2, y = 4 - 2.5 * 1.6 = 0.
TEST(Decode, PositionProbabilityAndMapFrame) {
  std::vector<float> raw = Raw();
  for (int r = 0; r < kG; ++r) {
    for (int c = 0; c < kG; ++c) Set(raw, 0, r, c, -20.0f);  // nothing elsewhere
  }
  Set(raw, 0, 1, 2, std::log(3.0f));
  Set(raw, 2, 1, 2, -std::log(3.0f));
  Set(raw, 4, 1, 2, std::log(2.0f));
  std::vector<float> cells(kG * kG * 6);
  ActivateOutput(raw.data(), kG, cells.data());
  dataset::GridOptions grid;
  const Pose2 robot(10.0, 5.0, M_PI / 2);  // facing +y
  std::vector<Detection> d =
      PlaceDetections(dataset::DecodeTargets(cells.data(), grid, 0.3f), robot);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].cls, FeatureClass::kOpenRoom);
  EXPECT_NEAR(d[0].probability, 0.375f, 1e-6);
  EXPECT_NEAR(d[0].class_probability[0], 0.1875f, 1e-6);
  EXPECT_NEAR(d[0].position_robot_m.x(), 2.0, 1e-6);
  EXPECT_NEAR(d[0].position_robot_m.y(), 0.0, 1e-6);
  EXPECT_NEAR(d[0].position_map_m.x(), 10.0, 1e-6);  // 2 m ahead = +y
  EXPECT_NEAR(d[0].position_map_m.y(), 7.0, 1e-6);
  EXPECT_EQ(d[0].row, 1);
  EXPECT_EQ(d[0].col, 2);
  // The threshold is on P(class): 0.375 passes 0.375, not 0.38.
  EXPECT_EQ(dataset::DecodeTargets(cells.data(), grid, 0.375f).size(), 1u);
  EXPECT_TRUE(dataset::DecodeTargets(cells.data(), grid, 0.38f).empty());
  const dataset::Detection back = d[0].ToDatasetDetection();
  EXPECT_EQ(back.position_m, d[0].position_robot_m);
  EXPECT_EQ(back.class_probability, d[0].class_probability);
}

dataset::Detection At(FeatureClass cls, float p, double x_m, double y_m, int row) {
  dataset::Detection d;
  d.cls = cls;
  d.probability = p;
  d.position_m = {x_m, y_m};
  d.row = row;
  return d;
}

// One door seen from two cells 0.5 m apart: the less probable goes. A corridor mouth 0.5 m
// from a door stays (another class), and so do two mouths 0.9 m apart. Output in cell order.
TEST(SuppressDuplicates, PerClassByFallingProbability) {
  using enum FeatureClass;
  const std::vector<dataset::Detection> in = {
      At(kOpenRoom, 0.6f, 0.0, 0.0, 0),  At(kOpenRoom, 0.9f, 0.5, 0.0, 1),
      At(kCorridor, 0.7f, 0.0, 0.5, 2),  At(kCorridor, 0.8f, 0.9, 0.5, 3),
      At(kOpenRoom, 0.95f, 3.0, 0.0, 4), At(kOpenRoom, 0.5f, 3.69, 0.0, 5),
  };
  const std::vector<dataset::Detection> out = SuppressDuplicates(in, 0.7);
  std::vector<int> rows;
  for (const auto& d : out) rows.push_back(d.row);
  EXPECT_EQ(rows, (std::vector<int>{1, 2, 3, 4}));
  // A chain: 0 suppresses 1, and 1 (dropped) does not suppress 2.
  const std::vector<dataset::Detection> chain = {At(kClosedRoom, 0.9f, 0.0, 0.0, 0),
                                                 At(kClosedRoom, 0.8f, 0.6, 0.0, 1),
                                                 At(kClosedRoom, 0.7f, 1.2, 0.0, 2)};
  EXPECT_EQ(SuppressDuplicates(chain, 0.7).size(), 2u);
  EXPECT_EQ(SuppressDuplicates(chain, 0.0).size(), 3u);
  // Thresholding after suppression keeps what suppression after thresholding keeps.
  for (float t : {0.55f, 0.75f, 0.85f}) {
    std::vector<dataset::Detection> above;
    for (const auto& d : in)
      if (d.probability >= t) above.push_back(d);
    std::vector<int> a, b;
    for (const auto& d : SuppressDuplicates(above, 0.7)) a.push_back(d.row);
    for (const auto& d : out)
      if (d.probability >= t) b.push_back(d.row);
    EXPECT_EQ(a, b) << t;
  }
}

TEST(ModelKind, NamesAndBranches) {
  EXPECT_EQ(ParseModelKind("laser"), ModelKind::kLaser);
  EXPECT_EQ(ParseModelKind("combined"), ModelKind::kCombined);
  EXPECT_FALSE(ParseModelKind("Laser").has_value());
  EXPECT_STREQ(ModelKindName(ModelKind::kMap), "map");
  EXPECT_EQ(BranchesOf(ModelKind::kCombined), 2);
  EXPECT_EQ(BranchesOf(ModelKind::kMap), 1);
  // One enum for training and the runtime: the kind a weights file records is the kind
  // the detector reports.
  static_assert(std::is_same_v<ModelKind, nn::ModelKind>);
  EXPECT_EQ(ParseModelKind("unknown"), ModelKind::kUnknown);
  EXPECT_EQ(ParseKnownModelKind("map"), ModelKind::kMap);
  try {
    ParseKnownModelKind("unknown", "--model");
    FAIL() << "unknown is not a model to run";
  } catch (const common::Error& e) {
    EXPECT_STREQ(e.what(), "--model unknown: expected laser, map or combined");
  }
  EXPECT_THROW(ParseKnownModelKind("Laser"), common::Error);
}

// A frame with a scan of 4 beams and a small GMap holding a wall.
DetectorInput TinyInput() {
  DetectorInput in;
  in.robot_pose = Pose2(1.0, 2.0, 0.3);
  in.scan.range_max_m = 20.0f;
  for (int i = 0; i < 4; ++i) {
    in.scan.angles_rad.push_back(-1.0f + 0.6f * i);
    in.scan.ranges_m.push_back(i == 2 ? 20.0f : 2.0f + i);
  }
  in.gmap.height_px = in.gmap.width_px = 40;
  in.gmap.resolution_m = 0.2;
  in.gmap.cells.assign(40 * 40, 0);
  for (int c = 0; c < 40; ++c) in.gmap.at(5, c) = 100;
  for (int r = 30; r < 40; ++r) in.gmap.at(r, 3) = -1;
  return in;
}

std::unique_ptr<nn::Network> TinyNet(int branches, uint64_t seed) {
  auto net = std::make_unique<nn::Network>(nn::NetworkConfig::Tiny(branches));
  net->Init(seed);
  return net;
}

// The inputs are the training ones without augmentation (dataset::MakeSample, identity).
TEST(NetworkDetector, InputsAreTheTrainingInputs) {
  const DetectorInput in = TinyInput();
  dataset::Frame frame;
  frame.scan = in.scan;
  frame.gmap = in.gmap;
  dataset::InputOptions input;
  input.size_px = nn::NetworkConfig::Tiny(2).input_size;
  const dataset::Sample s = dataset::MakeSample(frame, dataset::Similarity{}, input);
  NetworkDetectorOptions o;
  o.kind = ModelKind::kCombined;
  NetworkDetector combined(TinyNet(2, 1), o);
  const auto images = combined.BuildInputs(in);
  ASSERT_EQ(images.size(), 2u);
  EXPECT_EQ(images[0], s.laser);  // branch 0 = laser
  EXPECT_EQ(images[1], s.gmap);   // branch 1 = GMap
  o.kind = ModelKind::kMap;
  NetworkDetector map_only(TinyNet(1, 1), o);
  const auto m = map_only.BuildInputs(in);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], s.gmap);
  o.kind = ModelKind::kLaser;
  NetworkDetector laser_only(TinyNet(1, 1), o);
  EXPECT_EQ(laser_only.BuildInputs(in)[0], s.laser);
  EXPECT_EQ(laser_only.Name(), "network:laser");
}

// Detect() = engine output, activated, decoded: checked against a second engine run by hand.
TEST(NetworkDetector, DetectDecodesTheEngineOutput) {
  NetworkDetectorOptions o;
  o.kind = ModelKind::kCombined;
  o.threshold = 0.0f;  // every cell
  NetworkDetector det(TinyNet(2, 7), o);
  const DetectorInput in = TinyInput();
  const std::vector<Detection> d = det.Detect(in);
  EXPECT_EQ(d.size(), 4u);  // the tiny net's 2 x 2 grid

  nn::Network net(nn::NetworkConfig::Tiny(2));
  net.Init(7);
  nn::InferenceEngine engine(net, 1);
  const auto images = det.BuildInputs(in);
  nn::Tensor x0(1, 1, 40, 40), x1(1, 1, 40, 40);
  std::copy(images[0].begin(), images[0].end(), x0.data());
  std::copy(images[1].begin(), images[1].end(), x1.data());
  const nn::Tensor& raw = engine.Run({&x0, &x1});
  std::vector<float> cells(2 * 2 * 6);
  ActivateOutput(raw.data(), 2, cells.data());
  EXPECT_EQ(cells, det.last_output());
  dataset::GridOptions g;
  g.cells = 2;
  const auto want = dataset::DecodeTargets(cells.data(), g, 0.0f);
  ASSERT_EQ(want.size(), d.size());
  for (size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(d[i].cls, want[i].cls);
    EXPECT_EQ(d[i].probability, want[i].probability);
    EXPECT_EQ(d[i].position_robot_m, want[i].position_m);
    EXPECT_EQ(d[i].position_map_m, in.robot_pose.Apply(want[i].position_m));
  }
  // Same input, same output.
  EXPECT_EQ(det.Detect(in).size(), d.size());
  EXPECT_EQ(det.last_output(), cells);
}

// With two threads the Combined model builds its two images side by side and runs its
// branches side by side: the output is the same bytes as on one thread.
TEST(NetworkDetector, TwoThreadsSameBytesAsOne) {
  const DetectorInput in = TinyInput();
  std::vector<float> outputs[2];
  for (int threads : {1, 2}) {
    NetworkDetectorOptions o;
    o.kind = ModelKind::kCombined;
    o.threads = threads;
    NetworkDetector det(TinyNet(2, 7), o);
    det.Detect(in);
    outputs[threads - 1] = det.last_output();
  }
  EXPECT_EQ(outputs[0], outputs[1]);
}

// The weights file's per-class thresholds apply by default; --threshold replaces them.
TEST(NetworkDetector, PerClassThresholdsFromTheWeightsFile) {
  const std::string dir = testing::TempDir() + "/detector_test";
  std::filesystem::create_directories(dir);
  nn::Network net(nn::NetworkConfig::Tiny(2));
  net.Init(7);
  // Each cell's most probable class, at threshold 0 (every cell).
  NetworkDetectorOptions all;
  all.threshold = 0.0f;
  nn::SaveWeights(dir + "/plain.nvw", net, nn::ModelKind::kCombined);
  NetworkDetector every(dir + "/plain.nvw", all);
  const DetectorInput in = TinyInput();
  const std::vector<Detection> cells = every.Detect(in);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(NetworkDetector(dir + "/plain.nvw").thresholds(),
            (nn::ClassThresholds{0.5f, 0.5f, 0.5f}));  // no thresholds recorded
  // Keep only the class of cell 0 (threshold 0); the others at 1 (an untrained P < 1).
  const int keep = static_cast<int>(cells[0].cls);
  nn::ClassThresholds t = {1.0f, 1.0f, 1.0f};
  t[keep] = 0.0f;
  nn::SaveWeights(dir + "/calibrated.nvw", net, nn::ModelKind::kCombined, t);
  NetworkDetector calibrated(dir + "/calibrated.nvw");
  EXPECT_EQ(calibrated.thresholds(), t);
  const std::vector<Detection> kept = calibrated.Detect(in);
  size_t want = 0;
  for (const Detection& d : cells) want += static_cast<int>(d.cls) == keep;  // P < 1 here
  ASSERT_EQ(kept.size(), want);
  for (const Detection& d : kept) EXPECT_EQ(static_cast<int>(d.cls), keep);
  // An explicit threshold replaces the file's.
  EXPECT_EQ(NetworkDetector(dir + "/calibrated.nvw", all).Detect(in).size(), 4u);
}

TEST(NetworkDetector, LoadsWeightsAndTheirKind) {
  const std::string dir = testing::TempDir() + "/detector_test";
  std::filesystem::create_directories(dir);
  nn::Network net(nn::NetworkConfig::Tiny(1));
  net.Init(3);
  nn::SaveWeights(dir + "/map.nvw", net, nn::ModelKind::kMap);
  nn::SaveWeights(dir + "/unknown.nvw", net, nn::ModelKind::kUnknown);
  NetworkDetector d(dir + "/map.nvw");
  EXPECT_EQ(d.kind(), ModelKind::kMap);
  EXPECT_EQ(d.config(), nn::NetworkConfig::Tiny(1));
  EXPECT_EQ(d.grid().cells, 2);
  // A one-branch file without a kind needs one; a kind must fit the branches.
  EXPECT_THROW(NetworkDetector(dir + "/unknown.nvw"), common::Error);
  NetworkDetectorOptions o;
  o.kind = ModelKind::kLaser;
  EXPECT_EQ(NetworkDetector(dir + "/unknown.nvw", o).kind(), ModelKind::kLaser);
  o.kind = ModelKind::kCombined;
  try {
    NetworkDetector bad(dir + "/map.nvw", o);
    FAIL() << "combined on a one-branch file";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("map.nvw"), std::string::npos) << e.what();
  }
  // A kind that contradicts the recorded one, or kUnknown, is refused.
  o.kind = ModelKind::kLaser;
  try {
    NetworkDetector bad(dir + "/map.nvw", o);
    FAIL() << "laser on a file recording map";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("holds the map model, not the laser one"),
              std::string::npos)
        << e.what();
  }
  o.kind = ModelKind::kUnknown;
  EXPECT_THROW(NetworkDetector(dir + "/unknown.nvw", o), common::Error);
  EXPECT_THROW(NetworkDetector(dir + "/missing.nvw"), common::Error);
}

}  // namespace
}  // namespace navfeat::infer
