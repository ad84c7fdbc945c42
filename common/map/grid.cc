#include "common/map/grid.h"

#include <cmath>

namespace navfeat::common::map {

OccupancyGrid::OccupancyGrid(int width, int height, const MapInfo& info, int8_t fill)
    : width_(width),
      height_(height),
      info_(info),
      cells_(static_cast<size_t>(width) * height, fill) {}

bool OccupancyGrid::IsOccupied(int ix, int iy) const {
  const int8_t v = at(ix, iy);
  return v >= 0 && v >= info_.occupied_thresh * 100.0;
}

bool OccupancyGrid::IsFree(int ix, int iy) const {
  const int8_t v = at(ix, iy);
  return v >= 0 && v <= info_.free_thresh * 100.0;
}

Eigen::Vector2d OccupancyGrid::WorldToGrid(const Eigen::Vector2d& world_m) const {
  return GridLocator(*this).Grid(world_m);
}

Eigen::Vector2d OccupancyGrid::GridToWorld(const Eigen::Vector2d& grid) const {
  const double c = std::cos(info_.origin.z()), s = std::sin(info_.origin.z());
  const Eigen::Vector2d d = grid * info_.resolution_m;
  return info_.origin.head<2>() + Eigen::Vector2d(c * d.x() - s * d.y(), s * d.x() + c * d.y());
}

Eigen::Vector2i OccupancyGrid::WorldToCell(const Eigen::Vector2d& world_m) const {
  return GridLocator(*this).Cell(world_m);
}

Eigen::Vector2d OccupancyGrid::CellCenterWorld(int ix, int iy) const {
  return GridToWorld(Eigen::Vector2d(ix + 0.5, iy + 0.5));
}

bool OccupancyGrid::operator==(const OccupancyGrid& other) const {
  return width_ == other.width_ && height_ == other.height_ &&
         info_.resolution_m == other.info_.resolution_m && info_.origin == other.info_.origin &&
         info_.negate == other.info_.negate &&
         info_.occupied_thresh == other.info_.occupied_thresh &&
         info_.free_thresh == other.info_.free_thresh && info_.mode == other.info_.mode &&
         cells_ == other.cells_;
}

}  // namespace navfeat::common::map
