// Test helpers: tiny grids drawn as text. Rows are given top-down as in an image, so
// the last string is grid row iy = 0 (sim/map/grid.h). '#' occupied, '.' free,
// '?' unknown.
#ifndef NAVFEAT_SIM_PLAN_TEST_UTIL_H_
#define NAVFEAT_SIM_PLAN_TEST_UTIL_H_

#include <string>
#include <vector>

#include "sim/map/grid.h"

namespace navfeat::sim::plan {

inline map::OccupancyGrid AsciiGrid(const std::vector<std::string>& rows, double resolution_m = 1.0,
                                    double origin_x_m = 0.0, double origin_y_m = 0.0) {
  map::MapInfo info;
  info.resolution_m = resolution_m;
  info.origin = {origin_x_m, origin_y_m, 0.0};
  const int h = static_cast<int>(rows.size());
  const int w = h > 0 ? static_cast<int>(rows[0].size()) : 0;
  map::OccupancyGrid grid(w, h, info, map::kUnknown);
  for (int j = 0; j < h; ++j) {
    for (int ix = 0; ix < w; ++ix) {
      const char c = rows[j][ix];
      grid.at(ix, h - 1 - j) = c == '#' ? map::kOccupied : c == '.' ? map::kFree : map::kUnknown;
    }
  }
  return grid;
}

// A plus-shaped corridor: a size x size grid of walls with two free bands of
// `width` cells crossing at the centre, one wall cell left at each arm's end.
inline map::OccupancyGrid PlusGrid(int size, int width, double resolution_m) {
  map::MapInfo info;
  info.resolution_m = resolution_m;
  map::OccupancyGrid grid(size, size, info, map::kOccupied);
  const int lo = (size - width) / 2, hi = lo + width;
  for (int iy = 1; iy < size - 1; ++iy) {
    for (int ix = 1; ix < size - 1; ++ix) {
      if ((ix >= lo && ix < hi) || (iy >= lo && iy < hi)) grid.at(ix, iy) = map::kFree;
    }
  }
  return grid;
}

}  // namespace navfeat::sim::plan

#endif  // NAVFEAT_SIM_PLAN_TEST_UTIL_H_
