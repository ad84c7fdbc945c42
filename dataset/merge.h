// `navfeat dataset merge`: one dataset from several (say, a recipe's generated buildings,
// more buildings drawn with other generator options, and the training regions of real
// maps, each recorded with its own `dataset generate` options).
//
// Algorithm: every input is opened as a Dataset (manifest checked, every shard's header and
// index CRC-checked); the merged folder holds each input's shards in input order, then
// manifest order, hard-linked (copied where the file system cannot link) under their own
// names, a manifest.json over them, and merge.json recording the inputs (folder, frames,
// shards). Frames are not rewritten, so the merged dataset reads exactly the frames of its
// inputs. It is built in a temporary folder beside OUT and renamed into place at the end:
// a failure leaves no OUT behind.
#ifndef NAVFEAT_DATASET_MERGE_H_
#define NAVFEAT_DATASET_MERGE_H_

#include <string>
#include <vector>

namespace navfeat::dataset {

struct MergeSummary {
  size_t frames = 0;
  size_t shards = 0;
};

// Throws common::Error / FileError naming the input or OUT: fewer than one input, OUT
// already existing, an input that is not a valid dataset, or two inputs holding a shard of
// the same name (the same run recorded twice, or a clash to rename first).
MergeSummary MergeDatasets(const std::vector<std::string>& inputs, const std::string& out_dir);

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_MERGE_H_
