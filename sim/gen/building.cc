#include "sim/gen/building.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "common/random.h"
#include "sim/gen/canvas.h"
#include "sim/gen/details.h"
#include "sim/gen/noise.h"
#include "sim/gen/plan.h"
#include "sim/gen/rooms.h"

namespace navfeat::sim::gen {
namespace {

using common::Rng;

// Streams of the seed, one per stage, so a change in one stage leaves the others alone.
enum Stream : uint64_t {
  kPick = 0,
  kSkeleton = 1,
  kRooms = 2,
  kDetails = 3,
  kNoise = 4,
  kSplit = 5,
  kFurnitureGroups = 6
};

// To a multiple of q, as the nearest double to the decimal (files print short numbers).
double Round(double v, double q) {
  const double inv = std::round(1.0 / q);
  return std::round(v * inv) / inv;
}
Vec2 Round(const Vec2& v, double q) { return Vec2(Round(v.x(), q), Round(v.y(), q)); }

std::string Id(const char* prefix, int n) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%s%03d", prefix, n);
  return buf;
}

struct Junction {
  std::string id;
  std::vector<Vec2> mouths;  // building frame
};

std::vector<Junction> FindJunctions(const Skeleton& sk, GenStats* st) {
  std::vector<Junction> out;
  for (size_t n = 0; n < sk.nodes.size(); ++n) {
    const NodeKind kind = sk.Kind(n);
    if (kind == NodeKind::kDeadEnd) ++st->dead_ends;
    if (kind == NodeKind::kDeadEnd || kind == NodeKind::kHallEnd) continue;
    st->l_junctions += kind == NodeKind::kL;
    st->t_junctions += kind == NodeKind::kT;
    st->x_junctions += kind == NodeKind::kX;
    st->other_junctions += kind == NodeKind::kOther;
    Junction j;
    j.id = Id("j", static_cast<int>(out.size()) + 1);
    const std::vector<int> at = sk.EdgesAt(n);
    for (int e : at) {
      std::vector<Shape> others;
      for (int o : at) {
        if (o != e) others.push_back(sk.EdgeBox(o));
      }
      j.mouths.push_back(MouthPoint(sk.nodes[n].p, sk.DirFrom(e, n), sk.edges[e].width_m, others));
    }
    out.push_back(j);
  }
  // Corridors that open into a hall get no label (docs/labels.md); count such halls.
  for (size_t h = 0; h < sk.halls.size(); ++h) {
    int ends = 0;
    for (size_t n = 0; n < sk.nodes.size(); ++n) {
      ends += sk.nodes[n].hall == static_cast<int>(h) && sk.Kind(n) == NodeKind::kHallEnd;
    }
    st->hall_junctions += ends >= 2;
  }
  st->halls = static_cast<int>(sk.halls.size());
  return out;
}

SkeletonParams SkeletonFor(Style style, const Vec2& size) {
  SkeletonParams p;
  p.style = style;
  p.size_m = size;
  switch (style) {
    case Style::kOffice:
      p.min_width_m = 1.4, p.max_width_m = 3.0, p.odd_angle_prob = 0.05, p.x_prob = 0.3;
      p.hall_prob = 0.1, p.growth_steps = 45;
      break;
    case Style::kHall:
      p.min_width_m = 1.6, p.max_width_m = 4.0, p.odd_angle_prob = 0.5, p.x_prob = 0.15;
      p.hall_prob = 0.35, p.growth_steps = 40;
      break;
    case Style::kCampus:
      p.min_width_m = 1.5, p.max_width_m = 3.5, p.odd_angle_prob = 0.35, p.x_prob = 0.25;
      p.hall_prob = 0.2, p.growth_steps = 50;
      break;
  }
  return p;
}

// The cropped copy of g: everything known plus a margin.
common::map::OccupancyGrid Crop(const common::map::OccupancyGrid& g, double margin_m) {
  int x0 = g.width(), y0 = g.height(), x1 = -1, y1 = -1;
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      if (g.at(ix, iy) == common::map::kUnknown) continue;
      x0 = std::min(x0, ix), x1 = std::max(x1, ix), y0 = std::min(y0, iy), y1 = std::max(y1, iy);
    }
  }
  if (x1 < 0) throw common::Error("map generate: the generated building is empty");
  const int m = static_cast<int>(std::ceil(margin_m / g.resolution_m()));
  x0 = std::max(0, x0 - m), y0 = std::max(0, y0 - m);
  x1 = std::min(g.width() - 1, x1 + m), y1 = std::min(g.height() - 1, y1 + m);
  common::map::MapInfo info = g.info();
  info.origin.x() = Round(info.origin.x() + x0 * g.resolution_m(), 1e-6);
  info.origin.y() = Round(info.origin.y() + y0 * g.resolution_m(), 1e-6);
  common::map::OccupancyGrid out(x1 - x0 + 1, y1 - y0 + 1, info);
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) out.at(ix - x0, iy - y0) = g.at(ix, iy);
  }
  return out;
}

void AddSplit(SplitMode mode, const common::map::OccupancyGrid& g, Rng& rng,
              common::map::MapLabels* labels) {
  if (mode == SplitMode::kTrain) labels->whole_map = common::map::Split::kTrain;
  if (mode == SplitMode::kTest) labels->whole_map = common::map::Split::kTest;
  if (mode != SplitMode::kRegions) return;
  // Cut the map across its longer side so that about a third of the labels test.
  const Vec2 lo = g.info().origin.head<2>();
  const Vec2 hi = lo + Vec2(g.width_m(), g.height_m());
  const int axis = g.width_m() >= g.height_m() ? 0 : 1;
  std::vector<double> coords;
  for (const common::map::Feature& f : labels->features) coords.push_back(f.position_m[axis]);
  std::sort(coords.begin(), coords.end());
  const bool train_low = rng.Bernoulli(0.5);
  double cut = 0.5 * (lo[axis] + hi[axis]);
  if (coords.size() >= 4) {
    // Between the two labels with the widest gap while 55..75 % of the labels train, so
    // the cut runs through little (not along a corridor full of labels).
    const size_t n = coords.size();
    size_t best = n / 2;
    double best_gap = -1;
    for (size_t k = static_cast<size_t>(0.55 * n); k <= static_cast<size_t>(0.75 * n); ++k) {
      const size_t i = train_low ? k - 1 : n - 1 - k;  // labels below the cut: i + 1
      if (i + 1 >= n) continue;
      if (coords[i + 1] - coords[i] > best_gap) best_gap = coords[i + 1] - coords[i], best = i;
    }
    cut = 0.5 * (coords[best] + coords[best + 1]);
  }
  cut = Round(cut, 1e-3);
  auto rect = [&](double a0, double a1) {
    std::vector<Vec2> r;
    for (const Vec2& c : {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}) {
      Vec2 p;
      p[axis] = c.x() ? a1 : a0;
      p[1 - axis] = c.y() ? Round(hi[1 - axis], 1e-3) : Round(lo[1 - axis], 1e-3);
      r.push_back(p);
    }
    return r;
  };
  const double l = Round(lo[axis], 1e-3), h = Round(hi[axis], 1e-3);
  labels->regions.push_back({common::map::Split::kTrain, train_low ? rect(l, cut) : rect(cut, h)});
  labels->regions.push_back({common::map::Split::kTest, train_low ? rect(cut, h) : rect(l, cut)});
}

}  // namespace

std::optional<Style> StyleFromString(const std::string& s) {
  for (Style st : {Style::kOffice, Style::kHall, Style::kCampus}) {
    if (s == ToString(st)) return st;
  }
  return std::nullopt;
}

GeneratedMap Generate(const GenOptions& o) {
  if (!(o.size_m.x() >= 12 && o.size_m.y() >= 12 && o.size_m.x() <= 150 && o.size_m.y() <= 150)) {
    throw common::Error("map generate: --size: expected 12..150 m per side");
  }
  if (!(o.resolution_m >= 0.02 && o.resolution_m <= 0.2)) {
    throw common::Error("map generate: resolution: expected 0.02..0.2 m");
  }
  if (!(o.recesses_per_m >= 0 && o.recesses_per_m <= 1)) {
    throw common::Error("map generate: --recesses-per-m: expected 0..1 per metre of wall");
  }
  if (!(o.furniture_groups >= 0 && o.furniture_groups <= 2)) {
    throw common::Error("map generate: --furniture-groups: expected 0..2");
  }
  if (!(o.noise <= 1) || !(o.clutter <= 2)) {
    throw common::Error("map generate: --noise expects 0..1, --clutter 0..2");
  }
  Rng pick = Rng::ForStream(o.seed, kPick);
  GeneratedMap out;
  GenStats& st = out.stats;
  if (o.style == "mixed") {
    const double r = pick.Uniform();
    st.style = r < 0.45 ? Style::kOffice : (r < 0.7 ? Style::kHall : Style::kCampus);
  } else if (auto s = StyleFromString(o.style)) {
    st.style = *s;
  } else {
    throw common::Error("map generate: --style: expected office, hall, campus or mixed, got '" +
                        o.style + "'");
  }
  st.noise = o.noise >= 0 ? o.noise : (pick.Bernoulli(0.2) ? 0.0 : pick.Uniform(0.1, 1.0));
  st.clutter = o.clutter >= 0 ? o.clutter : pick.Uniform(0.2, 1.3);
  if (o.yaw_deg) {
    st.yaw_deg = *o.yaw_deg;
  } else {
    const double r = pick.Uniform();
    st.yaw_deg = r < 0.4 ? 0.0 : (r < 0.55 ? 90.0 : Round(pick.Uniform(0, 360), 0.1));
  }

  Plan plan;
  Rng rs = Rng::ForStream(o.seed, kSkeleton);
  plan.skeleton = GrowSkeleton(SkeletonFor(st.style, o.size_m), rs);
  plan.wall_t_m = Round(pick.Uniform(0.2, 0.3), 0.01);
  plan.exterior_t_m = Round(pick.Uniform(0.15, 0.35), 0.01);
  out.wall_t_m = plan.wall_t_m;

  // Canvas: the rotated building box plus a margin, centred on the map-frame origin.
  const double res = o.resolution_m;
  const double yaw = st.yaw_deg * M_PI / 180.0;
  Rigid2 T{yaw, Vec2(0, 0)};
  T.t = -T.ApplyDir(o.size_m / 2);
  const double ex =
      std::abs(std::cos(yaw)) * o.size_m.x() / 2 + std::abs(std::sin(yaw)) * o.size_m.y() / 2 + 2;
  const double ey =
      std::abs(std::sin(yaw)) * o.size_m.x() / 2 + std::abs(std::cos(yaw)) * o.size_m.y() / 2 + 2;
  const int nx = static_cast<int>(std::ceil(ex / res)), ny = static_cast<int>(std::ceil(ey / res));
  Canvas canvas(2 * nx, 2 * ny, res, Vec2(-nx * res, -ny * res), T);

  RoomParams rp;
  rp.recesses_per_m = o.recesses_per_m;
  if (st.style == Style::kHall) rp.max_depth_m = 8.0, rp.large_room_prob = 0.25;
  Rng rr = Rng::ForStream(o.seed, kRooms);
  PlaceRooms(rp, &plan, &canvas, rr);

  const std::vector<Junction> junctions = FindJunctions(plan.skeleton, &st);
  std::vector<Vec2> keep_clear;
  for (const Junction& j : junctions)
    keep_clear.insert(keep_clear.end(), j.mouths.begin(), j.mouths.end());
  for (const DoorPlan& d : plan.doors) keep_clear.push_back(0.5 * (d.jamb_a + d.jamb_b));

  DrawWalls(plan, plan.exterior_t_m, &canvas);
  Rng rd = Rng::ForStream(o.seed, kDetails);
  DrawPillars(keep_clear, &plan, &canvas, rd);
  DrawClutter(st.clutter, plan, &canvas, rd);
  Rng rf = Rng::ForStream(o.seed, kFurnitureGroups);
  st.furniture_groups = DrawFurnitureGroups(o.furniture_groups, keep_clear, plan, &canvas, rf);
  DrawPanels(plan, &canvas);
  std::vector<Vec2> protect;
  for (const Vec2& p : keep_clear) protect.push_back(T.Apply(p));
  Rng rn = Rng::ForStream(o.seed, kNoise);
  AddImperfections(st.noise, protect, 1.0, &canvas.grid(), rn);
  out.grid = Crop(canvas.grid(), 1.0);

  // Labels, in the map frame, to 0.1 mm.
  common::map::MapLabels& labels = out.labels;
  for (const DoorPlan& d : plan.doors) {
    common::map::Feature f;
    common::map::Doorway w;
    w.jamb_a_m = Round(T.Apply(d.jamb_a), 1e-4);
    w.jamb_b_m = Round(T.Apply(d.jamb_b), 1e-4);
    const Vec2 ab = w.jamb_b_m - w.jamb_a_m;
    const Vec2 rn_w = T.ApplyDir(d.room_normal);
    auto side = [&](const Vec2& v) {
      return Cross(ab, v) > 0 ? common::map::Side::kLeft : common::map::Side::kRight;
    };
    w.hinge = d.hinge_a ? common::map::Jamb::kA : common::map::Jamb::kB;
    w.room = side(rn_w);
    w.swing = side(d.swing_into_room ? rn_w : Vec2(-rn_w));
    w.room_mapped = true;
    w.panel_in_map = d.panel;
    w.panel_angle_deg = Round(d.angle_deg, 0.1);
    f.cls =
        d.Closed() ? common::map::FeatureClass::kClosedRoom : common::map::FeatureClass::kOpenRoom;
    f.position_m = Round(0.5 * (w.jamb_a_m + w.jamb_b_m), 1e-4);
    f.door = w;
    f.id = Id("d", static_cast<int>(labels.features.size()) + 1);
    labels.features.push_back(f);
    if (d.Closed()) {
      ++st.closed_doors;
    } else {
      ++st.open_doors;
      st.open_doors_without_panel += !d.panel;
    }
  }
  int nc = 0;
  for (const Junction& j : junctions) {
    for (const Vec2& m : j.mouths) {
      common::map::Feature f;
      f.cls = common::map::FeatureClass::kCorridor;
      f.position_m = Round(T.Apply(m), 1e-4);
      f.intersection = j.id;
      f.id = Id("c", ++nc);
      labels.features.push_back(f);
    }
  }
  st.corridor_labels = nc;
  st.rooms = static_cast<int>(plan.rooms.size());
  st.alcoves = static_cast<int>(plan.alcoves.size());
  st.recesses = static_cast<int>(plan.recesses.size());
  st.pillars = static_cast<int>(plan.pillars.size());
  Rng rsp = Rng::ForStream(o.seed, kSplit);
  AddSplit(o.split, out.grid, rsp, &labels);
  return out;
}

}  // namespace navfeat::sim::gen
