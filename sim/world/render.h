// Debug pictures of a World: the grid (free white, occupied black, unknown grey), the
// door panels (red, open ones) and (dark red, closed ones), and laser scans (beams as
// light blue lines, returns as blue dots, no-return beams not drawn to their end
// point, the sensor as a green dot with a heading tick).
//
// Coordinates: image x = grid x, image row = (height - grid y) (images run top-down),
// each grid cell drawn as `scale` x `scale` pixels; world points go through
// OccupancyGrid::WorldToGrid, so rotated grid origins draw correctly.
#ifndef NAVFEAT_SIM_WORLD_RENDER_H_
#define NAVFEAT_SIM_WORLD_RENDER_H_

#include <opencv2/core.hpp>
#include <vector>

#include "sim/world/lidar.h"
#include "sim/world/world.h"

namespace navfeat::sim::world {

// BGR image of the grid alone, scale pixels per cell (scale >= 1).
cv::Mat RenderGrid(const common::map::OccupancyGrid& grid, int scale = 1);
// The grid, the run's door panels and the scans.
cv::Mat RenderWorld(const World& world, const std::vector<Scan>& scans, int scale = 1);
// Pixel position of a world point in a picture made with `scale`.
cv::Point2d ToPixel(const common::map::OccupancyGrid& grid, const Eigen::Vector2d& p_m, int scale);

}  // namespace navfeat::sim::world

#endif  // NAVFEAT_SIM_WORLD_RENDER_H_
