#include "dataset/shard.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstring>

#include "common/atomic_file.h"
#include "common/crc32.h"
#include "common/error.h"

namespace navfeat::dataset {
namespace {

using common::FileError;

// The format is little-endian; memcpy of host values is only right on such hosts.
static_assert(std::endian::native == std::endian::little, "big-endian hosts unsupported");

constexpr char kFrameMagic[4] = {'F', 'R', 'M', '1'};

template <typename T>
void Put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <typename T>
void PutAt(std::string& out, size_t pos, const T& v) {
  std::memcpy(out.data() + pos, &v, sizeof(T));
}
template <typename T>
T Get(std::string_view in, size_t pos) {
  T v;
  std::memcpy(&v, in.data() + pos, sizeof(T));
  return v;
}

std::string Where(size_t frame, uint64_t byte) {
  return "frame " + std::to_string(frame) + " (byte " + std::to_string(byte) + ")";
}

std::string Hex(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%08x", v);
  return buf;
}

// Frame header field offsets (docs/dataset.md, "Frame record").
enum : size_t {
  kOffNumBeams = 4,
  kOffHeight = 8,
  kOffWidth = 12,
  kOffNumRuns = 16,
  kOffNumFeatures = 20,
  kOffNameLen = 24,
  kOffRunId = 28,
  kOffStep = 32,
  kOffSplit = 36,
  kOffRangeMin = 40,
  kOffRangeMax = 44,
  kOffSections = 48,  // 6 x u32: ranges, angles, run values, run lengths, features, name
  kOffResolution = 72,
  kOffTime = 80,
  kOffTruePose = 88,
  kOffEstPose = 112,
  kOffSensorPose = 136,  // ends at 160
};

void PutPose(std::string& out, size_t pos, const Eigen::Vector3d& p) {
  for (int i = 0; i < 3; ++i) PutAt(out, pos + 8 * i, p[i]);
}
Eigen::Vector3d GetPose(std::string_view in, size_t pos) {
  return {Get<double>(in, pos), Get<double>(in, pos + 8), Get<double>(in, pos + 16)};
}

}  // namespace

std::string EncodeFrame(const Frame& f) {
  const size_t beams = f.scan.ranges_m.size();
  if (f.scan.angles_rad.size() != beams) {
    throw common::Error("EncodeFrame: scan has " + std::to_string(beams) + " ranges but " +
                        std::to_string(f.scan.angles_rad.size()) + " angles");
  }
  const size_t cells = static_cast<size_t>(f.gmap.height_px) * f.gmap.width_px;
  if (f.gmap.cells.size() != cells) {
    throw common::Error("EncodeFrame: local map has " + std::to_string(f.gmap.cells.size()) +
                        " cells, expected " + std::to_string(cells));
  }
  // Run-length encode the map: local maps are mostly long runs of unknown and free.
  std::vector<int8_t> run_values;
  std::vector<uint16_t> run_lengths;
  for (size_t i = 0; i < cells;) {
    size_t j = i + 1;
    while (j < cells && f.gmap.cells[j] == f.gmap.cells[i] && j - i < 65535) ++j;
    run_values.push_back(f.gmap.cells[i]);
    run_lengths.push_back(static_cast<uint16_t>(j - i));
    i = j;
  }
  std::string out(kFrameHeaderBytes, '\0');
  std::memcpy(out.data(), kFrameMagic, 4);
  PutAt<uint32_t>(out, kOffNumBeams, beams);
  PutAt<uint32_t>(out, kOffHeight, f.gmap.height_px);
  PutAt<uint32_t>(out, kOffWidth, f.gmap.width_px);
  PutAt<uint32_t>(out, kOffNumRuns, run_values.size());
  PutAt<uint32_t>(out, kOffNumFeatures, f.features.size());
  PutAt<uint32_t>(out, kOffNameLen, f.map.size());
  PutAt<uint32_t>(out, kOffRunId, f.run_id);
  PutAt<uint32_t>(out, kOffStep, f.step);
  PutAt<int32_t>(out, kOffSplit, f.split ? static_cast<int32_t>(*f.split) : -1);
  PutAt<float>(out, kOffRangeMin, f.scan.range_min_m);
  PutAt<float>(out, kOffRangeMax, f.scan.range_max_m);
  PutAt<double>(out, kOffResolution, f.gmap.resolution_m);
  PutAt<double>(out, kOffTime, f.time_s);
  PutPose(out, kOffTruePose, f.true_pose);
  PutPose(out, kOffEstPose, f.estimated_pose);
  PutPose(out, kOffSensorPose, f.scan.sensor_pose);
  auto section = [&](int k) { PutAt<uint32_t>(out, kOffSections + 4 * k, out.size()); };
  section(0);
  out.append(reinterpret_cast<const char*>(f.scan.ranges_m.data()), 4 * beams);
  section(1);
  out.append(reinterpret_cast<const char*>(f.scan.angles_rad.data()), 4 * beams);
  section(2);
  out.append(reinterpret_cast<const char*>(run_values.data()), run_values.size());
  section(3);
  out.append(reinterpret_cast<const char*>(run_lengths.data()), 2 * run_lengths.size());
  section(4);
  for (const FrameFeature& ff : f.features) {
    Put<uint8_t>(out, static_cast<uint8_t>(ff.cls));
    Put<uint8_t>(out, ff.door ? 1 : 0);
    Put<uint16_t>(out, 0);
    Put<int32_t>(out, ff.label_index);
    const FrameDoor door = ff.door.value_or(FrameDoor{});
    for (const Eigen::Vector2d* v : {&ff.position_m, &door.jamb_a_m, &door.jamb_b_m}) {
      Put<double>(out, v->x());
      Put<double>(out, v->y());
    }
    Put<float>(out, door.panel_angle_deg);
    Put<uint32_t>(out, 0);
  }
  section(5);
  out.append(f.map);
  return out;
}

Frame DecodeFrame(std::string_view rec, const std::string& file, size_t frame) {
  auto bad = [&](size_t byte, const std::string& what) {
    return FileError(
        file, "frame " + std::to_string(frame) + " (record byte " + std::to_string(byte) + ")",
        what);
  };
  if (rec.size() < kFrameHeaderBytes) {
    throw bad(0, "record of " + std::to_string(rec.size()) + " bytes is shorter than the " +
                     std::to_string(kFrameHeaderBytes) + "-byte frame header");
  }
  if (std::memcmp(rec.data(), kFrameMagic, 4) != 0) throw bad(0, "expected frame magic FRM1");
  Frame f;
  const uint32_t beams = Get<uint32_t>(rec, kOffNumBeams);
  f.gmap.height_px = static_cast<int>(Get<uint32_t>(rec, kOffHeight));
  f.gmap.width_px = static_cast<int>(Get<uint32_t>(rec, kOffWidth));
  const uint32_t runs = Get<uint32_t>(rec, kOffNumRuns);
  const uint32_t nfeat = Get<uint32_t>(rec, kOffNumFeatures);
  const uint32_t name_len = Get<uint32_t>(rec, kOffNameLen);
  f.run_id = Get<uint32_t>(rec, kOffRunId);
  f.step = Get<uint32_t>(rec, kOffStep);
  const int32_t split = Get<int32_t>(rec, kOffSplit);
  if (split < -1 || split > 2) throw bad(kOffSplit, "split must be -1, 0, 1 or 2");
  if (split >= 0) f.split = static_cast<Split>(split);
  f.scan.range_min_m = Get<float>(rec, kOffRangeMin);
  f.scan.range_max_m = Get<float>(rec, kOffRangeMax);
  f.gmap.resolution_m = Get<double>(rec, kOffResolution);
  f.time_s = Get<double>(rec, kOffTime);
  f.true_pose = GetPose(rec, kOffTruePose);
  f.estimated_pose = GetPose(rec, kOffEstPose);
  f.scan.sensor_pose = GetPose(rec, kOffSensorPose);
  // Sections must tile the record exactly, in order.
  const uint64_t sizes[6] = {4ull * beams, 4ull * beams,          runs,
                             2ull * runs,  kFeatureBytes * nfeat, name_len};
  uint64_t expect = kFrameHeaderBytes;
  uint32_t off[6];
  for (int k = 0; k < 6; ++k) {
    off[k] = Get<uint32_t>(rec, kOffSections + 4 * k);
    if (off[k] != expect) {
      throw bad(kOffSections + 4 * k, "section " + std::to_string(k) + " offset " +
                                          std::to_string(off[k]) + ", expected " +
                                          std::to_string(expect));
    }
    expect += sizes[k];
  }
  if (expect != rec.size()) {
    throw bad(rec.size(), "sections need " + std::to_string(expect) + " bytes, record has " +
                              std::to_string(rec.size()));
  }
  f.scan.ranges_m.resize(beams);
  f.scan.angles_rad.resize(beams);
  std::memcpy(f.scan.ranges_m.data(), rec.data() + off[0], 4ull * beams);
  std::memcpy(f.scan.angles_rad.data(), rec.data() + off[1], 4ull * beams);
  const size_t cells = static_cast<size_t>(f.gmap.height_px) * f.gmap.width_px;
  f.gmap.cells.resize(cells);
  size_t at = 0;
  for (uint32_t r = 0; r < runs; ++r) {
    const auto value = static_cast<int8_t>(rec[off[2] + r]);
    const uint16_t len = Get<uint16_t>(rec, off[3] + 2ull * r);
    if (len == 0 || at + len > cells) {
      throw bad(off[3] + 2ull * r, "run " + std::to_string(r) + " of length " +
                                       std::to_string(len) + " overflows the " +
                                       std::to_string(cells) + "-cell map");
    }
    std::memset(f.gmap.cells.data() + at, value, len);
    at += len;
  }
  if (at != cells) {
    throw bad(off[3],
              "runs cover " + std::to_string(at) + " cells, expected " + std::to_string(cells));
  }
  f.features.resize(nfeat);
  for (uint32_t i = 0; i < nfeat; ++i) {
    const size_t p = off[4] + kFeatureBytes * i;
    FrameFeature& ff = f.features[i];
    const uint8_t cls = Get<uint8_t>(rec, p);
    if (cls > 2) throw bad(p, "feature class must be 0, 1 or 2");
    ff.cls = static_cast<FeatureClass>(cls);
    ff.label_index = Get<int32_t>(rec, p + 4);
    ff.position_m = {Get<double>(rec, p + 8), Get<double>(rec, p + 16)};
    if (Get<uint8_t>(rec, p + 1)) {
      FrameDoor d;
      d.jamb_a_m = {Get<double>(rec, p + 24), Get<double>(rec, p + 32)};
      d.jamb_b_m = {Get<double>(rec, p + 40), Get<double>(rec, p + 48)};
      d.panel_angle_deg = Get<float>(rec, p + 56);
      ff.door = d;
    }
  }
  f.map.assign(rec.data() + off[5], name_len);
  return f;
}

std::string EncodeShard(const std::vector<Frame>& frames) {
  std::vector<std::string> records;
  records.reserve(frames.size());
  for (const Frame& f : frames) records.push_back(EncodeFrame(f));
  std::string index;
  uint64_t offset = kShardHeaderBytes + kIndexEntryBytes * frames.size();
  for (const std::string& r : records) {
    if (r.size() > UINT32_MAX) throw common::Error("EncodeShard: frame record over 4 GiB");
    Put<uint64_t>(index, offset);
    Put<uint32_t>(index, r.size());
    Put<uint32_t>(index, common::Crc32(r));
    offset += r.size();
  }
  std::string out;
  out.reserve(offset);
  out.append(kShardMagic, 8);
  Put<uint32_t>(out, kFormatVersion);
  Put<uint32_t>(out, frames.size());
  Put<uint32_t>(out, common::Crc32(index));
  Put<uint32_t>(out, common::Crc32(out.data(), 20));
  Put<uint64_t>(out, 0);  // reserved
  out += index;
  for (const std::string& r : records) out += r;
  return out;
}

void WriteShard(const std::string& path, const std::vector<Frame>& frames) {
  common::WriteFileAtomically(path, EncodeShard(frames));
}

ShardReader::ShardReader(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw FileError(path_, "", std::string("cannot open: ") + std::strerror(errno));
  try {
    struct stat st;
    if (::fstat(fd_, &st) != 0) throw FileError(path_, "", "cannot stat");
    const uint64_t file_size = st.st_size;
    auto read_at = [&](uint64_t pos, size_t n) {
      std::string buf(n, '\0');
      if (::pread(fd_, buf.data(), n, pos) != static_cast<ssize_t>(n)) {
        throw FileError(path_, "byte " + std::to_string(pos), "read failed");
      }
      return buf;
    };
    if (file_size < kShardHeaderBytes) {
      throw FileError(
          path_, "byte 0",
          "truncated: " + std::to_string(file_size) + " bytes, a shard header needs 32");
    }
    const std::string h = read_at(0, kShardHeaderBytes);
    if (std::memcmp(h.data(), kShardMagic, 8) != 0) {
      throw FileError(path_, "byte 0", "not a navfeat dataset shard (expected magic NAVFEATD)");
    }
    if (common::Crc32(h.data(), 20) != Get<uint32_t>(h, 20)) {
      throw FileError(path_, "byte 20", "shard header checksum mismatch");
    }
    const uint32_t version = Get<uint32_t>(h, 8);
    if (version != kFormatVersion) {
      throw FileError(path_, "byte 8",
                      "format version " + std::to_string(version) + ", this build reads version " +
                          std::to_string(kFormatVersion));
    }
    const uint32_t n = Get<uint32_t>(h, 12);
    const uint64_t index_end = kShardHeaderBytes + kIndexEntryBytes * uint64_t{n};
    if (file_size < index_end) {
      throw FileError(path_, "byte " + std::to_string(file_size),
                      "truncated in the index of " + std::to_string(n) + " frames");
    }
    const std::string idx = read_at(kShardHeaderBytes, index_end - kShardHeaderBytes);
    if (common::Crc32(idx) != Get<uint32_t>(h, 16)) {
      throw FileError(path_, "byte 32", "index checksum mismatch");
    }
    index_.resize(n);
    uint64_t expect = index_end;
    for (uint32_t k = 0; k < n; ++k) {
      Entry& e = index_[k];
      e.offset = Get<uint64_t>(idx, kIndexEntryBytes * k);
      e.size = Get<uint32_t>(idx, kIndexEntryBytes * k + 8);
      e.crc = Get<uint32_t>(idx, kIndexEntryBytes * k + 12);
      if (e.offset != expect) {
        throw FileError(path_, Where(k, e.offset),
                        "record offset, expected " + std::to_string(expect));
      }
      if (e.offset + e.size > file_size) {
        throw FileError(path_, Where(k, e.offset),
                        "truncated: the " + std::to_string(e.size) +
                            "-byte record ends past the end of the file (" +
                            std::to_string(file_size) + " bytes)");
      }
      expect += e.size;
    }
    if (expect != file_size) {
      throw FileError(path_, "byte " + std::to_string(expect),
                      std::to_string(file_size - expect) + " bytes after the last frame");
    }
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

ShardReader::~ShardReader() {
  if (fd_ >= 0) ::close(fd_);
}

ShardReader::ShardReader(ShardReader&& o) noexcept
    : path_(std::move(o.path_)), fd_(o.fd_), index_(std::move(o.index_)) {
  o.fd_ = -1;
}

std::string ShardReader::ReadRecord(size_t k) const {
  if (k >= index_.size()) {
    throw FileError(path_, "frame " + std::to_string(k),
                    "no such frame (shard has " + std::to_string(index_.size()) + ")");
  }
  const Entry& e = index_[k];
  std::string rec(e.size, '\0');
  const ssize_t got = ::pread(fd_, rec.data(), e.size, e.offset);
  if (got != static_cast<ssize_t>(e.size)) {
    throw FileError(
        path_, Where(k, e.offset),
        "truncated: read " + std::to_string(got) + " of " + std::to_string(e.size) + " bytes");
  }
  const uint32_t crc = common::Crc32(rec);
  if (crc != e.crc) {
    throw FileError(path_, Where(k, e.offset),
                    "checksum mismatch: stored " + Hex(e.crc) + ", computed " + Hex(crc));
  }
  return rec;
}

Frame ShardReader::ReadFrame(size_t k) const { return DecodeFrame(ReadRecord(k), path_, k); }

FrameInfo ShardReader::ReadInfo(size_t k) const {
  if (k >= index_.size()) {
    throw FileError(path_, "frame " + std::to_string(k),
                    "no such frame (shard has " + std::to_string(index_.size()) + ")");
  }
  const Entry& e = index_[k];
  if (e.size < kFrameHeaderBytes) {
    throw FileError(path_, Where(k, e.offset), "record shorter than a frame header");
  }
  std::string h(kFrameHeaderBytes, '\0');
  if (::pread(fd_, h.data(), h.size(), e.offset) != static_cast<ssize_t>(h.size())) {
    throw FileError(path_, Where(k, e.offset), "truncated frame header");
  }
  if (std::memcmp(h.data(), kFrameMagic, 4) != 0) {
    throw FileError(path_, Where(k, e.offset), "expected frame magic FRM1");
  }
  FrameInfo info;
  const int32_t split = Get<int32_t>(h, kOffSplit);
  if (split < -1 || split > 2) {
    throw FileError(path_, Where(k, e.offset + kOffSplit), "split must be -1, 0, 1 or 2");
  }
  if (split >= 0) info.split = static_cast<Split>(split);
  info.run_id = Get<uint32_t>(h, kOffRunId);
  info.step = Get<uint32_t>(h, kOffStep);
  info.num_features = Get<uint32_t>(h, kOffNumFeatures);
  return info;
}

}  // namespace navfeat::dataset
