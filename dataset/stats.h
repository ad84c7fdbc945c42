// Dataset statistics in the layout of the paper's Table I ("Number of labels per target
// classes in the train, validation and test portion of the dataset"): labels per class per
// split with percentages, frames, and the labels that shared an output cell.
//
// How a label is counted: once per frame in which it is a target. Two views:
//   - network view (the paper's count): the feature lies inside the frame's unaugmented
//     crop_m x crop_m network crop (8 x 8 m, targets.h's LocateInGrid, robot-centred);
//   - local map: the feature lies inside the whole 16 x 16 m local map (every feature a
//     frame stores, frame.h's FeaturesAround).
// Same-cell labels (network view): in a cell holding k > 1 labels, k - 1 are dropped by
// the targets' rule (targets.h) and k (k - 1) / 2 pairs are counted by their two classes.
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

using ClassCounts = std::array<size_t, 3>;  // per FeatureClass

struct SplitStats {
  size_t frames = 0;
  ClassCounts view{};        // labels inside the network crop
  ClassCounts local_map{};   // labels inside the whole local map
  size_t collisions = 0;     // network-view labels dropped: another label kept their cell
  size_t crowded_cells = 0;  // cells holding more than one label
  // Same-cell pairs by class, pairs[a][b] with a <= b (closed_room < open_room < corridor).
  std::array<ClassCounts, 3> pairs{};
  size_t view_total() const { return view[0] + view[1] + view[2]; }
  size_t local_map_total() const { return local_map[0] + local_map[1] + local_map[2]; }
};

inline constexpr int kNoSplit = 3;  // index of frames without a split

struct MapStats {
  std::array<size_t, 4> frames{};       // per split (train, val, test, none)
  std::array<size_t, 4> view_labels{};  // per split
};

struct DatasetStats {
  std::array<SplitStats, 4> splits;  // train, validation, test, none
  std::map<std::string, MapStats> maps;
  double local_map_m = 0.0;  // side of the frames' local maps (the largest seen)
  size_t frames() const;
};

// Adds one frame (its unaugmented targets on `grid`).
void AddFrame(const Frame& frame, const GridOptions& grid, DatasetStats& stats);
// Reads (and so checks the checksum of) every frame.
DatasetStats ComputeStats(const Dataset& dataset, const GridOptions& grid);
// The tables, as `navfeat dataset stats` prints them.
std::string FormatStats(const DatasetStats& stats, const GridOptions& grid);

// The paper's Table I: network-view labels per split (train, validation, test) and the class
// percentages (closed, open, corridor) it reports.
inline constexpr std::array<size_t, 3> kPaperLabels = {33316, 6663, 15610};
inline constexpr std::array<std::array<int, 3>, 3> kPaperPercent = {
    {{29, 46, 25}, {29, 46, 25}, {28, 39, 33}}};

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_STATS_H_
