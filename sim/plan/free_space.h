// Free space for planning: the clearance of every cell (exact Euclidean distance
// transform, Felzenszwalb–Huttenlocher via OpenCV's DIST_MASK_PRECISE) and the cells a
// robot of a given footprint radius may occupy with its centre.
//
// Coordinates are the grid's (common/map/grid.h): cell (ix, iy), rows from the bottom,
// index = iy * width + ix. Unknown cells and everything outside the grid count as
// obstacles, so a plan never leaves the mapped free space.
#ifndef NAVFEAT_SIM_PLAN_FREE_SPACE_H_
#define NAVFEAT_SIM_PLAN_FREE_SPACE_H_

#include <cstdint>
#include <vector>

#include "common/map/grid.h"

namespace navfeat::sim::plan {

// A boolean per cell, laid out like OccupancyGrid (index = iy * width + ix).
struct CellMask {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> cells;

  CellMask() = default;
  CellMask(int w, int h, uint8_t fill = 0)
      : width(w), height(h), cells(static_cast<size_t>(w) * h, fill) {}
  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  // Outside the mask reads as false.
  bool at(int ix, int iy) const {
    return Contains(ix, iy) && cells[static_cast<size_t>(iy) * width + ix] != 0;
  }
  void set(int ix, int iy, bool v) { cells[static_cast<size_t>(iy) * width + ix] = v ? 1 : 0; }
  int Count() const;
};

// Distance in metres from each cell's centre to the nearest obstacle cell (occupied,
// unknown, or outside the grid), measured to that cell's near edge: the centre-to-centre
// distance minus half a cell, which is exact along the axes. Obstacle cells get 0.
std::vector<float> ClearanceM(const common::map::OccupancyGrid& grid);

// Cells whose clearance is at least `radius_m`: where a disc of that radius fits.
// Throws common::Error if the grid has no free cell, or none with enough clearance.
CellMask Traversable(const common::map::OccupancyGrid& grid, double radius_m);
CellMask Traversable(const common::map::OccupancyGrid& grid, const std::vector<float>& clearance_m,
                     double radius_m);

}  // namespace navfeat::sim::plan

#endif  // NAVFEAT_SIM_PLAN_FREE_SPACE_H_
