#include "train/weights_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "sim/common/atomic_file.h"
#include "sim/common/error.h"

namespace navfeat::train {
namespace {

std::string ErrorOf(const std::string& path, Network& net) {
  try {
    LoadWeights(path, net);
  } catch (const sim::common::Error& e) {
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
    path_ = ::testing::TempDir() + "/w.nvw";
    net_.Init(3);
    net_.trunk_blocks()[0]->bn1.state.running_var[2] = 7.5f;
    SaveWeights(path_, net_);
    bytes_ = sim::common::ReadFile(path_);
  }
  void Write(const std::string& s) { sim::common::WriteFileAtomically(path_, s); }
  std::string path_;
  Network net_{NetworkConfig::Tiny(2)};
  std::string bytes_;
};

TEST_F(WeightsFileTest, RoundTripIsExact) {
  Network other(NetworkConfig::Tiny(2));
  other.Init(4);
  LoadWeights(path_, other);
  SaveWeights(path_, other);
  EXPECT_EQ(sim::common::ReadFile(path_), bytes_);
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

TEST(Description, ParsesWhatDescribeWrites) {
  const NetworkConfig c = NetworkConfig::Reference(1);
  EXPECT_EQ(ParseDescription(c.Describe()), c);
  EXPECT_THROW(ParseDescription("navfeat-rbnet branches=x"), sim::common::Error);
}

}  // namespace
}  // namespace navfeat::train
