#include "sim/gen/details.h"

#include <algorithm>
#include <cmath>

namespace navfeat::sim::gen {

double PanelHalfThickness(double resolution_m) { return 0.72 * resolution_m; }

void DrawWalls(const Plan& plan, double thickness_m, Canvas* canvas) {
  std::vector<Shape> spaces = plan.skeleton.AllShapes();
  for (const RoomPlan& r : plan.rooms) spaces.push_back(r.box);
  for (const auto* list : {&plan.doorways, &plan.alcoves, &plan.recesses}) {
    spaces.insert(spaces.end(), list->begin(), list->end());
  }
  map::OccupancyGrid& g = canvas->grid();
  for (const Shape& s : spaces) {
    const bool box = s.kind() == Shape::Kind::kBox;
    const Shape grown = box ? Shape::Box(s.center(), std::atan2(s.axis().y(), s.axis().x()),
                                         s.hx() + thickness_m, s.hy() + thickness_m)
                            : s;
    const double margin = box ? 0.0 : thickness_m;
    canvas->ForEachCell(grown, margin, [&](int ix, int iy, double sd) {
      if (sd < margin && g.at(ix, iy) == map::kUnknown) g.at(ix, iy) = map::kOccupied;
    });
  }
}

void DrawPillars(const std::vector<Vec2>& keep_clear, Plan* plan, Canvas* canvas,
                 common::Rng& rng) {
  for (const Hall& h : plan->skeleton.halls) {
    for (const Shape& part : h.parts) {
      Vec2 lo, hi;
      part.Bounds(&lo, &hi);
      const double area = (hi - lo).prod();
      const int n = area < 50 ? 0 : static_cast<int>(rng.UniformInt(0, 4));
      for (int k = 0; k < n; ++k) {
        const Vec2 c(rng.Uniform(lo.x(), hi.x()), rng.Uniform(lo.y(), hi.y()));
        if (part.SignedDistance(c) > -1.2) continue;
        bool ok = true;
        for (const Vec2& q : keep_clear) ok = ok && (q - c).norm() > 1.5;
        for (const DoorPlan& d : plan->doors)
          ok = ok && (0.5 * (d.jamb_a + d.jamb_b) - c).norm() > 2;
        if (!ok) continue;
        const double r = rng.Uniform(0.15, 0.35);
        const Shape p = rng.Bernoulli(0.5)
                            ? Shape::Disc(c, r)
                            : Shape::Box(c, std::atan2(part.axis().y(), part.axis().x()), r, r);
        canvas->Paint(p, map::kOccupied);
        plan->pillars.push_back(p);
      }
    }
  }
}

void DrawClutter(double density, const Plan& plan, Canvas* canvas, common::Rng& rng) {
  for (const RoomPlan& room : plan.rooms) {
    const Shape& box = room.box;
    const Vec2 u = box.axis(), n = Left(u);
    const double yaw = std::atan2(u.y(), u.x());
    // Keep the way in clear: around each door and its panel's sweep.
    std::vector<std::pair<Vec2, double>> zones;
    for (const DoorPlan& d : plan.doors) {
      const Vec2 mid = 0.5 * (d.jamb_a + d.jamb_b);
      if (box.SignedDistance(mid) > 1.5) continue;  // doors of this room or a neighbour
      zones.push_back({mid, 1.4});
      Vec2 hinge, end;
      d.PanelSegment(&hinge, &end);
      zones.push_back({hinge, (d.jamb_b - d.jamb_a).norm() + 0.15});
    }
    const double area = 4 * box.hx() * box.hy();
    const int n_items = static_cast<int>(std::round(density * area / 7.0 * rng.Uniform(0.3, 1.5)));
    int placed = 0;
    for (int k = 0; k < n_items * 3 && placed < n_items; ++k) {
      Shape item;
      const double r = rng.Uniform();
      if (r < 0.45) {
        // Desk, cabinet or shelf against a wall.
        const double len = rng.Uniform(0.8, 2.2), dep = rng.Uniform(0.35, 0.8);
        const int wall = static_cast<int>(rng.UniformInt(4));
        const bool along_u = wall < 2;
        const double half_span = along_u ? box.hx() : box.hy();
        const double half_depth = along_u ? box.hy() : box.hx();
        if (half_span < len / 2 + 0.1) continue;
        const double s = rng.Uniform(-half_span + len / 2, half_span - len / 2);
        const double off = half_depth - dep / 2 - rng.Uniform(0.0, 0.08);
        const double side = (wall % 2 == 0) ? 1 : -1;
        const Vec2 c = along_u ? box.center() + u * s + n * (side * off)
                               : box.center() + n * s + u * (side * off);
        item =
            along_u ? Shape::Box(c, yaw, len / 2, dep / 2) : Shape::Box(c, yaw, dep / 2, len / 2);
      } else {
        const Vec2 c = box.center() + u * rng.Uniform(-box.hx(), box.hx()) +
                       n * rng.Uniform(-box.hy(), box.hy());
        if (r < 0.7) {
          const double rot = rng.Bernoulli(0.7) ? yaw : rng.Uniform(0, M_PI);
          item = Shape::Box(c, rot, rng.Uniform(0.3, 1.0), rng.Uniform(0.3, 0.7));
        } else if (r < 0.85) {
          item = Shape::Disc(c, rng.Uniform(0.35, 0.7));
        } else {
          item = Shape::Disc(c, rng.Uniform(0.08, 0.2));  // chair, bin, plant
        }
      }
      bool ok = box.SignedDistance(item.center()) < 0;
      for (const auto& [zc, zr] : zones) ok = ok && item.SignedDistance(zc) > zr;
      if (!ok) continue;
      canvas->ForEachCell(item, 0.0, [&](int ix, int iy, double sd) {
        if (sd < 0 && canvas->owner(ix, iy) != room.id) ok = false;
      });
      if (!ok) continue;
      // Outlines: a scan sees only the faces; the inside stays unknown.
      ++placed;
      const bool outline = item.kind() != Shape::Kind::kDisc && rng.Bernoulli(0.35);
      const double rim = 1.5 * canvas->resolution_m();
      canvas->ForEachCell(item, 0.0, [&](int ix, int iy, double sd) {
        if (sd >= 0) return;
        canvas->grid().at(ix, iy) = (!outline || sd > -rim) ? map::kOccupied : map::kUnknown;
      });
    }
  }
}

void DrawPanels(const Plan& plan, Canvas* canvas) {
  const double h = PanelHalfThickness(canvas->resolution_m());
  for (const DoorPlan& d : plan.doors) {
    if (!d.panel) continue;
    Vec2 hinge, end;
    d.PanelSegment(&hinge, &end);
    canvas->Paint(Shape::Segment(hinge, end, h), map::kOccupied);
  }
}

}  // namespace navfeat::sim::gen
