#include "sim/plan/free_space.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/error.h"

namespace navfeat::sim::plan {

int CellMask::Count() const {
  return static_cast<int>(std::count_if(cells.begin(), cells.end(), [](uint8_t c) { return c; }));
}

std::vector<float> ClearanceM(const common::map::OccupancyGrid& grid) {
  const int w = grid.width(), h = grid.height();
  std::vector<float> out(static_cast<size_t>(w) * h, 0.0f);
  if (w == 0 || h == 0) return out;
  // A one-cell obstacle border stands for "outside the grid".
  cv::Mat free_img(h + 2, w + 2, CV_8U, cv::Scalar(0));
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      if (grid.IsFree(ix, iy)) free_img.at<uint8_t>(iy + 1, ix + 1) = 1;
    }
  }
  cv::Mat dist;
  cv::distanceTransform(free_img, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const float res = static_cast<float>(grid.resolution_m());
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const float d = dist.at<float>(iy + 1, ix + 1);
      out[static_cast<size_t>(iy) * w + ix] = d > 0.0f ? (d - 0.5f) * res : 0.0f;
    }
  }
  return out;
}

CellMask Traversable(const common::map::OccupancyGrid& grid, double radius_m) {
  return Traversable(grid, ClearanceM(grid), radius_m);
}

CellMask Traversable(const common::map::OccupancyGrid& grid, const std::vector<float>& clearance_m,
                     double radius_m) {
  CellMask mask(grid.width(), grid.height());
  bool any_free = false;
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < grid.width(); ++ix) {
      const size_t i = static_cast<size_t>(iy) * grid.width() + ix;
      if (grid.IsFree(ix, iy)) any_free = true;
      // A tiny tolerance so a radius equal to the clearance (a common hand-set value) fits.
      mask.cells[i] = grid.IsFree(ix, iy) && clearance_m[i] + 1e-6 >= radius_m ? 1 : 0;
    }
  }
  if (!any_free) throw common::Error("map has no free space: no cell is free (0..free_thresh)");
  if (mask.Count() == 0) {
    std::ostringstream msg;
    msg << "map has no free space for the robot: no free cell is at least " << radius_m
        << " m (the footprint radius) from the nearest wall or unknown cell";
    throw common::Error(msg.str());
  }
  return mask;
}

}  // namespace navfeat::sim::plan
