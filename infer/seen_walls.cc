#include "infer/seen_walls.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "infer/pipeline.h"

namespace navfeat::infer {
namespace {

using common::map::OccupancyGrid;
using sim::world::UnknownPolicy;

constexpr int kAxisRadiusCells = 2;  // the 5 x 5 window of a cell's wall direction

bool FreeAt(const OccupancyGrid& g, int ix, int iy) {
  return g.Contains(ix, iy) && g.IsFree(ix, iy);
}

// The exposed faces of cell (ix, iy) (SeenWalls::faces_' bits), 0 if it is no surface cell.
// An obstacle is what stops the laser (sim/world/raycast.h).
uint8_t ExposedFaces(const OccupancyGrid& g, int ix, int iy, UnknownPolicy unknown) {
  const bool obstacle = g.IsOccupied(ix, iy) ||
                        (unknown == UnknownPolicy::kHit && g.at(ix, iy) == common::map::kUnknown);
  if (!obstacle) return 0;
  return (FreeAt(g, ix + 1, iy) ? 1 : 0) | (FreeAt(g, ix - 1, iy) ? 2 : 0) |
         (FreeAt(g, ix, iy + 1) ? 4 : 0) | (FreeAt(g, ix, iy - 1) ? 8 : 0);
}

// Surface cells, their exposed faces and their lengths, in storage order.
struct Surface {
  std::vector<Eigen::Vector2i> cells;
  std::vector<uint8_t> faces;
  std::vector<WallSample> samples;
};

Surface SurfaceOf(const OccupancyGrid& g, UnknownPolicy unknown) {
  const int w = g.width(), h = g.height();
  std::vector<uint8_t> faces(static_cast<size_t>(w) * h, 0);
  Surface s;
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const uint8_t f = ExposedFaces(g, ix, iy, unknown);
      faces[static_cast<size_t>(iy) * w + ix] = f;
      if (f) {
        s.cells.emplace_back(ix, iy);
        s.faces.push_back(f);
      }
    }
  }
  s.samples.reserve(s.cells.size());
  for (const Eigen::Vector2i& c : s.cells) {
    // The principal axis of the surface cells around: the wall's direction here.
    double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (int dy = -kAxisRadiusCells; dy <= kAxisRadiusCells; ++dy) {
      for (int dx = -kAxisRadiusCells; dx <= kAxisRadiusCells; ++dx) {
        const int x = c.x() + dx, y = c.y() + dy;
        if (!g.Contains(x, y) || !faces[static_cast<size_t>(y) * w + x]) continue;
        n += 1;
        sx += dx;
        sy += dy;
        sxx += dx * dx;
        syy += dy * dy;
        sxy += dx * dy;
      }
    }
    const double cxx = sxx - sx * sx / n, cyy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
    // A lone cell or a symmetric blob has no direction: atan2(0, 0) = 0, one cell's edge.
    const double phi = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
    const double along = std::max(std::abs(std::cos(phi)), std::abs(std::sin(phi)));
    s.samples.push_back({g.CellCenterWorld(c.x(), c.y()), g.resolution_m() / along});
  }
  return s;
}

}  // namespace

std::vector<WallSample> WallSurface(const OccupancyGrid& grid, UnknownPolicy unknown) {
  return SurfaceOf(grid, unknown).samples;
}

SeenWalls::SeenWalls(const sim::world::World& world, UnknownPolicy unknown, const FieldOfView& view,
                     double sight_tolerance_m)
    : world_(world), view_(view), sight_tolerance_m_(sight_tolerance_m) {
  if (!(sight_tolerance_m >= 0.0)) {
    throw common::Error("seen walls: sight_tolerance_m must be >= 0, got " +
                        std::to_string(sight_tolerance_m));
  }
  Surface s = SurfaceOf(world.grid(), unknown);
  samples_ = std::move(s.samples);
  cells_ = std::move(s.cells);
  faces_ = std::move(s.faces);
  seen_.assign(samples_.size(), false);
  const int h = world.grid().height();
  row_begin_.assign(h + 1, 0);
  for (const Eigen::Vector2i& c : cells_) ++row_begin_[c.y() + 1];
  for (int iy = 0; iy < h; ++iy) row_begin_[iy + 1] += row_begin_[iy];
}

void SeenWalls::Mark(const Pose2& robot, const Pose2& sensor) {
  const OccupancyGrid& g = world_.grid();
  if (cells_.empty()) return;
  // The view lies within this disc around the robot: its bounding box in cells.
  const double reach_m = std::min(view_.half_extent_m * std::sqrt(2.0), view_.max_range_m);
  const double reach_cells = reach_m / g.resolution_m();
  const Eigen::Vector2d rc = g.WorldToGrid(robot.translation());
  const int x0 = std::max(0, static_cast<int>(std::floor(rc.x() - reach_cells)));
  const int x1 = std::min(g.width() - 1, static_cast<int>(std::floor(rc.x() + reach_cells)));
  const int y0 = std::max(0, static_cast<int>(std::floor(rc.y() - reach_cells)));
  const int y1 = std::min(g.height() - 1, static_cast<int>(std::floor(rc.y() + reach_cells)));
  if (x0 > x1 || y0 > y1) return;
  const Eigen::Vector2d s = g.WorldToGrid(sensor.translation());
  for (int iy = y0; iy <= y1; ++iy) {
    const auto row_end = cells_.begin() + row_begin_[iy + 1];
    auto it = std::lower_bound(cells_.begin() + row_begin_[iy], row_end, x0,
                               [](const Eigen::Vector2i& c, int x) { return c.x() < x; });
    for (; it != row_end && it->x() <= x1; ++it) {
      const size_t i = it - cells_.begin();
      if (seen_[i]) continue;
      const int ix = it->x();
      const uint8_t f = faces_[i];
      const bool faces_sensor = ((f & 1) && s.x() > ix + 1) || ((f & 2) && s.x() < ix) ||
                                ((f & 4) && s.y() > iy + 1) || ((f & 8) && s.y() < iy);
      if (!faces_sensor) continue;
      const Eigen::Vector2d& p = samples_[i].position_m;
      if (InFieldOfView(view_, robot, p) && InSight(world_, sensor, p, sight_tolerance_m_)) {
        seen_[i] = true;
      }
    }
  }
}

std::vector<WallSample> SeenWalls::Seen() const {
  std::vector<WallSample> out;
  for (size_t i = 0; i < samples_.size(); ++i) {
    if (seen_[i]) out.push_back(samples_[i]);
  }
  return out;
}

}  // namespace navfeat::infer
