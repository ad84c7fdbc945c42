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
  common::map::OccupancyGrid& g = canvas->grid();
  for (const Shape& s : spaces) {
    const bool box = s.kind() == Shape::Kind::kBox;
    const Shape grown = box ? Shape::Box(s.center(), std::atan2(s.axis().y(), s.axis().x()),
                                         s.hx() + thickness_m, s.hy() + thickness_m)
                            : s;
    const double margin = box ? 0.0 : thickness_m;
    canvas->ForEachCell(grown, margin, [&](int ix, int iy, double sd) {
      if (sd < margin && g.at(ix, iy) == common::map::kUnknown)
        g.at(ix, iy) = common::map::kOccupied;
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
        canvas->Paint(p, common::map::kOccupied);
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
        canvas->grid().at(ix, iy) =
            (!outline || sd > -rim) ? common::map::kOccupied : common::map::kUnknown;
      });
    }
  }
}

namespace {

// One furniture group in its own frame (x along the hall part's axis or turned), as dots
// (legs: centre, radius) and boxes (desk or partition outlines, tables seen whole).
struct FurnitureGroup {
  std::vector<std::pair<Vec2, double>> dots;
  std::vector<Shape> boxes;
};

// Up to four legs of a rectangle of half sizes (hx, hy) centred at c, yaw.
void AddLegs(const Vec2& c, double yaw, double hx, double hy, double leg_r, int legs,
             common::Rng& rng, FurnitureGroup* g) {
  const Vec2 u(std::cos(yaw), std::sin(yaw)), n = Left(u);
  const Vec2 corners[4] = {c + u * hx + n * hy, c - u * hx + n * hy, c - u * hx - n * hy,
                           c + u * hx - n * hy};
  const int first = static_cast<int>(rng.UniformInt(4));
  for (int k = 0; k < legs; ++k) g->dots.push_back({corners[(first + k) % 4], leg_r});
}

// A chair beside point p: legs of a 0.4 m square, or its base as one small disc.
void AddChair(const Vec2& p, double leg_r, common::Rng& rng, FurnitureGroup* g) {
  if (rng.Bernoulli(0.3)) {
    g->dots.push_back({p, rng.Uniform(0.1, 0.2)});
  } else {
    AddLegs(p, rng.Uniform(0, M_PI), 0.2, 0.2, leg_r, static_cast<int>(rng.UniformInt(2, 5)), rng,
            g);
  }
}

FurnitureGroup MakeGroup(const Vec2& c, double yaw, double res, common::Rng& rng) {
  FurnitureGroup g;
  // A leg must cover a cell centre wherever it falls.
  const double leg_min = 0.75 * res;
  auto leg = [&] { return std::max(leg_min, rng.Uniform(0.02, 0.06)); };
  const Vec2 u(std::cos(yaw), std::sin(yaw)), n = Left(u);
  const double r = rng.Uniform();
  if (r < 0.45) {  // a table with chairs round it
    const double hx = rng.Uniform(0.35, 0.9), hy = rng.Uniform(0.3, 0.5);
    if (rng.Bernoulli(0.65)) {
      AddLegs(c, yaw, hx, hy, leg(), 4, rng, &g);
    } else {
      g.boxes.push_back(Shape::Box(c, yaw, hx, hy));
    }
    const int chairs = static_cast<int>(rng.UniformInt(0, 7));
    for (int k = 0; k < chairs; ++k) {
      const bool long_side = rng.Bernoulli(0.7);
      const double side = rng.Bernoulli(0.5) ? 1 : -1, off = rng.Uniform(0.35, 0.6);
      const Vec2 p = long_side ? c + u * rng.Uniform(-hx, hx) + n * (side * (hy + off))
                               : c + n * rng.Uniform(-hy, hy) + u * (side * (hx + off));
      AddChair(p, leg(), rng, &g);
    }
  } else if (r < 0.75) {  // a row of desks (or two, back to back) with chairs in front
    const int desks = static_cast<int>(rng.UniformInt(2, 5));
    const bool two_rows = rng.Bernoulli(0.4);
    const double hx = rng.Uniform(0.6, 0.8), hy = rng.Uniform(0.3, 0.4);
    const bool outlines = rng.Bernoulli(0.5);
    for (int row = 0; row < (two_rows ? 2 : 1); ++row) {
      const double y = two_rows ? (row == 0 ? hy : -hy) : 0.0;
      for (int k = 0; k < desks; ++k) {
        const Vec2 d = c + u * ((k - 0.5 * (desks - 1)) * 2 * hx) + n * y;
        if (outlines) {
          g.boxes.push_back(Shape::Box(d, yaw, hx - 0.02, hy - 0.02));
        } else {
          AddLegs(d, yaw, hx - 0.05, hy - 0.05, leg(), 4, rng, &g);
        }
        if (rng.Bernoulli(0.7)) {
          const double side = two_rows ? (row == 0 ? 1 : -1) : 1;
          AddChair(d + n * (side * (hy + 0.45)), leg(), rng, &g);
        }
      }
    }
  } else {  // a field of chair legs (rows of seats, a cafeteria)
    const double hx = rng.Uniform(0.8, 2.0), hy = rng.Uniform(0.8, 1.5);
    const int legs = static_cast<int>(rng.UniformInt(8, 31));
    for (int k = 0; k < legs; ++k) {
      g.dots.push_back({c + u * rng.Uniform(-hx, hx) + n * rng.Uniform(-hy, hy), leg()});
    }
  }
  return g;
}

}  // namespace

int DrawFurnitureGroups(double density, const std::vector<Vec2>& keep_clear, const Plan& plan,
                        Canvas* canvas, common::Rng& rng) {
  if (!(density > 0)) return 0;
  std::vector<Vec2> doors;
  for (const DoorPlan& d : plan.doors) doors.push_back(0.5 * (d.jamb_a + d.jamb_b));
  // Where groups go, and how far inside: hall parts keep a 1 m band free for the robot
  // all round; rooms (seen through their doorways) 0.3 m from their walls.
  struct Area {
    const Shape* shape;
    double margin_m, per_group_m2;
  };
  std::vector<Area> areas;
  for (const Hall& h : plan.skeleton.halls) {
    for (const Shape& part : h.parts) areas.push_back({&part, 1.0, 12.0});
  }
  for (const RoomPlan& room : plan.rooms) areas.push_back({&room.box, 0.3, 10.0});
  const double res = canvas->resolution_m();
  int drawn = 0;
  for (const Area& area : areas) {
    const Shape& part = *area.shape;
    Vec2 lo, hi;
    part.Bounds(&lo, &hi);
    const double m2 = (hi - lo).prod();
    if (m2 < 12) continue;
    const double part_yaw = std::atan2(part.axis().y(), part.axis().x());
    const int n =
        static_cast<int>(std::round(density * m2 / area.per_group_m2 * rng.Uniform(0.3, 1.5)));
    for (int tries = 0, placed = 0; tries < 3 * n && placed < n; ++tries) {
      const Vec2 c(rng.Uniform(lo.x(), hi.x()), rng.Uniform(lo.y(), hi.y()));
      const double yaw = rng.Bernoulli(0.75) ? part_yaw + (rng.Bernoulli(0.5) ? 0 : M_PI / 2)
                                             : rng.Uniform(0, M_PI);
      const FurnitureGroup g = MakeGroup(c, yaw, res, rng);
      auto clear = [&](const Vec2& p, double pad) {
        if (part.SignedDistance(p) > -area.margin_m - pad) return false;
        for (const Vec2& q : keep_clear)
          if ((q - p).norm() < 1.5 + pad) return false;
        for (const Vec2& q : doors)
          if ((q - p).norm() < 2.0 + pad) return false;
        return true;
      };
      bool ok = true;
      for (const auto& [p, r] : g.dots) ok = ok && clear(p, r);
      for (const Shape& b : g.boxes) ok = ok && clear(b.center(), std::hypot(b.hx(), b.hy()));
      if (!ok) continue;
      ++placed;
      ++drawn;
      for (const auto& [p, r] : g.dots) canvas->Paint(Shape::Disc(p, r), common::map::kOccupied);
      // Outlines: a scan sees the faces; the inside stays as it was.
      const double rim = 1.5 * res;
      for (const Shape& b : g.boxes) {
        canvas->ForEachCell(b, 0.0, [&](int ix, int iy, double sd) {
          if (sd < 0 && sd > -rim) canvas->grid().at(ix, iy) = common::map::kOccupied;
        });
      }
    }
  }
  return drawn;
}

void DrawPanels(const Plan& plan, Canvas* canvas) {
  const double h = PanelHalfThickness(canvas->resolution_m());
  for (const DoorPlan& d : plan.doors) {
    if (!d.panel) continue;
    Vec2 hinge, end;
    d.PanelSegment(&hinge, &end);
    canvas->Paint(Shape::Segment(hinge, end, h), common::map::kOccupied);
  }
}

}  // namespace navfeat::sim::gen
