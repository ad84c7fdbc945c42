#include "nn/weights_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "common/atomic_file.h"
#include "common/crc32.h"
#include "common/error.h"

namespace navfeat::nn {
namespace {

std::string ErrorOf(const std::string& path, Network& net) {
  try {
    LoadWeights(path, net);
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}

bool Has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

class WeightsFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One file per test: ctest runs the tests of this suite as parallel processes.
    path_ = ::testing::TempDir() + "/w_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".nvw";
    net_.Init(3);
    net_.trunk_blocks()[0]->bn1.state.running_var[2] = 7.5f;
    SaveWeights(path_, net_);
    bytes_ = common::ReadFile(path_);
  }
  void Write(const std::string& s) { common::WriteFileAtomically(path_, s); }
  std::string path_;
  Network net_{NetworkConfig::Tiny(2)};
  std::string bytes_;
};

TEST_F(WeightsFileTest, RoundTripIsExact) {
  Network other(NetworkConfig::Tiny(2));
  other.Init(4);
  LoadWeights(path_, other);
  SaveWeights(path_, other);
  EXPECT_EQ(common::ReadFile(path_), bytes_);
  EXPECT_EQ(other.trunk_blocks()[0]->bn1.state.running_var[2], 7.5f);
  EXPECT_EQ(ReadWeightsConfig(path_), NetworkConfig::Tiny(2));
}

TEST_F(WeightsFileTest, OtherArchitectureNamesBoth) {
  Network one(NetworkConfig::Tiny(1));
  const std::string e = ErrorOf(path_, one);
  EXPECT_TRUE(Has(e, path_ + ": architecture: file holds \"navfeat-rbnet branches=2")) << e;
  EXPECT_TRUE(Has(e, "the network is \"navfeat-rbnet branches=1")) << e;
}

TEST_F(WeightsFileTest, TruncatedFileSaysWhere) {
  Write(bytes_.substr(0, bytes_.size() / 2));
  const std::string e = ErrorOf(path_, net_);
  EXPECT_TRUE(Has(e, ": tensor ")) << e;
  EXPECT_TRUE(Has(e, "file truncated")) << e;
  Write(bytes_.substr(0, bytes_.size() - 2));
  EXPECT_TRUE(Has(ErrorOf(path_, net_), "checksum: file truncated"));
}

TEST_F(WeightsFileTest, FlippedByteFailsTheChecksum) {
  std::string b = bytes_;
  b[b.size() - 100] ^= 0x10;
  Write(b);
  const std::string e = ErrorOf(path_, net_);
  EXPECT_TRUE(Has(e, path_ + ": checksum: checksum mismatch")) << e;
}

TEST_F(WeightsFileTest, WrongMagicAndVersion) {
  std::string b = bytes_;
  b[0] = 'X';
  Write(b);
  EXPECT_TRUE(Has(ErrorOf(path_, net_), "header: not a navfeat weights file"));
  b = bytes_;
  b[4] = 9;
  Write(b);
  EXPECT_TRUE(Has(ErrorOf(path_, net_), "header: version 9, this build reads 1"));
}

TEST_F(WeightsFileTest, ModelKindIsRecorded) {
  EXPECT_EQ(ReadWeightsModel(path_), ModelKind::kUnknown);
  SaveWeights(path_, net_, ModelKind::kCombined);
  EXPECT_EQ(ReadWeightsModel(path_), ModelKind::kCombined);
  Network one(NetworkConfig::Tiny(1));
  EXPECT_THROW(SaveWeights(path_, one, ModelKind::kCombined), common::Error);
  SaveWeights(path_, one, ModelKind::kMap);
  EXPECT_EQ(ReadWeightsModel(path_), ModelKind::kMap);
  EXPECT_EQ(ParseModelKind("laser"), ModelKind::kLaser);
  EXPECT_EQ(ParseModelKind("Laser"), std::nullopt);
  EXPECT_EQ(BranchesOf(ModelKind::kCombined), 2);
  // An unknown kind string is named.
  std::string b = common::ReadFile(path_);
  const size_t at = b.find("map");
  b.replace(at, 3, "mop");
  Write(b);
  EXPECT_TRUE(Has(ErrorOf(path_, one), "model kind: \"mop\", expected laser"))
      << ErrorOf(path_, one);
}

TEST_F(WeightsFileTest, ThresholdsAreRecordedAndChecked) {
  EXPECT_EQ(ReadWeightsThresholds(path_), std::nullopt);
  const ClassThresholds t = {0.25f, 0.375f, 0.5f};
  SaveWeights(path_, net_, ModelKind::kCombined, t);
  EXPECT_EQ(ReadWeightsThresholds(path_), t);
  Network other(NetworkConfig::Tiny(2));
  LoadWeights(path_, other);  // the tensors are unchanged
  EXPECT_EQ(other.trunk_blocks()[0]->bn1.state.running_var[2], 7.5f);
  EXPECT_THROW(SaveWeights(path_, net_, ModelKind::kCombined, ClassThresholds{0.5f, 1.5f, 0.5f}),
               common::Error);
  EXPECT_EQ(ReadWeightsThresholds(path_), t);  // the failed save left the file alone
  // A stored value outside [0, 1] (checksum fixed) and a wrong count are named.
  std::string b = common::ReadFile(path_);
  const size_t at = b.find("combined") + 8;  // the u32 count after the kind
  const float bad = 2.0f;
  std::memcpy(&b[at + 4], &bad, 4);
  uint32_t crc = common::Crc32(b.data(), b.size() - 4);
  std::memcpy(&b[b.size() - 4], &crc, 4);
  Write(b);
  EXPECT_TRUE(Has(ErrorOf(path_, net_), "thresholds: 2.000000, expected a probability in [0, 1]"))
      << ErrorOf(path_, net_);
  const float nan = std::nanf("");
  std::memcpy(&b[at + 4], &nan, 4);
  std::memcpy(&b[b.size() - 4], &(crc = common::Crc32(b.data(), b.size() - 4)), 4);
  Write(b);
  EXPECT_TRUE(Has(ErrorOf(path_, net_), "expected a probability in [0, 1]"))
      << ErrorOf(path_, net_);
  b[at] = 2;
  Write(b);
  EXPECT_TRUE(Has(ErrorOf(path_, net_), "thresholds: 2 values, expected 0 or 3"))
      << ErrorOf(path_, net_);
}

TEST_F(WeightsFileTest, FrameThresholdsAreKeptApartFromTrackedOnes) {
  SaveWeights(path_, net_, ModelKind::kUnknown, ClassThresholds{0.4f, 0.8f, 0.9f}, "r",
              ClassThresholds{0.2f, 0.3f, 0.35f});
  EXPECT_EQ(ReadWeightsThresholds(path_), (ClassThresholds{0.4f, 0.8f, 0.9f}));
  EXPECT_EQ(ReadWeightsFrameThresholds(path_), (ClassThresholds{0.2f, 0.3f, 0.35f}));
  SaveWeights(path_, net_);
  EXPECT_EQ(ReadWeightsFrameThresholds(path_), std::nullopt);
  EXPECT_THROW(SaveWeights(path_, net_, ModelKind::kUnknown, std::nullopt, "",
                           ClassThresholds{0.2f, 1.5f, 0.3f}),
               common::Error);
}

TEST_F(WeightsFileTest, TrainingRecordRoundTrips) {
  SaveWeights(path_, net_, ModelKind::kUnknown, std::nullopt, "samples: 12\nsteps: 3\n");
  EXPECT_EQ(ReadWeightsRecord(path_), "samples: 12\nsteps: 3\n");
  Network other(NetworkConfig::Tiny(2));
  LoadWeights(path_, other);
  EXPECT_EQ(other.trunk_blocks()[0]->bn1.state.running_var[2], 7.5f);
}

TEST_F(WeightsFileTest, Version3FilesStillLoad) {
  // Version 3 = version 4 without the frame threshold count and the record length (0 here).
  std::string v3 = bytes_.substr(0, bytes_.size() - 4);
  v3[4] = 3;
  const size_t desc_len = static_cast<unsigned char>(v3[8]);
  v3.erase(12 + desc_len + 4 + 7 + 4, 8);  // after "unknown" and the threshold count
  const uint32_t crc = common::Crc32(v3.data(), v3.size());
  v3.append(reinterpret_cast<const char*>(&crc), 4);
  Write(v3);
  Network other(NetworkConfig::Tiny(2));
  LoadWeights(path_, other);
  EXPECT_EQ(ReadWeightsRecord(path_), "");
  EXPECT_EQ(other.trunk_blocks()[0]->bn1.state.running_var[2], 7.5f);
}

TEST_F(WeightsFileTest, Version2FilesStillLoad) {
  // Version 2 = version 4 without the threshold count and the record length (0 here).
  std::string v2 = bytes_.substr(0, bytes_.size() - 4);
  v2[4] = 2;
  const size_t desc_len = static_cast<unsigned char>(v2[8]);
  v2.erase(12 + desc_len + 4 + 7, 12);  // after u32 length + "unknown"
  const uint32_t crc = common::Crc32(v2.data(), v2.size());
  v2.append(reinterpret_cast<const char*>(&crc), 4);
  Write(v2);
  Network other(NetworkConfig::Tiny(2));
  LoadWeights(path_, other);
  EXPECT_EQ(ReadWeightsThresholds(path_), std::nullopt);
  EXPECT_EQ(other.trunk_blocks()[0]->bn1.state.running_var[2], 7.5f);
}

TEST_F(WeightsFileTest, Version1FilesStillLoad) {
  // Version 1 = version 4 without the model kind string, the threshold count and the record.
  std::string v1 = bytes_.substr(0, bytes_.size() - 4);
  v1[4] = 1;
  const size_t desc_len = static_cast<unsigned char>(v1[8]);
  v1.erase(12 + desc_len, 4 + 7 + 4 + 4 + 4);  // "unknown", both counts, record length
  const uint32_t crc = common::Crc32(v1.data(), v1.size());
  v1.append(reinterpret_cast<const char*>(&crc), 4);
  Write(v1);
  Network other(NetworkConfig::Tiny(2));
  LoadWeights(path_, other);
  EXPECT_EQ(ReadWeightsModel(path_), ModelKind::kUnknown);
  EXPECT_EQ(other.trunk_blocks()[0]->bn1.state.running_var[2], 7.5f);
}

// A 5 x 5 model's weights into its 10 x 10 twin: every tensor by name, the projection
// shortcut the twin does not have named as left over; any other difference is an error.
TEST_F(WeightsFileTest, AcrossTheLastStrideByName) {
  NetworkConfig c = NetworkConfig::Tiny(2);
  c.trunk_last_stride = 1;
  Network fine(c);
  EXPECT_TRUE(Has(ErrorOf(path_, fine), "architecture"));  // LoadWeights refuses it
  const std::vector<std::string> left = LoadWeightsAcrossStride(path_, fine);
  EXPECT_EQ(left, (std::vector<std::string>{
                      "trunk.rb1.shortcut.0.weight", "trunk.rb1.shortcut.1.bias",
                      "trunk.rb1.shortcut.1.running_mean", "trunk.rb1.shortcut.1.running_var",
                      "trunk.rb1.shortcut.1.weight"}));
  EXPECT_EQ(fine.trunk_blocks()[0]->bn1.state.running_var[2], 7.5f);
  const auto mine = net_.StateTensors();
  for (const auto& [name, t] : fine.StateTensors()) {
    const auto it =
        std::find_if(mine.begin(), mine.end(), [&](const auto& m) { return m.first == name; });
    ASSERT_NE(it, mine.end()) << name;
    for (int64_t i = 0; i < t->size(); ++i) ASSERT_EQ((*t)[i], (*it->second)[i]) << name;
  }
  NetworkConfig wide = c;
  wide.trunk_widths = {8, 16};
  Network other(wide);
  try {
    LoadWeightsAcrossStride(path_, other);
    ADD_FAILURE() << "another width loaded";
  } catch (const common::Error& e) {
    EXPECT_TRUE(Has(e.what(), path_ + ": architecture:")) << e.what();
    EXPECT_TRUE(Has(e.what(), "only the last trunk stride may differ")) << e.what();
  }
}

TEST(Description, ParsesWhatDescribeWrites) {
  const NetworkConfig c = NetworkConfig::Reference(1);
  EXPECT_EQ(ParseDescription(c.Describe()), c);
  // The paper's stride writes no key (every earlier file keeps its text); stride 1 does.
  EXPECT_EQ(NetworkConfig::Shipped(2).Describe(),
            "navfeat-rbnet branches=2 input=160 branch=16,32,64 trunk=128,128 head=1 outputs=6");
  const NetworkConfig fine = NetworkConfig::ShippedFine(2);
  EXPECT_EQ(fine.Describe(), NetworkConfig::Shipped(2).Describe() + " last-stride=1");
  EXPECT_EQ(ParseDescription(fine.Describe()), fine);
  EXPECT_THROW(ParseDescription(fine.Describe() + "x"), common::Error);
  EXPECT_THROW(ParseDescription(NetworkConfig::Shipped(2).Describe() + " last-stride=3"),
               common::Error);  // a stride no network takes
  EXPECT_THROW(ParseDescription(NetworkConfig::Shipped(2).Describe() + " last-stride=2"),
               common::Error);  // not the canonical text
  EXPECT_THROW(ParseDescription("navfeat-rbnet branches=x"), common::Error);
}

}  // namespace
}  // namespace navfeat::nn
