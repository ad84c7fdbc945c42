// Test helpers: tiny grids drawn as text. Rows are given top-down as in an image, so
// the last string is grid row iy = 0 (common/map/grid.h). '#' occupied, '.' free,
// '?' unknown.
#ifndef NAVFEAT_SIM_PLAN_TEST_UTIL_H_
#define NAVFEAT_SIM_PLAN_TEST_UTIL_H_

#include <string>
#include <vector>

#include "common/map/grid.h"

namespace navfeat::sim::plan {

inline common::map::OccupancyGrid AsciiGrid(const std::vector<std::string>& rows,
                                            double resolution_m = 1.0, double origin_x_m = 0.0,
                                            double origin_y_m = 0.0) {
  common::map::MapInfo info;
  info.resolution_m = resolution_m;
  info.origin = {origin_x_m, origin_y_m, 0.0};
  const int h = static_cast<int>(rows.size());
  const int w = h > 0 ? static_cast<int>(rows[0].size()) : 0;
  common::map::OccupancyGrid grid(w, h, info, common::map::kUnknown);
  for (int j = 0; j < h; ++j) {
    for (int ix = 0; ix < w; ++ix) {
      const char c = rows[j][ix];
      grid.at(ix, h - 1 - j) = c == '#'   ? common::map::kOccupied
                               : c == '.' ? common::map::kFree
                                          : common::map::kUnknown;
    }
  }
  return grid;
}

// A plus-shaped corridor: a size x size grid of walls with two free bands of
// `width` cells crossing at the centre, one wall cell left at each arm's end.
inline common::map::OccupancyGrid PlusGrid(int size, int width, double resolution_m) {
  common::map::MapInfo info;
  info.resolution_m = resolution_m;
  common::map::OccupancyGrid grid(size, size, info, common::map::kOccupied);
  const int lo = (size - width) / 2, hi = lo + width;
  for (int iy = 1; iy < size - 1; ++iy) {
    for (int ix = 1; ix < size - 1; ++ix) {
      if ((ix >= lo && ix < hi) || (iy >= lo && iy < hi)) grid.at(ix, iy) = common::map::kFree;
    }
  }
  return grid;
}

// Two areas joined by a corridor, 0.1 m cells, walls all round: the left area
// 4 x 5 m (cells x 1..40), the corridor 2 m long (x 41..60) and `corridor_cells` wide
// (rows 26 - corridor_cells / 2 up), the right area 3 x 5 m (x 61..90); rows 1..50.
inline common::map::OccupancyGrid DumbbellGrid(int corridor_cells) {
  common::map::MapInfo info;
  info.resolution_m = 0.1;
  common::map::OccupancyGrid grid(92, 52, info, common::map::kOccupied);
  const int lo = 26 - corridor_cells / 2, hi = lo + corridor_cells;
  for (int iy = 1; iy <= 50; ++iy) {
    for (int ix = 1; ix <= 90; ++ix) {
      const bool corridor = ix > 40 && ix <= 60;
      if (!corridor || (iy >= lo && iy < hi)) grid.at(ix, iy) = common::map::kFree;
    }
  }
  return grid;
}

}  // namespace navfeat::sim::plan

#endif  // NAVFEAT_SIM_PLAN_TEST_UTIL_H_
