#include "dataset/manifest.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::dataset {

using common::FileError;

void WriteManifest(const std::string& dir, const std::vector<ShardInfo>& shards,
                   const std::vector<FailedRun>& failed) {
  nlohmann::ordered_json j;
  j["format"] = "navfeat-dataset";
  j["version"] = kFormatVersion;
  size_t total = 0;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ShardInfo& s : shards) {
    list.push_back({{"file", s.file}, {"frames", s.frames}});
    total += s.frames;
  }
  j["frames"] = total;
  j["shards"] = list;
  if (!failed.empty()) {
    nlohmann::ordered_json f = nlohmann::ordered_json::array();
    for (const FailedRun& r : failed) f.push_back({{"shard", r.shard}, {"error", r.error}});
    j["failed_runs"] = f;
  }
  common::WriteFileAtomically((std::filesystem::path(dir) / kManifestName).string(),
                              j.dump(2) + "\n");
}

Dataset::Dataset(const std::string& dir) : dir_(dir) {
  const std::string manifest = (std::filesystem::path(dir) / kManifestName).string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(common::ReadFile(manifest));
  } catch (const nlohmann::json::exception& e) {
    throw FileError(manifest, "", std::string("invalid JSON: ") + e.what());
  }
  try {
    if (j.at("format") != "navfeat-dataset")
      throw FileError(manifest, "format", "expected navfeat-dataset");
    if (j.at("version") != kFormatVersion) {
      throw FileError(manifest, "version", "expected " + std::to_string(kFormatVersion));
    }
    size_t total = 0;
    for (const auto& s : j.at("shards")) {
      const std::string file = s.at("file").get<std::string>();
      shards_.emplace_back((std::filesystem::path(dir) / file).string());
      const size_t frames = s.at("frames").get<size_t>();
      if (shards_.back().num_frames() != frames) {
        throw FileError(shards_.back().path(), "",
                        "holds " + std::to_string(shards_.back().num_frames()) +
                            " frames, the manifest says " + std::to_string(frames));
      }
      total += frames;
      offsets_.push_back(total);
    }
  } catch (const nlohmann::json::exception& e) {
    throw FileError(manifest, "", std::string("bad manifest: ") + e.what());
  }
}

std::pair<size_t, size_t> Dataset::Locate(size_t i) const {
  if (i >= size()) {
    throw FileError(dir_, "frame " + std::to_string(i),
                    "no such frame (dataset has " + std::to_string(size()) + ")");
  }
  const size_t s = std::upper_bound(offsets_.begin(), offsets_.end(), i) - offsets_.begin();
  return {s, i - (s == 0 ? 0 : offsets_[s - 1])};
}

Frame Dataset::Read(size_t i) const {
  const auto [s, k] = Locate(i);
  return shards_[s].ReadFrame(k);
}

FrameInfo Dataset::ReadInfo(size_t i) const {
  const auto [s, k] = Locate(i);
  return shards_[s].ReadInfo(k);
}

}  // namespace navfeat::dataset
