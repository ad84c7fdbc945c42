// A quick look at a generated map: the grid (free white, occupied black, unknown grey)
// with its labels — closed_room green, open_room blue (jamb line and midpoint),
// corridor purple — as a PNG, top row = highest grid row (grid.h). The full renderer
// with legend and scale bar is `navfeat map render`; this one is for the generator's
// own debugging and tests.
#ifndef NAVFEAT_SIM_GEN_PREVIEW_H_
#define NAVFEAT_SIM_GEN_PREVIEW_H_

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/map/grid.h"
#include "common/map/labels.h"

namespace navfeat::sim::gen {

// BGR image, `scale` pixels per cell (>= 1).
cv::Mat RenderPreview(const common::map::OccupancyGrid& grid, const common::map::MapLabels& labels,
                      int scale);
// window_m: empty, or x0, y0, x1, y1 in metres (map frame) to crop the picture to.
void WritePreview(const common::map::OccupancyGrid& grid, const common::map::MapLabels& labels,
                  int scale, const std::string& png_path, const std::vector<double>& window_m = {});

}  // namespace navfeat::sim::gen

#endif  // NAVFEAT_SIM_GEN_PREVIEW_H_
