// Canvas: the generator's working raster. It holds the map being drawn (an
// OccupancyGrid in the map frame, origin yaw 0) and an owner layer recording which
// generated space (corridor, hall, room, doorway ...) claimed each cell, and the rigid
// transform from the building frame (where the layout is drawn) to the map frame.
//
// A cell is "in" a shape when the building-frame point of the cell centre has a signed
// distance < 0 (see geometry.h). Every rasterisation and every overlap test goes through
// the same cell centres, so what the layout checks is exactly what gets drawn.
#ifndef NAVFEAT_SIM_GEN_CANVAS_H_
#define NAVFEAT_SIM_GEN_CANVAS_H_

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "common/map/grid.h"
#include "sim/gen/geometry.h"

namespace navfeat::sim::gen {

class Canvas {
 public:
  // A width x height canvas at resolution_m whose cell (0,0) has its lower-left corner at
  // origin_m (map frame); all cells unknown and unowned.
  Canvas(int width, int height, double resolution_m, const Vec2& origin_m,
         const Rigid2& world_from_building);

  common::map::OccupancyGrid& grid() { return grid_; }
  const common::map::OccupancyGrid& grid() const { return grid_; }
  const Rigid2& world_from_building() const { return world_from_building_; }
  int width() const { return grid_.width(); }
  int height() const { return grid_.height(); }
  double resolution_m() const { return grid_.resolution_m(); }

  int owner(int ix, int iy) const { return owner_[static_cast<size_t>(iy) * width() + ix]; }
  int& owner(int ix, int iy) { return owner_[static_cast<size_t>(iy) * width() + ix]; }
  // The building-frame point of a cell centre, and the cell holding a building point.
  Vec2 CellCenterBuilding(int ix, int iy) const;
  bool CellOfBuilding(const Vec2& p_b, int* ix, int* iy) const;

  // Calls fn(ix, iy, signed_distance_m) for every canvas cell whose centre has signed
  // distance <= margin_m to `shape`.
  template <class F>
  void ForEachCell(const Shape& shape, double margin_m, F&& fn) const;

  // True when no cell owned by an id outside `allowed` has its centre closer than
  // gap_m to the shape (gap_m = 0: no such cell inside it), and the shape (grown by gap)
  // stays on the canvas.
  bool IsClear(const Shape& shape, double gap_m, std::initializer_list<int> allowed = {}) const;
  // Cells inside the shape become free; unowned ones are given to `id` (> 0).
  void Claim(const Shape& shape, int id);
  // Cells inside the shape get `value` (owners unchanged).
  void Paint(const Shape& shape, int8_t value);

 private:
  common::map::OccupancyGrid grid_;
  Rigid2 world_from_building_;
  std::vector<int> owner_;
};

template <class F>
void Canvas::ForEachCell(const Shape& shape, double margin_m, F&& fn) const {
  Vec2 lo, hi;
  shape.Bounds(&lo, &hi);
  lo -= Vec2(margin_m, margin_m);
  hi += Vec2(margin_m, margin_m);
  const double res = resolution_m();
  const Vec2 origin = grid_.info().origin.head<2>();
  Vec2 glo(1e300, 1e300), ghi(-1e300, -1e300);
  for (const Vec2& c : {lo, hi, Vec2(lo.x(), hi.y()), Vec2(hi.x(), lo.y())}) {
    const Vec2 g = (world_from_building_.Apply(c) - origin) / res;
    glo = glo.cwiseMin(g);
    ghi = ghi.cwiseMax(g);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(glo.x())));
  const int y0 = std::max(0, static_cast<int>(std::floor(glo.y())));
  const int x1 = std::min(width() - 1, static_cast<int>(std::ceil(ghi.x())));
  const int y1 = std::min(height() - 1, static_cast<int>(std::ceil(ghi.y())));
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      const double sd = shape.SignedDistance(CellCenterBuilding(ix, iy));
      if (sd <= margin_m) fn(ix, iy, sd);
    }
  }
}

}  // namespace navfeat::sim::gen

#endif  // NAVFEAT_SIM_GEN_CANVAS_H_
