#include "dataset/merge.h"

#include <unistd.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "dataset/manifest.h"

namespace navfeat::dataset {

namespace fs = std::filesystem;
using common::Error;
using common::FileError;

MergeSummary MergeDatasets(const std::vector<std::string>& inputs, const std::string& out_dir) {
  if (inputs.empty()) throw Error("dataset merge: no input dataset");
  if (fs::exists(out_dir)) {
    throw FileError(out_dir, "", "already exists: dataset merge writes a new folder");
  }
  // Every input is read and checked before anything is written.
  std::vector<Dataset> datasets;
  std::map<std::string, std::string> owner;  // shard file name -> the input holding it
  for (const std::string& in : inputs) {
    datasets.emplace_back(in);
    const Dataset& d = datasets.back();
    for (size_t s = 0; s < d.num_shards(); ++s) {
      const std::string name = fs::path(d.shard(s).path()).filename().string();
      const auto [it, fresh] = owner.emplace(name, in);
      if (!fresh) {
        throw FileError(d.shard(s).path(), "",
                        "a shard of this name is also in " + it->second +
                            ": the same run twice, or rename one first");
      }
    }
  }
  const fs::path out = fs::path(out_dir).lexically_normal();
  const fs::path tmp = out.string() + ".tmp." + std::to_string(::getpid());
  fs::remove_all(tmp);
  try {
    fs::create_directories(tmp);
    std::vector<ShardInfo> shards;
    nlohmann::ordered_json record = {{"inputs", nlohmann::ordered_json::array()}};
    MergeSummary summary;
    for (size_t k = 0; k < datasets.size(); ++k) {
      const Dataset& d = datasets[k];
      for (size_t s = 0; s < d.num_shards(); ++s) {
        const fs::path src = d.shard(s).path();
        const fs::path dst = tmp / src.filename();
        std::error_code ec;
        fs::create_hard_link(src, dst, ec);
        if (ec) fs::copy_file(src, dst);
        shards.push_back({src.filename().string(), d.shard(s).num_frames()});
      }
      record["inputs"].push_back(
          {{"dataset", inputs[k]}, {"frames", d.size()}, {"shards", d.num_shards()}});
      summary.frames += d.size();
      summary.shards += d.num_shards();
    }
    record["frames"] = summary.frames;
    WriteManifest(tmp.string(), shards);
    common::WriteFileAtomically((tmp / "merge.json").string(), record.dump(2) + "\n");
    Dataset check(tmp.string());  // what a reader will see
    if (check.size() != summary.frames) throw Error("dataset merge: frame count mismatch");
    fs::rename(tmp, out);
    return summary;
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace navfeat::dataset
