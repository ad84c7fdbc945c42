#include "sim/gen/canvas.h"

namespace navfeat::sim::gen {

Canvas::Canvas(int width, int height, double resolution_m, const Vec2& origin_m,
               const Rigid2& world_from_building)
    : world_from_building_(world_from_building), owner_(static_cast<size_t>(width) * height, 0) {
  common::map::MapInfo info;
  info.resolution_m = resolution_m;
  info.origin = Eigen::Vector3d(origin_m.x(), origin_m.y(), 0.0);
  grid_ = common::map::OccupancyGrid(width, height, info, common::map::kUnknown);
}

Vec2 Canvas::CellCenterBuilding(int ix, int iy) const {
  const double res = resolution_m();
  const Vec2 w = grid_.info().origin.head<2>() + Vec2((ix + 0.5) * res, (iy + 0.5) * res);
  return world_from_building_.Inverse(w);
}

bool Canvas::CellOfBuilding(const Vec2& p_b, int* ix, int* iy) const {
  const Vec2 g = (world_from_building_.Apply(p_b) - grid_.info().origin.head<2>()) / resolution_m();
  *ix = static_cast<int>(std::floor(g.x()));
  *iy = static_cast<int>(std::floor(g.y()));
  return grid_.Contains(*ix, *iy);
}

bool Canvas::IsClear(const Shape& shape, double gap_m, std::initializer_list<int> allowed) const {
  // Off-canvas test: the grown bounds must map inside the canvas.
  Vec2 lo, hi;
  shape.Bounds(&lo, &hi);
  const double m = gap_m + resolution_m();
  for (const Vec2& c : {Vec2(lo.x() - m, lo.y() - m), Vec2(hi.x() + m, hi.y() + m),
                        Vec2(lo.x() - m, hi.y() + m), Vec2(hi.x() + m, lo.y() - m)}) {
    int ix, iy;
    if (!CellOfBuilding(c, &ix, &iy)) return false;
  }
  bool clear = true;
  // Strictly closer than the gap: a neighbour exactly gap_m away is allowed.
  const double limit = gap_m > 0 ? gap_m - 1e-9 : 0.0;
  ForEachCell(shape, gap_m, [&](int ix, int iy, double sd) {
    if (!clear || sd >= limit) return;
    const int o = owner(ix, iy);
    if (o == 0) return;
    for (int a : allowed) {
      if (o == a) return;
    }
    clear = false;
  });
  return clear;
}

void Canvas::Claim(const Shape& shape, int id) {
  ForEachCell(shape, 0.0, [&](int ix, int iy, double sd) {
    if (sd >= 0) return;
    grid_.at(ix, iy) = common::map::kFree;
    if (owner(ix, iy) == 0) owner(ix, iy) = id;
  });
}

void Canvas::Paint(const Shape& shape, int8_t value) {
  ForEachCell(shape, 0.0, [&](int ix, int iy, double sd) {
    if (sd < 0) grid_.at(ix, iy) = value;
  });
}

}  // namespace navfeat::sim::gen
