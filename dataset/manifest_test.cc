#include "dataset/manifest.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "dataset/test_frames.h"

namespace navfeat::dataset {
namespace {

using ::testing::HasSubstr;
using testing::TempDir;
using testing::TinyFrame;

std::vector<Frame> ThreeFrames() { return {TinyFrame(0), TinyFrame(1), TinyFrame(2)}; }

TEST(ManifestTest, DatasetNumbersFramesAcrossShards) {
  TempDir dir;
  WriteShard(dir.File("s0.nvfd"), ThreeFrames());
  WriteShard(dir.File("s1.nvfd"), {TinyFrame(9)});
  WriteManifest(dir.path(), {{"s0.nvfd", 3}, {"s1.nvfd", 1}});
  Dataset data(dir.path());
  ASSERT_EQ(data.size(), 4u);
  EXPECT_EQ(data.Read(3), TinyFrame(9));
  EXPECT_EQ(data.Read(1), TinyFrame(1));
  EXPECT_EQ(data.Locate(3), std::make_pair(size_t{1}, size_t{0}));
  EXPECT_THROW(data.Read(4), common::Error);
  // The manifest's frame count must match the shard.
  WriteManifest(dir.path(), {{"s0.nvfd", 2}});
  EXPECT_THAT([&] { Dataset{dir.path()}; },
              ::testing::ThrowsMessage<common::Error>(HasSubstr("s0.nvfd")));
}

}  // namespace
}  // namespace navfeat::dataset
