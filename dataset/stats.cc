#include "dataset/stats.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace navfeat::dataset {

size_t DatasetStats::frames() const {
  size_t n = 0;
  for (const SplitStats& s : splits) n += s.frames;
  return n;
}

void AddFrame(const Frame& frame, const GridOptions& grid, DatasetStats& stats) {
  SplitStats& s = stats.splits[frame.split ? static_cast<int>(*frame.split) : 3];
  ++s.frames;
  ++stats.frames_per_map[frame.map];
  s.local_map_labels += frame.features.size();
  std::vector<float> targets(grid.size());
  const EncodeStats e = EncodeTargets(frame.features, grid, targets.data());
  s.collisions += e.collisions;
  for (const FrameFeature& f : frame.features) {
    int row, col;
    double x, y;
    if (LocateInGrid(f.position_m, grid, row, col, x, y)) ++s.labels[static_cast<int>(f.cls)];
  }
}

DatasetStats ComputeStats(const Dataset& dataset, const GridOptions& grid) {
  DatasetStats stats;
  for (size_t i = 0; i < dataset.size(); ++i) AddFrame(dataset.Read(i), grid, stats);
  return stats;
}

std::string FormatStats(const DatasetStats& stats, const GridOptions& grid) {
  std::string out;
  char line[256];
  auto pct = [](size_t part, size_t whole) {
    return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
  };
  std::snprintf(line, sizeof(line), "%-12s %12s %12s %12s %9s %9s %17s\n", "", "Closed Room",
                "Open Room", "Corridor", "Total", "Frames", "Same-cell labels");
  out += line;
  std::snprintf(line, sizeof(line), "%-12s %12s %12s %12s %9s %9s %17s\n", "", "%", "%", "%",
                "labels", "", "(dropped)");
  out += line;
  const char* names[4] = {"Train", "Validation", "Test", "No split"};
  SplitStats all;
  for (int k = 0; k < 4; ++k) {
    const SplitStats& s = stats.splits[k];
    for (int c = 0; c < 3; ++c) all.labels[c] += s.labels[c];
    all.frames += s.frames;
    all.collisions += s.collisions;
    all.local_map_labels += s.local_map_labels;
    if (k == 3 && s.frames == 0) continue;
    const size_t t = s.total();
    char coll[32];
    std::snprintf(coll, sizeof(coll), "%zu (%.1f %%)", s.collisions, pct(s.collisions, t));
    std::snprintf(line, sizeof(line), "%-12s %12.0f %12.0f %12.0f %9zu %9zu %17s\n", names[k],
                  pct(s.labels[0], t), pct(s.labels[1], t), pct(s.labels[2], t), t, s.frames, coll);
    out += line;
  }
  std::snprintf(line, sizeof(line), "%-12s %12zu %12zu %12zu %9zu %9zu %17zu\n", "All (count)",
                all.labels[0], all.labels[1], all.labels[2], all.total(), all.frames,
                all.collisions);
  out += line;
  std::snprintf(line, sizeof(line),
                "Labels: features inside each frame's unaugmented %.3g x %.3g m network crop "
                "(%d x %d cells); %zu within the whole local maps.\n",
                grid.crop_m, grid.crop_m, grid.cells, grid.cells, all.local_map_labels);
  out += line;
  out +=
      "Same-cell labels: dropped because another label of the frame kept their output cell "
      "(the one nearest the cell centre is kept).\n";
  out += "Frames per map:";
  for (const auto& [map, n] : stats.frames_per_map) out += " " + map + " " + std::to_string(n);
  out += "\n";
  return out;
}

}  // namespace navfeat::dataset
