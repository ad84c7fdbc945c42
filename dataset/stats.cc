#include "dataset/stats.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace navfeat::dataset {

size_t DatasetStats::frames() const {
  size_t n = 0;
  for (const SplitStats& s : splits) n += s.frames;
  return n;
}

void AddFrame(const Frame& frame, const GridOptions& grid, DatasetStats& stats) {
  const int split = frame.split ? static_cast<int>(*frame.split) : kNoSplit;
  SplitStats& s = stats.splits[split];
  MapStats& m = stats.maps[frame.map];
  ++s.frames;
  ++m.frames[split];
  stats.local_map_m =
      std::max(stats.local_map_m,
               std::max(frame.gmap.height_px, frame.gmap.width_px) * frame.gmap.resolution_m);
  // Classes of the labels per cell, for the same-cell pairs.
  std::vector<std::vector<int>> cells(static_cast<size_t>(grid.cells) * grid.cells);
  for (const FrameFeature& f : frame.features) {
    const int cls = static_cast<int>(f.cls);
    ++s.local_map[cls];
    int row, col;
    double x, y;
    if (!LocateInGrid(f.position_m, grid, row, col, x, y)) continue;
    ++s.view[cls];
    ++m.view_labels[split];
    cells[static_cast<size_t>(row) * grid.cells + col].push_back(cls);
  }
  for (const std::vector<int>& c : cells) {
    if (c.size() < 2) continue;
    ++s.crowded_cells;
    s.collisions += c.size() - 1;
    for (size_t i = 0; i < c.size(); ++i) {
      for (size_t j = i + 1; j < c.size(); ++j) {
        ++s.pairs[std::min(c[i], c[j])][std::max(c[i], c[j])];
      }
    }
  }
}

DatasetStats ComputeStats(const Dataset& dataset, const GridOptions& grid) {
  DatasetStats stats;
  for (size_t i = 0; i < dataset.size(); ++i) AddFrame(dataset.Read(i), grid, stats);
  return stats;
}

namespace {

constexpr const char* kSplitNames[4] = {"Train", "Validation", "Test", "No split"};

double Percent(size_t part, size_t whole) {
  return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
}

// One Table I block: per split "% (count)" per class, total, frames, labels per frame.
std::string ClassTable(const DatasetStats& stats, bool view) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof(line), "%-11s %15s %15s %15s %9s %8s %7s\n", "", "Closed Room",
                "Open Room", "Corridor", "Total", "Frames", "Per");
  out += line;
  std::snprintf(line, sizeof(line), "%-11s %15s %15s %15s %9s %8s %7s\n", "", "% (labels)",
                "% (labels)", "% (labels)", "labels", "", "frame");
  out += line;
  for (int k = 0; k < 4; ++k) {
    const SplitStats& s = stats.splits[k];
    if (k == kNoSplit && s.frames == 0) continue;
    const ClassCounts& c = view ? s.view : s.local_map;
    const size_t t = view ? s.view_total() : s.local_map_total();
    char cell[3][32];
    for (int j = 0; j < 3; ++j) {
      std::snprintf(cell[j], sizeof(cell[j]), "%3.0f (%zu)", Percent(c[j], t), c[j]);
    }
    std::snprintf(line, sizeof(line), "%-11s %15s %15s %15s %9zu %8zu %7.2f\n", kSplitNames[k],
                  cell[0], cell[1], cell[2], t, s.frames,
                  s.frames ? static_cast<double>(t) / s.frames : 0.0);
    out += line;
  }
  return out;
}

}  // namespace

std::string FormatStats(const DatasetStats& stats, const GridOptions& grid) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof(line),
                "Network view (the paper's count): labels inside each frame's unaugmented "
                "%.3g x %.3g m crop (%d x %d cells), once per frame\n",
                grid.crop_m, grid.crop_m, grid.cells, grid.cells);
  out += line;
  out += ClassTable(stats, true);
  out += "Paper (Table I)";
  for (int k = 0; k < 3; ++k) {
    std::snprintf(line, sizeof(line), "%s %s %d / %d / %d %% of %zu", k ? ";" : ":", kSplitNames[k],
                  kPaperPercent[k][0], kPaperPercent[k][1], kPaperPercent[k][2], kPaperLabels[k]);
    out += line;
  }
  out += "\nReached:";
  for (int k = 0; k < 3; ++k) {
    const size_t t = stats.splits[k].view_total();
    std::snprintf(line, sizeof(line), " %s %.0f %%%s", kSplitNames[k], Percent(t, kPaperLabels[k]),
                  t >= kPaperLabels[k] ? " (yes)" : " (no)");
    out += line;
  }
  out += " of the paper's labels\n\n";

  std::snprintf(line, sizeof(line),
                "Local map: labels inside each frame's whole %.3g x %.3g m local map\n",
                stats.local_map_m, stats.local_map_m);
  out += line;
  out += ClassTable(stats, false);

  out +=
      "\nSame-cell labels (network view): cells holding more than one label keep the one "
      "nearest the cell centre;\nthe others are dropped from the targets. Pairs by class "
      "(C closed_room, O open_room, R corridor):\n";
  std::snprintf(line, sizeof(line), "%-11s %8s %13s %6s %6s %6s %6s %6s %6s\n", "", "cells",
                "dropped", "C+C", "C+O", "C+R", "O+O", "O+R", "R+R");
  out += line;
  for (int k = 0; k < 4; ++k) {
    const SplitStats& s = stats.splits[k];
    if (k == kNoSplit && s.frames == 0) continue;
    char dropped[32];
    std::snprintf(dropped, sizeof(dropped), "%zu (%.1f %%)", s.collisions,
                  Percent(s.collisions, s.view_total()));
    std::snprintf(line, sizeof(line), "%-11s %8zu %13s %6zu %6zu %6zu %6zu %6zu %6zu\n",
                  kSplitNames[k], s.crowded_cells, dropped, s.pairs[0][0], s.pairs[0][1],
                  s.pairs[0][2], s.pairs[1][1], s.pairs[1][2], s.pairs[2][2]);
    out += line;
  }

  out += "\nPer map: frames and network-view labels per split (train / val / test / none)\n";
  for (const auto& [name, m] : stats.maps) {
    std::snprintf(line, sizeof(line),
                  "  %-24s frames %6zu / %6zu / %6zu / %6zu   labels %7zu / %7zu / %7zu / %7zu\n",
                  name.c_str(), m.frames[0], m.frames[1], m.frames[2], m.frames[3],
                  m.view_labels[0], m.view_labels[1], m.view_labels[2], m.view_labels[3]);
    out += line;
  }
  return out;
}

}  // namespace navfeat::dataset
