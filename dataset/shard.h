// The on-disk dataset format, version 1 (specified byte by byte in docs/dataset.md).
//
// A dataset is a folder of shard files `*.nvfd` and a manifest (dataset/manifest.h). A shard is
// little-endian binary:
//   header (32 bytes) | index (16 bytes per frame: offset, size, CRC-32) | frame records.
// Each frame record is a fixed 160-byte header (counts, section offsets, poses) followed by
// its sections: ranges f32, angles f32, the GMap run-length encoded (values i8, lengths
// u16), features (64 bytes each), the map name. CRC-32 (zlib's) covers the header, the
// index and every record, so a bad byte is found and named; a shard is written to a
// temporary file and renamed, so a crash never leaves a half-written shard. The frames'
// own conventions (robot frame, image layout) are those of dataset/frame.h.
#ifndef NAVFEAT_DATASET_SHARD_H_
#define NAVFEAT_DATASET_SHARD_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/frame.h"

namespace navfeat::dataset {

inline constexpr uint32_t kFormatVersion = 1;
inline constexpr char kShardMagic[8] = {'N', 'A', 'V', 'F', 'E', 'A', 'T', 'D'};
inline constexpr size_t kShardHeaderBytes = 32;
inline constexpr size_t kIndexEntryBytes = 16;
inline constexpr size_t kFrameHeaderBytes = 160;
inline constexpr size_t kFeatureBytes = 64;

// One frame <-> its record bytes. Decode checks every count and offset against the record;
// errors name `file` and `frame` (the index in its shard).
std::string EncodeFrame(const Frame& frame);
Frame DecodeFrame(std::string_view record, const std::string& file, size_t frame);

// The whole shard's bytes (header, index, records); deterministic.
std::string EncodeShard(const std::vector<Frame>& frames);
// Writes a shard atomically (temporary file, then rename).
void WriteShard(const std::string& path, const std::vector<Frame>& frames);

// A frame's header fields, read without the record's sections (not CRC-checked: cheap
// scans over a whole dataset, e.g. to select a split).
struct FrameInfo {
  std::optional<Split> split;
  uint32_t run_id = 0;
  uint32_t step = 0;
  uint32_t num_features = 0;
};

// A shard opened for random access. The constructor reads and checks the header and the
// index (CRC) and that every record lies within the file (a truncated shard is an error
// naming the first cut frame); ReadFrame checks the record's CRC. Thread-safe: reads use
// pread on a descriptor held open for the reader's lifetime.
class ShardReader {
 public:
  explicit ShardReader(std::string path);
  ~ShardReader();
  ShardReader(const ShardReader&) = delete;
  ShardReader& operator=(const ShardReader&) = delete;
  ShardReader(ShardReader&& other) noexcept;
  ShardReader& operator=(ShardReader&&) = delete;

  const std::string& path() const { return path_; }
  size_t num_frames() const { return index_.size(); }
  Frame ReadFrame(size_t k) const;
  // The record's bytes, CRC-checked.
  std::string ReadRecord(size_t k) const;
  FrameInfo ReadInfo(size_t k) const;

 private:
  struct Entry {
    uint64_t offset;
    uint32_t size;
    uint32_t crc;
  };
  std::string path_;
  int fd_ = -1;
  std::vector<Entry> index_;
};

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_SHARD_H_
