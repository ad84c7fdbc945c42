#include "dataset/loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "common/atomic_file.h"
#include "common/error.h"
#include "dataset/test_frames.h"

namespace navfeat::dataset {
namespace {

using testing::TempDir;
using testing::TinyFrame;

// 23 tiny frames in two shards; frames 0..9 train, 10..16 validation, 17.. test.
void WriteTinyDataset(const TempDir& dir) {
  std::vector<Frame> a, b;
  for (uint32_t k = 0; k < 23; ++k) {
    Frame f = TinyFrame(k);
    f.split = k < 10 ? Split::kTrain : k < 17 ? Split::kVal : Split::kTest;
    f.features[0].position_m.x() = -3.5 + 0.3 * k;  // a different target per frame
    (k < 15 ? a : b).push_back(f);
  }
  WriteShard(dir.File("a.nvfd"), a);
  WriteShard(dir.File("b.nvfd"), b);
  WriteManifest(dir.path(), {{"a.nvfd", a.size()}, {"b.nvfd", b.size()}});
}

LoaderOptions SmallOptions(int threads) {
  LoaderOptions o;
  o.batch_size = 4;
  o.threads = threads;
  o.prefetch_batches = 2;
  o.seed = 77;
  o.input.size_px = 24;
  return o;
}

std::vector<Batch> Epoch(BatchLoader& loader, uint64_t epoch) {
  loader.StartEpoch(epoch);
  std::vector<Batch> out;
  while (std::optional<Batch> b = loader.Next()) out.push_back(std::move(*b));
  return out;
}

TEST(LoaderTest, FramesOfSplit) {
  TempDir dir;
  WriteTinyDataset(dir);
  const Dataset data(dir.path());
  EXPECT_EQ(FramesOfSplit(data, Split::kVal), (std::vector<size_t>{10, 11, 12, 13, 14, 15, 16}));
  EXPECT_EQ(FramesOfSplit(data, std::nullopt).size(), 23u);
}

TEST(LoaderTest, SameBatchesWhateverTheThreadCount) {
  TempDir dir;
  WriteTinyDataset(dir);
  const Dataset data(dir.path());
  const std::vector<size_t> frames = FramesOfSplit(data, std::nullopt);
  BatchLoader one(data, frames, SmallOptions(1)), three(data, frames, SmallOptions(3));
  const std::vector<Batch> a = Epoch(one, 5), b = Epoch(three, 5);
  ASSERT_EQ(a.size(), 6u);  // 23 frames in batches of 4: the last holds 3
  ASSERT_EQ(b.size(), 6u);
  EXPECT_EQ(a.back().size, 3);
  std::vector<size_t> seen;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].frames, b[i].frames);
    EXPECT_EQ(a[i].laser, b[i].laser);
    EXPECT_EQ(a[i].gmap, b[i].gmap);
    EXPECT_EQ(a[i].targets, b[i].targets);
    EXPECT_EQ(a[i].laser.size(), a[i].size * 24u * 24u);
    EXPECT_EQ(a[i].targets.size(), a[i].size * 150u);
    seen.insert(seen.end(), a[i].frames.begin(), a[i].frames.end());
  }
  std::vector<size_t> sorted = seen;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, frames);  // a permutation
  EXPECT_NE(seen, frames);    // shuffled
  // Another epoch: another order and other augmentations; the same epoch again: the same.
  const std::vector<Batch> c = Epoch(one, 6);
  EXPECT_NE(c[0].frames, a[0].frames);
  EXPECT_EQ(Epoch(three, 5)[2].gmap, a[2].gmap);
}

TEST(LoaderTest, EvaluationIsUnaugmentedAndInOrder) {
  TempDir dir;
  WriteTinyDataset(dir);
  const Dataset data(dir.path());
  LoaderOptions o = SmallOptions(2);
  o.shuffle = false;
  o.augment = false;
  o.drop_last = true;
  BatchLoader loader(data, FramesOfSplit(data, Split::kVal), o);
  const std::vector<Batch> batches = Epoch(loader, 0);
  ASSERT_EQ(batches.size(), 1u);  // 7 validation frames, batches of 4, the partial dropped
  EXPECT_EQ(batches[0].frames, (std::vector<size_t>{10, 11, 12, 13}));
  const Sample s = MakeSample(data.Read(11), Similarity{}, o.input);
  const size_t px = 24 * 24;
  EXPECT_TRUE(std::equal(s.laser.begin(), s.laser.end(), batches[0].laser.begin() + px));
  EXPECT_TRUE(std::equal(s.gmap.begin(), s.gmap.end(), batches[0].gmap.begin() + px));
  std::vector<float> t(150);
  EncodeTargets(s.features, o.grid, t.data());
  EXPECT_TRUE(std::equal(t.begin(), t.end(), batches[0].targets.begin() + 150));
  EXPECT_EQ(batches[0].transforms[1].scale, 1.0);
}

TEST(LoaderTest, CorruptShardErrorReachesTheConsumer) {
  TempDir dir;
  WriteTinyDataset(dir);
  std::string bytes = common::ReadFile(dir.File("b.nvfd"));
  const size_t record = EncodeFrame(TinyFrame(0)).size();
  bytes[32 + 8 * 16 + 3 * record + 170] ^= 4;  // frame 3 of shard b = global frame 18
  common::WriteFileAtomically(dir.File("b.nvfd"), bytes);
  const Dataset data(dir.path());
  LoaderOptions o = SmallOptions(2);
  o.shuffle = false;
  BatchLoader loader(data, FramesOfSplit(data, std::nullopt), o);
  loader.StartEpoch(0);
  for (int b = 0; b < 4; ++b) ASSERT_TRUE(loader.Next().has_value());  // frames 0..15
  EXPECT_THAT([&] { loader.Next(); },
              ::testing::ThrowsMessage<common::Error>(::testing::AllOf(
                  ::testing::HasSubstr(dir.File("b.nvfd")), ::testing::HasSubstr("frame 3"))));
}

// An 8 x 8 m GMap known (free) on the robot's left half only, a closed room on the left and
// a corridor on the right: with observable targets only the first is a target and the
// second's cell is left out of the loss.
TEST(LoaderTest, UnobservableLabelsAreNeitherPositiveNorNegative) {
  TempDir dir;
  Frame f = TinyFrame(0);
  f.split = Split::kTrain;
  f.scan.ranges_m.clear();
  f.scan.angles_rad.clear();
  f.gmap.height_px = f.gmap.width_px = 16;
  f.gmap.resolution_m = 0.5;
  f.gmap.cells.assign(256, -1);
  for (int r = 0; r < 16; ++r)
    for (int c = 0; c < 8; ++c) f.gmap.cells[r * 16 + c] = 0;  // columns 0..7: robot left
  FrameFeature left, right;
  left.cls = FeatureClass::kClosedRoom;
  left.position_m = {1.0, 2.0};  // cell (1, 1) of the 5 x 5 grid
  right.cls = FeatureClass::kCorridor;
  right.position_m = {1.0, -2.0};  // cell (1, 3)
  f.features = {left, right};
  WriteShard(dir.File("a.nvfd"), {f});
  WriteManifest(dir.path(), {{"a.nvfd", 1}});
  const Dataset data(dir.path());
  LoaderOptions o = SmallOptions(1);
  o.augment = false;
  o.shuffle = false;
  auto cell = [](const Batch& b, int row, int col) {
    return b.targets.data() + (row * 5 + col) * 6;
  };
  auto weight = [](const Batch& b, int row, int col) { return b.target_weight[row * 5 + col]; };
  {
    BatchLoader paper(data, {0}, o);
    const Batch b = Epoch(paper, 0)[0];
    EXPECT_EQ(cell(b, 1, 1)[0], 1.0f);
    EXPECT_EQ(cell(b, 1, 3)[0], 1.0f);
    EXPECT_EQ(std::count(b.target_weight.begin(), b.target_weight.end(), 1.0f), 25);
    EXPECT_EQ(b.unobservable, 0);
    EXPECT_EQ(b.positives, (std::array<int, 3>{1, 0, 1}));
  }
  o.observed_in = ObservedIn::kGmap;
  BatchLoader loader(data, {0}, o);
  const Batch b = Epoch(loader, 0)[0];
  EXPECT_EQ(cell(b, 1, 1)[0], 1.0f);
  EXPECT_EQ(cell(b, 1, 1)[3], 1.0f);  // closed_room
  EXPECT_EQ(cell(b, 1, 3)[0], 0.0f);
  EXPECT_EQ(weight(b, 1, 3), 0.0f);
  EXPECT_EQ(weight(b, 1, 1), 1.0f);
  EXPECT_EQ(std::count(b.target_weight.begin(), b.target_weight.end(), 1.0f), 24);
  EXPECT_EQ(b.unobservable, 1);
  EXPECT_EQ(b.positives, (std::array<int, 3>{1, 0, 0}));
  // The laser saw nothing (no beams): neither label is observable there.
  o.observed_in = ObservedIn::kLaser;
  BatchLoader laser(data, {0}, o);
  EXPECT_EQ(Epoch(laser, 0)[0].unobservable, 2);
  o.observed_in = ObservedIn::kLaserOrGmap;
  BatchLoader either(data, {0}, o);
  EXPECT_EQ(Epoch(either, 0)[0].unobservable, 1);
}

}  // namespace
}  // namespace navfeat::dataset
