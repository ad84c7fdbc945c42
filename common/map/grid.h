// OccupancyGrid: a 2D occupancy map with the semantics of ROS map_server / nav_msgs.
//
// Cell values follow nav_msgs/OccupancyGrid: -1 = unknown, 0..100 = occupancy in
// percent (trinary maps hold only 0, 100 and -1; "scale" maps hold any 0..100).
//
// Coordinate convention (the one place it is defined; every module uses these helpers):
//   - Cells are (ix, iy), ix = column growing with +x, iy = row growing with +y.
//     Storage is row-major from the BOTTOM row: index = iy * width + ix. Image row j of
//     the map's PGM/PNG is grid row iy = height - 1 - j (images are stored top-down).
//   - The world frame is the map frame of ROS, in metres. `origin` is the world pose
//     (x, y, yaw) of the lower-left corner of cell (0, 0). A world point p maps to the
//     grid point q = R(-yaw) * (p - origin.xy) / resolution, and the cell containing q is
//     (floor(q.x), floor(q.y)). Cell (ix, iy) covers [ix, ix+1) x [iy, iy+1) in grid
//     units; its centre is (ix + 0.5, iy + 0.5).
#ifndef NAVFEAT_COMMON_MAP_GRID_H_
#define NAVFEAT_COMMON_MAP_GRID_H_

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace navfeat::common::map {

inline constexpr int8_t kUnknown = -1;
inline constexpr int8_t kFree = 0;
inline constexpr int8_t kOccupied = 100;

enum class MapMode { kTrinary, kScale, kRaw };

// Everything of a map_server YAML besides the image itself.
struct MapInfo {
  double resolution_m = 0.05;             // metres per cell edge
  Eigen::Vector3d origin{0.0, 0.0, 0.0};  // x_m, y_m, yaw_rad of cell (0,0)'s lower-left corner
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  OccupancyGrid(int width, int height, const MapInfo& info, int8_t fill = kUnknown);

  int width() const { return width_; }
  int height() const { return height_; }
  const MapInfo& info() const { return info_; }
  MapInfo& mutable_info() { return info_; }
  double resolution_m() const { return info_.resolution_m; }

  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  int8_t at(int ix, int iy) const { return cells_[Index(ix, iy)]; }
  int8_t& at(int ix, int iy) { return cells_[Index(ix, iy)]; }
  // Cells outside the grid read as unknown.
  int8_t ValueOr(int ix, int iy, int8_t outside = kUnknown) const {
    return Contains(ix, iy) ? at(ix, iy) : outside;
  }
  // Occupied: value >= occupied_thresh * 100. Free: 0 <= value <= free_thresh * 100.
  bool IsOccupied(int ix, int iy) const;
  bool IsFree(int ix, int iy) const;

  const std::vector<int8_t>& cells() const { return cells_; }
  std::vector<int8_t>& mutable_cells() { return cells_; }

  // World (metres, map frame) <-> continuous grid coordinates (cell units, see above).
  Eigen::Vector2d WorldToGrid(const Eigen::Vector2d& world_m) const;
  Eigen::Vector2d GridToWorld(const Eigen::Vector2d& grid) const;
  // The cell containing a world point (may lie outside the grid; check Contains).
  Eigen::Vector2i WorldToCell(const Eigen::Vector2d& world_m) const;
  // The world position of a cell's centre.
  Eigen::Vector2d CellCenterWorld(int ix, int iy) const;

  // Width and height of the covered area in metres.
  double width_m() const { return width_ * info_.resolution_m; }
  double height_m() const { return height_ * info_.resolution_m; }

  bool operator==(const OccupancyGrid& other) const;

 private:
  size_t Index(int ix, int iy) const { return static_cast<size_t>(iy) * width_ + ix; }

  int width_ = 0;
  int height_ = 0;
  MapInfo info_;
  std::vector<int8_t> cells_;
};

// WorldToGrid / WorldToCell of one grid for many points: the origin yaw's cosine and sine
// computed once (the grid's own functions go through it, so the results are the same bits).
class GridLocator {
 public:
  explicit GridLocator(const OccupancyGrid& grid)
      : c_(std::cos(grid.info().origin.z())),
        s_(std::sin(grid.info().origin.z())),
        resolution_m_(grid.info().resolution_m),
        origin_m_(grid.info().origin.head<2>()) {}
  Eigen::Vector2d Grid(const Eigen::Vector2d& world_m) const {
    const Eigen::Vector2d d = world_m - origin_m_;
    return Eigen::Vector2d(c_ * d.x() + s_ * d.y(), -s_ * d.x() + c_ * d.y()) / resolution_m_;
  }
  Eigen::Vector2i Cell(const Eigen::Vector2d& world_m) const {
    const Eigen::Vector2d g = Grid(world_m);
    return Eigen::Vector2i(static_cast<int>(std::floor(g.x())),
                           static_cast<int>(std::floor(g.y())));
  }

 private:
  double c_, s_, resolution_m_;
  Eigen::Vector2d origin_m_;
};

}  // namespace navfeat::common::map

#endif  // NAVFEAT_COMMON_MAP_GRID_H_
