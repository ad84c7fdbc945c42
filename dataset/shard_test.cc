#include "dataset/shard.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "common/atomic_file.h"
#include "common/crc32.h"
#include "common/error.h"
#include "dataset/test_frames.h"

namespace navfeat::dataset {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::TempDir;
using testing::TinyFrame;

std::vector<Frame> ThreeFrames() { return {TinyFrame(0), TinyFrame(1), TinyFrame(2)}; }

TEST(ShardTest, FrameRoundTrips) {
  const Frame f = TinyFrame(5);
  const std::string rec = EncodeFrame(f);
  // 160 header + 3*4 + 3*4 ranges/angles + runs (values + lengths) + 2*64 + name.
  EXPECT_EQ(rec.substr(0, 4), "FRM1");
  EXPECT_EQ(DecodeFrame(rec, "x", 0), f);
  Frame no_split = f;
  no_split.split.reset();
  no_split.features[0].door.reset();
  EXPECT_EQ(DecodeFrame(EncodeFrame(no_split), "x", 0), no_split);
}

TEST(ShardTest, RunLengthEncodingOfTheTinyMap) {
  // Row-major cells of TinyFrame(0): runs -1x4, 0x5, 100x3, -1, 50, 0x2, -1x7, 0 -> 8 runs.
  const std::string rec = EncodeFrame(TinyFrame(0));
  uint32_t runs;
  std::memcpy(&runs, rec.data() + 16, 4);
  EXPECT_EQ(runs, 8u);
  uint32_t runs_offset, lengths_offset;
  std::memcpy(&runs_offset, rec.data() + 48 + 8, 4);
  std::memcpy(&lengths_offset, rec.data() + 48 + 12, 4);
  EXPECT_EQ(runs_offset, 160u + 24u);
  EXPECT_EQ(lengths_offset, runs_offset + 8u);
  uint16_t first_len;
  std::memcpy(&first_len, rec.data() + lengths_offset, 2);
  EXPECT_EQ(first_len, 4);
}

TEST(ShardTest, WritesReadsAndIsByteIdenticalTwice) {
  TempDir dir;
  WriteShard(dir.File("a.nvfd"), ThreeFrames());
  WriteShard(dir.File("b.nvfd"), ThreeFrames());
  const std::string a = common::ReadFile(dir.File("a.nvfd"));
  EXPECT_EQ(a, common::ReadFile(dir.File("b.nvfd")));
  EXPECT_EQ(a, EncodeShard(ThreeFrames()));
  EXPECT_EQ(a.substr(0, 8), "NAVFEATD");
  ShardReader reader(dir.File("a.nvfd"));
  ASSERT_EQ(reader.num_frames(), 3u);
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(reader.ReadFrame(k), TinyFrame(k));
  EXPECT_EQ(reader.ReadInfo(2).step, 2u);
  EXPECT_EQ(reader.ReadInfo(2).split, Split::kVal);
  EXPECT_EQ(reader.ReadInfo(2).num_features, 2u);
  // No temporary file is left beside the shard.
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    files += e.is_regular_file();
  EXPECT_EQ(files, 2u);
}

TEST(ShardTest, TruncatedShardNamesFileAndFrame) {
  TempDir dir;
  const std::string path = dir.File("cut.nvfd");
  const std::string bytes = EncodeShard(ThreeFrames());
  const size_t record = EncodeFrame(TinyFrame(0)).size();
  const size_t frame2_start = 32 + 3 * 16 + 2 * record;
  common::WriteFileAtomically(path, bytes.substr(0, frame2_start + 10));
  try {
    ShardReader reader(path);
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(path),
                                HasSubstr("frame 2 (byte " + std::to_string(frame2_start) + ")"),
                                HasSubstr("truncated")));
  }
  common::WriteFileAtomically(path, bytes.substr(0, 20));
  EXPECT_THROW(ShardReader{path}, common::Error);
  common::WriteFileAtomically(path, bytes + "x");
  EXPECT_THROW(ShardReader{path}, common::Error);  // trailing garbage
}

TEST(ShardTest, CorruptByteNamesFileAndFrame) {
  TempDir dir;
  const std::string path = dir.File("bad.nvfd");
  std::string bytes = EncodeShard(ThreeFrames());
  const size_t record = EncodeFrame(TinyFrame(0)).size();
  const size_t frame1_start = 32 + 3 * 16 + record;
  bytes[frame1_start + 200] ^= 0x10;  // in frame 1's sections
  common::WriteFileAtomically(path, bytes);
  ShardReader reader(path);  // the index is fine: the open succeeds
  EXPECT_EQ(reader.ReadFrame(0), TinyFrame(0));
  try {
    reader.ReadFrame(1);
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(path),
                                HasSubstr("frame 1 (byte " + std::to_string(frame1_start) + ")"),
                                HasSubstr("checksum mismatch")));
  }
  // A corrupt index is caught at open.
  std::string bad_index = EncodeShard(ThreeFrames());
  bad_index[40] ^= 1;
  common::WriteFileAtomically(path, bad_index);
  EXPECT_THAT([&] { ShardReader{path}; },
              ::testing::ThrowsMessage<common::Error>(HasSubstr("index checksum")));
}

TEST(ShardTest, DecodeRejectsInconsistentRecords) {
  std::string rec = EncodeFrame(TinyFrame(0));
  std::string bad = rec;
  bad[16] = 9;  // 9 runs claimed: sections no longer tile the record
  EXPECT_THAT([&] { DecodeFrame(bad, "f.nvfd", 4); },
              ::testing::ThrowsMessage<common::Error>(
                  AllOf(HasSubstr("f.nvfd: frame 4"), HasSubstr("section"))));
  EXPECT_THROW(DecodeFrame(rec.substr(0, 100), "f.nvfd", 0), common::Error);
}

}  // namespace
}  // namespace navfeat::dataset

namespace navfeat::dataset {
namespace {

// The documented numpy reader (read_shard_example.py, the same lines as docs/dataset.md)
// must parse what we write: CRC, poses, the run-length decoded map and the features.
TEST(ShardTest, PythonReadsShards) {
  if (std::system("/usr/bin/python3 -c 'import numpy' 2>/dev/null") != 0) {
    GTEST_SKIP() << "/usr/bin/python3 with numpy not installed (scripts/setup installs it)";
  }
  TempDir dir;
  WriteShard(dir.File("p.nvfd"), {TinyFrame(0), TinyFrame(1)});
  const std::string out = dir.File("out.txt");
  ASSERT_EQ(
      std::system(
          ("/usr/bin/python3 read_shard_example.py " + dir.File("p.nvfd") + " > " + out).c_str()),
      0);
  // Frame 1: true pose (1, 2, 0.5), 4 x 6 map with 3 occupied cells, classes open_room and
  // corridor, the first feature at (1.5, -0.25).
  EXPECT_EQ(common::ReadFile(out),
            "0 tiny_map [1.  2.  0.5] (4, 6) 3 [1 2] [[ 1.5  -0.25]]\n"
            "1 tiny_map [1.  2.  0.5] (4, 6) 3 [1 2] [[ 1.5  -0.25]]\n");
}

}  // namespace
}  // namespace navfeat::dataset
