#include "dataset/merge.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.h"
#include "dataset/manifest.h"
#include "dataset/test_frames.h"

namespace navfeat::dataset {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::TempDir;
using testing::TinyFrame;

void Make(const std::string& dir,
          const std::vector<std::pair<std::string, std::vector<Frame>>>& s) {
  fs::create_directories(dir);
  std::vector<ShardInfo> info;
  for (const auto& [name, frames] : s) {
    WriteShard(dir + "/" + name, frames);
    info.push_back({name, frames.size()});
  }
  WriteManifest(dir, info);
}

TEST(MergeDatasetsTest, InputsInOrderFramesUnchanged) {
  TempDir dir;
  Make(dir.File("a"), {{"a0.nvfd", {TinyFrame(0), TinyFrame(1)}}, {"a1.nvfd", {TinyFrame(2)}}});
  Make(dir.File("b"), {{"b0.nvfd", {TinyFrame(7)}}});
  const MergeSummary m = MergeDatasets({dir.File("b"), dir.File("a")}, dir.File("ab"));
  EXPECT_EQ(m.frames, 4u);
  EXPECT_EQ(m.shards, 3u);
  const Dataset ab(dir.File("ab"));
  ASSERT_EQ(ab.size(), 4u);
  EXPECT_EQ(ab.Read(0), TinyFrame(7));  // b first, as given
  EXPECT_EQ(ab.Read(1), TinyFrame(0));
  EXPECT_EQ(ab.Read(3), TinyFrame(2));
  EXPECT_TRUE(fs::exists(dir.File("ab/merge.json")));
  // Nothing else in the parent folder: the temporary folder was renamed.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) entries += !e.path().empty();
  EXPECT_EQ(entries, 3);
}

TEST(MergeDatasetsTest, ErrorsNameTheFolderAndLeaveNothing) {
  TempDir dir;
  Make(dir.File("a"), {{"s.nvfd", {TinyFrame(0)}}});
  Make(dir.File("b"), {{"s.nvfd", {TinyFrame(1)}}});
  EXPECT_THAT(
      [&] {
        MergeDatasets({dir.File("a"), dir.File("b")}, dir.File("out"));
      },
      ::testing::ThrowsMessage<common::Error>(HasSubstr("also in " + dir.File("a"))));
  EXPECT_FALSE(fs::exists(dir.File("out")));
  EXPECT_THAT(
      [&] {
        MergeDatasets({dir.File("a"), dir.File("missing")}, dir.File("out"));
      },
      ::testing::ThrowsMessage<common::Error>(HasSubstr("missing")));
  EXPECT_FALSE(fs::exists(dir.File("out")));
  EXPECT_THAT([&] { MergeDatasets({dir.File("a")}, dir.File("b")); },
              ::testing::ThrowsMessage<common::Error>(HasSubstr("already exists")));
  EXPECT_THROW(MergeDatasets({}, dir.File("out")), common::Error);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) entries += !e.path().empty();
  EXPECT_EQ(entries, 2);
}

}  // namespace
}  // namespace navfeat::dataset
