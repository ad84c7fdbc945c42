// Exact 2D ray casting through an occupancy grid and against thin rectangles (door
// panels, sim/world/panel.h).
//
// Grid: the reference is an Amanatides–Woo DDA (CastGridPlain) visiting every cell the
// ray passes through, in order; the hit distance is where the ray enters the first hit
// cell (sub-cell exact, not the cell centre), computed from the crossed boundary's
// integer coordinate. The fast path (CastGrid, raycast_columns.cc) visits the same cells
// a column at a time and, far from walls, jumps by a precomputed clearance: the
// Euclidean distance from the cell (as a square) to the nearest hit square, which no
// point of the cell can undershoot, so a jump never crosses a wall and the result equals
// the plain DDA's. Rectangles are intersected analytically; the closest hit wins;
// nothing hit within max range -> exactly max range.
//
// What a hit is: an occupied cell (OccupancyGrid::IsOccupied); an unknown cell (-1) and
// everything outside the grid is a hit under UnknownPolicy::kHit (the default: a beam
// never sees into space the map does not know) and free under kFree (leaving the grid
// -> max range). Cells are closed squares: the range is the first point of the ray that
// lies in a hit cell, boundary included. So a ray starting inside or on a hit cell (or a
// rectangle) has range 0, a ray through the corner shared by two diagonal wall cells
// stops there (no leaking through diagonal walls), and a ray lying on a grid line
// touches the cells on both sides.
//
// Coordinates: origins and rectangles in world metres and yaw in radians in the map
// frame (common/map/grid.h, the grid's origin may be rotated); ranges in metres. The
// grid-level entry points take grid coordinates (cells, see grid.h) instead.
#ifndef NAVFEAT_SIM_WORLD_RAYCAST_H_
#define NAVFEAT_SIM_WORLD_RAYCAST_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/map/grid.h"
#include "sim/world/panel.h"

namespace navfeat::sim::world {

enum class UnknownPolicy { kFree, kHit };

class RayCaster {
 public:
  RayCaster() = default;
  explicit RayCaster(const common::map::OccupancyGrid& grid,
                     UnknownPolicy unknown = UnknownPolicy::kHit);

  void SetPanels(std::vector<Panel> panels) { panels_ = std::move(panels); }
  const std::vector<Panel>& panels() const { return panels_; }

  // Range in metres from origin_m along yaw_rad to the first hit, max_range_m if none.
  double Cast(const Eigen::Vector2d& origin_m, double yaw_rad, double max_range_m) const;

  // A fan of n rays from one origin: ray i at yaw0_rad + i * increment_rad. Writes n
  // ranges to out. The values of n calls of Cast (directions to within a few ulps),
  // faster: panels culled once, sin/cos once per 32 beams.
  void CastFan(const Eigen::Vector2d& origin_m, double yaw0_rad, double increment_rad, int n,
               double max_range_m, double* out) const;

  // Grid-only casts in grid units (cells) from a grid point, no panels: the benchmark's
  // and the tests' entry points. (dx, dy) must be a unit vector.
  double CastGrid(double gx, double gy, double dx, double dy, double max_range_cells) const;
  // The plain DDA without clearance skipping (the reference the fast path must equal).
  double CastGridPlain(double gx, double gy, double dx, double dy, double max_range_cells) const;

  int width() const { return width_; }
  int height() const { return height_; }
  bool IsHitCell(int ix, int iy) const;
  // Clearance of a cell in cells (0 next to a hit cell), see the top comment.
  float Clearance(int ix, int iy) const;

 private:
  // Cell codes (see code_).
  static constexpr uint8_t kHitCode = 255;   // a hit cell
  static constexpr uint8_t kExitCode = 254;  // padding under kFree: leaving -> max range
  static constexpr uint8_t kMaxSkip = 253;
  // floor() without a libm call (x86-64 without SSE4.1 has no rounding instruction).
  static int FloorToInt(double v) {
    const int i = static_cast<int>(v);
    return i - (v < i);
  }
  int64_t Index(int ix, int iy) const { return int64_t(iy + 1) * stride_ + ix + 1; }
  bool PointTouchesHit(double x, double y) const;
  double ClipToGrid(double& gx, double& gy, double dx, double dy) const;
  double CastOnGridLine(double gx, double gy, double dx, double dy, double max_range_cells) const;
  double CastGridImpl(double gx, double gy, double dx, double dy, double max_range_cells, bool skip,
                      bool columns) const;
  // The fast traversal (raycast_columns.cc); -1 when the ray meets a lattice point.
  double CastColumns(double gx, double gy, double dx, double dy, double max_range_cells) const;
  Eigen::Vector2d ToGrid(const Eigen::Vector2d& p_m) const;
  double CastCulled(const Eigen::Vector2d& origin_m, const Eigen::Vector2d& grid_origin,
                    const Eigen::Vector2d& dir, double max_range_m,
                    const std::vector<const Panel*>& panels, bool clear_origin) const;
  // The grid point lies strictly inside a grid cell that is not a hit.
  bool ClearOrigin(const Eigen::Vector2d& g) const;

  int width_ = 0, height_ = 0;
  double resolution_m_ = 1.0, inv_resolution_ = 1.0;
  Eigen::Vector3d origin_{0, 0, 0};
  double cos_o_ = 1.0, sin_o_ = 0.0;
  bool outside_hit_ = true;
  // Padded by one cell on every side so the DDA needs no bounds test in its loop. One
  // byte per cell: 255 hit, 254 leave the grid (padding under kFree), else how many
  // cells the ray may jump from anywhere in the cell (below the clearance).
  int stride_ = 0;
  std::vector<uint8_t> code_;
  std::vector<float> clearance_;  // same layout
  std::vector<Panel> panels_;
};

}  // namespace navfeat::sim::world

#endif  // NAVFEAT_SIM_WORLD_RAYCAST_H_
