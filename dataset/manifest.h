// The dataset folder (format version 1, docs/dataset.md): `manifest.json` — format name,
// version, the shard files in order and their frame counts — beside the shards
// (dataset/shard.h). Frames are numbered globally in manifest order.
#ifndef NAVFEAT_DATASET_MANIFEST_H_
#define NAVFEAT_DATASET_MANIFEST_H_

#include <string>
#include <utility>
#include <vector>

#include "dataset/shard.h"

namespace navfeat::dataset {

inline constexpr const char* kManifestName = "manifest.json";

struct ShardInfo {
  std::string file;  // relative to the dataset folder
  size_t frames = 0;
};

// A run that `dataset generate --keep-going` could not record: listed in the manifest
// (`failed_runs`) so that a dataset with holes says so.
struct FailedRun {
  std::string shard;  // the shard it would have written
  std::string error;
};

// Writes `dir/manifest.json` atomically (`failed_runs` only when there are any).
void WriteManifest(const std::string& dir, const std::vector<ShardInfo>& shards,
                   const std::vector<FailedRun>& failed = {});

// A dataset folder: the shards of its manifest, frames numbered globally in manifest order.
class Dataset {
 public:
  explicit Dataset(const std::string& dir);
  const std::string& dir() const { return dir_; }
  size_t size() const { return offsets_.empty() ? 0 : offsets_.back(); }
  Frame Read(size_t i) const;
  FrameInfo ReadInfo(size_t i) const;
  size_t num_shards() const { return shards_.size(); }
  const ShardReader& shard(size_t s) const { return shards_[s]; }
  // Shard and frame-within-shard of global frame i.
  std::pair<size_t, size_t> Locate(size_t i) const;

 private:
  std::string dir_;
  std::vector<ShardReader> shards_;
  std::vector<size_t> offsets_;  // offsets_[s] = frames before shard s + its frames
};

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_MANIFEST_H_
