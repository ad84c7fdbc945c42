#include "train/checkpoint.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::train {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const common::Error& e) {
    return e.what();
  }
  return "(no error)";
}

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() /
             ("navfeat_checkpoint_test_" + std::to_string(::getpid()) + ".nvck"))
                .string();
    net_.Init(1);
    best_.Init(2);
    net_.trunk_blocks()[1]->bn2.state.running_mean[3] = 0.375f;
    opt_.square_avg(2)[1] = 0.5f;
    opt_.acc_delta(4)[0] = 0.25f;
    info_.setup = {{"model", "combined"}, {"batch", "60"}};
    info_.epochs_done = 2;
    info_.best_epoch = 1;
    info_.best_val_total = 1.0 / 3.0;
    EpochRecord r;
    r.epoch = 1;
    r.steps = 7;
    r.train = {0.1, 0.2, 0.3, 0.4};
    r.val = {1.0 / 3.0, 0.5, 0.6, 0.7};
    r.samples_per_s = 1.0 / 7.0;
    info_.log = {r, r};
    info_.log[1].epoch = 2;
    SaveCheckpoint(path_, info_, net_, opt_, best_);
    bytes_ = common::ReadFile(path_);
  }
  void TearDown() override { std::filesystem::remove(path_); }

  std::string path_, bytes_;
  nn::Network net_{nn::NetworkConfig::Tiny(2)}, best_{nn::NetworkConfig::Tiny(2)};
  nn::Adadelta opt_{net_.Parameters()};
  CheckpointInfo info_;
};

TEST_F(CheckpointTest, RoundTripIsExact) {
  nn::Network net(nn::NetworkConfig::Tiny(2)), best(nn::NetworkConfig::Tiny(2));
  nn::Adadelta opt(net.Parameters());
  const CheckpointInfo got = LoadCheckpoint(path_, info_.setup, net, opt, best);
  EXPECT_EQ(got.epochs_done, 2);
  EXPECT_EQ(got.best_epoch, 1);
  EXPECT_EQ(got.best_val_total, 1.0 / 3.0);  // exact: hex floats
  ASSERT_EQ(got.log.size(), 2u);
  EXPECT_EQ(got.log[1].epoch, 2);
  EXPECT_EQ(got.log[0].steps, 7);
  EXPECT_EQ(got.log[0].samples_per_s, 1.0 / 7.0);
  EXPECT_EQ(got.log[1].val.conf, 0.7);
  EXPECT_EQ(net.trunk_blocks()[1]->bn2.state.running_mean[3], 0.375f);
  EXPECT_EQ(opt.square_avg(2)[1], 0.5f);
  EXPECT_EQ(opt.acc_delta(4)[0], 0.25f);
  const auto a = best.StateTensors(), b = best_.StateTensors();
  for (size_t i = 0; i < a.size(); ++i)
    for (int64_t k = 0; k < a[i].second->size(); ++k)
      ASSERT_EQ((*a[i].second)[k], (*b[i].second)[k]) << a[i].first;
  SaveCheckpoint(path_, got, net, opt, best);
  EXPECT_EQ(common::ReadFile(path_), bytes_);
}

TEST_F(CheckpointTest, OtherSetupNamesTheKeyAndBothValues) {
  nn::Network net(nn::NetworkConfig::Tiny(2)), best(nn::NetworkConfig::Tiny(2));
  nn::Adadelta opt(net.Parameters());
  const float before = net.head_weight().value[0];
  const std::string e = ErrorOf([&] {
    LoadCheckpoint(path_, {{"model", "combined"}, {"batch", "30"}}, net, opt, best);
  });
  EXPECT_NE(e.find(path_ + ": batch: the checkpoint was trained with \"60\", this command has "
                           "\"30\""),
            std::string::npos)
      << e;
  EXPECT_EQ(net.head_weight().value[0], before);  // unchanged
  const std::string missing = ErrorOf([&] {
    LoadCheckpoint(path_, {{"seed", "1"}}, net, opt, best);
  });
  EXPECT_NE(missing.find(": seed: the checkpoint was trained with \"(none)\""), std::string::npos)
      << missing;
}

TEST_F(CheckpointTest, OtherArchitectureNamesTheTensor) {
  nn::NetworkConfig c = nn::NetworkConfig::Tiny(2);
  c.trunk_widths = {8, 16};
  nn::Network net(c), best(c);
  nn::Adadelta opt(net.Parameters());
  const std::string e = ErrorOf([&] { LoadCheckpoint(path_, info_.setup, net, opt, best); });
  EXPECT_NE(e.find(path_ + ": net/trunk.rb1.conv1.weight: shape [8,8,3,3], expected [16,8,3,3]"),
            std::string::npos)
      << e;
}

TEST_F(CheckpointTest, CorruptAndTruncatedFilesFailTheChecksum) {
  nn::Network net(nn::NetworkConfig::Tiny(2)), best(nn::NetworkConfig::Tiny(2));
  nn::Adadelta opt(net.Parameters());
  std::string b = bytes_;
  b[b.size() / 2] ^= 0x01;
  common::WriteFileAtomically(path_, b);
  EXPECT_EQ(ErrorOf([&] { LoadCheckpoint(path_, info_.setup, net, opt, best); }),
            path_ + ": checksum: checksum mismatch: file truncated or corrupt");
  common::WriteFileAtomically(path_, bytes_.substr(0, bytes_.size() - 10));
  EXPECT_EQ(ErrorOf([&] { LoadCheckpoint(path_, info_.setup, net, opt, best); }),
            path_ + ": checksum: checksum mismatch: file truncated or corrupt");
  b = bytes_;
  b[0] = 'X';
  common::WriteFileAtomically(path_, b);
  EXPECT_EQ(ErrorOf([&] { LoadCheckpoint(path_, info_.setup, net, opt, best); }),
            path_ + ": header: not a navfeat checkpoint (magic NVCK expected)");
}

}  // namespace
}  // namespace navfeat::train
