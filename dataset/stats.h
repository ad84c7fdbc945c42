// Dataset statistics in the layout of the paper's Table I: frames and labels per class per
// split, with percentages, and how many labels collided in one output cell. A label counts
// once per frame it is a target of: a feature inside the frame's unaugmented network crop
// (targets.h), so the figures are comparable with the paper's (33,316 training labels).
#ifndef NAVFEAT_DATASET_STATS_H_
#define NAVFEAT_DATASET_STATS_H_

#include <array>
#include <cstddef>
#include <map>
#include <string>

#include "dataset/manifest.h"
#include "dataset/shard.h"
#include "dataset/targets.h"

namespace navfeat::dataset {

struct SplitStats {
  size_t frames = 0;
  std::array<size_t, 3> labels{};  // per FeatureClass, inside the crop
  size_t collisions = 0;           // labels dropped: another label kept their cell
  size_t local_map_labels = 0;     // features within the whole local map
  size_t total() const { return labels[0] + labels[1] + labels[2]; }
};

struct DatasetStats {
  std::array<SplitStats, 4> splits;  // train, validation, test, none
  std::map<std::string, size_t> frames_per_map;
  size_t frames() const;
};

// Adds one frame (its unaugmented targets on `grid`).
void AddFrame(const Frame& frame, const GridOptions& grid, DatasetStats& stats);
// Reads (and so checks the checksum of) every frame.
DatasetStats ComputeStats(const Dataset& dataset, const GridOptions& grid);
// The table, as `navfeat dataset stats` prints it.
std::string FormatStats(const DatasetStats& stats, const GridOptions& grid);

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_STATS_H_
