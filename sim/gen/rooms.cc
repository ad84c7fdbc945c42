#include "sim/gen/rooms.h"

#include <algorithm>
#include <cmath>

namespace navfeat::sim::gen {
namespace {

// One straight stretch of wall face along which rooms may be placed: points
// base + u * tau + n_out * face for tau in [t0, t1].
struct Frontage {
  Vec2 base, u, n_out;
  double face = 0, t0 = 0, t1 = 0;
  int parent = 0;
};

class Placer {
 public:
  Placer(const RoomParams& p, Plan* plan, Canvas* canvas, common::Rng& rng)
      : p_(p), plan_(*plan), canvas_(*canvas), rng_(rng) {}

  void Run(const std::vector<int>& ids) {
    const Skeleton& sk = plan_.skeleton;
    std::vector<Frontage> fronts;
    for (size_t e = 0; e < sk.edges.size(); ++e) {
      const Edge& ed = sk.edges[e];
      const Vec2 a = sk.nodes[ed.a].p, b = sk.nodes[ed.b].p;
      const double len = (b - a).norm();
      const Vec2 u = (b - a) / len;
      const double t0 = EndClearance(e, ed.a), t1 = len - EndClearance(e, ed.b);
      for (double s : {1.0, -1.0}) {
        fronts.push_back({a, u, s * Left(u), ed.width_m / 2, t0, t1, ids[e]});
      }
    }
    for (size_t h = 0; h < sk.halls.size(); ++h) {
      for (const Shape& part : sk.halls[h].parts) {
        const std::vector<Vec2> c = part.Corners();
        for (size_t k = 0; k < c.size(); ++k) {
          const Vec2 a = c[k], b = c[(k + 1) % c.size()];
          const double len = (b - a).norm();
          const Vec2 u = (b - a) / len;
          fronts.push_back({a, u, -Left(u), 0.0, 0.3, len - 0.3, ids[sk.edges.size() + h]});
        }
      }
    }
    for (const Frontage& f : fronts) Sweep(f);
    for (const Frontage& f : fronts) AddRecesses(f);
  }

 private:
  double T() const { return plan_.wall_t_m; }

  // How far from node n along edge e the rooms must start: clear of the junction.
  double EndClearance(size_t e, int n) const {
    const Skeleton& sk = plan_.skeleton;
    const NodeKind kind = sk.Kind(n);
    if (kind == NodeKind::kDeadEnd) return 0.0;
    if (kind == NodeKind::kHallEnd) {
      const Vec2 m = MouthPoint(sk.nodes[n].p, sk.DirFrom(e, n), sk.edges[e].width_m,
                                sk.halls[sk.nodes[n].hall].parts);
      return (m - sk.nodes[n].p).norm() + 0.3;
    }
    double w = 0;
    for (int o : sk.EdgesAt(n)) {
      if (o != static_cast<int>(e)) w = std::max(w, sk.edges[o].width_m);
    }
    return w / 2 + T() + 0.3;
  }

  Shape RoomBox(const Frontage& f, double tau, double rw, double rd) const {
    const Vec2 c = f.base + f.u * (tau + rw / 2) + f.n_out * (f.face + T() + rd / 2);
    return Shape::Box(c, std::atan2(f.u.y(), f.u.x()), rw / 2, rd / 2);
  }

  double RoomWidth() {
    if (rng_.Bernoulli(p_.large_room_prob)) return rng_.Uniform(7, 12);
    return rng_.Bernoulli(0.7) ? rng_.Uniform(2.5, 4.0) : rng_.Uniform(4.0, 7);
  }

  void SampleDoorState(DoorPlan* d, bool corridor_side_ok) {
    const double r = rng_.Uniform();
    d->hinge_a = rng_.Bernoulli(0.5);
    d->swing_into_room = !(corridor_side_ok && rng_.Bernoulli(0.2));
    if (r < p_.closed_prob) {
      d->panel = true;
      d->angle_deg = 0.0;
    } else if (r < p_.closed_prob + p_.open_panel_prob) {
      d->panel = true;
      const double lo = d->swing_into_room ? 30 : 60;
      d->angle_deg = rng_.Bernoulli(0.3) ? rng_.Uniform(80, 100) : rng_.Uniform(lo, 175);
    } else {
      d->panel = false;
      d->angle_deg = 0.0;
    }
  }

  // A doorway through the wall of thickness T() whose centreline runs from ca to cb
  // (the jambs), the room behind on the room_normal side. False if it does not fit.
  bool AddDoor(const Vec2& ca, const Vec2& cb, const Vec2& room_normal, int room,
               bool corridor_side_ok) {
    const Vec2 mid = 0.5 * (ca + cb);
    const Vec2 u = (cb - ca).normalized();
    const double dw = (cb - ca).norm();
    // Both sides of the wall must be open space right along the opening.
    int other = 0;
    for (double k : {-0.4, 0.0, 0.4}) {
      int ix, iy;
      const Vec2 q = mid + u * (k * dw) - room_normal * (T() / 2 + 0.15);
      const Vec2 r = mid + u * (k * dw) + room_normal * (T() / 2 + 0.15);
      if (!canvas_.CellOfBuilding(q, &ix, &iy)) return false;
      const int o = canvas_.owner(ix, iy);
      if (o == 0 || o == room) return false;
      const SpaceKind kind = plan_.KindOf(o);
      if (kind != SpaceKind::kCorridor && kind != SpaceKind::kHall && kind != SpaceKind::kRoom) {
        return false;
      }
      if (other != 0 && o != other) return false;
      other = o;
      if (!canvas_.CellOfBuilding(r, &ix, &iy) || canvas_.owner(ix, iy) != room) return false;
    }
    const double yaw = std::atan2(u.y(), u.x());
    const Shape box = Shape::Box(mid, yaw, dw / 2, T() / 2 + 0.04);
    if (!canvas_.IsClear(box, 0.0, {room, other})) return false;
    // Keep doors of one room well apart (the opening of one is not the jamb of another).
    for (const DoorPlan& d : plan_.doors) {
      if ((0.5 * (d.jamb_a + d.jamb_b) - mid).norm() < 2.0) return false;
    }
    canvas_.Claim(box, plan_.NewId(SpaceKind::kDoorway));
    plan_.doorways.push_back(box);
    DoorPlan d;
    d.jamb_a = ca;
    d.jamb_b = cb;
    d.room_normal = room_normal;
    d.wall_t_m = T();
    d.room = room;
    SampleDoorState(&d, corridor_side_ok);
    plan_.doors.push_back(d);
    return true;
  }

  double DoorWidth() {
    return rng_.Bernoulli(0.5) ? rng_.Uniform(0.85, 0.95) : rng_.Uniform(0.8, 1.2);
  }

  // Doors on the frontage side of a room spanning [tau, tau + rw].
  void AddFrontDoors(const Frontage& f, double tau, double rw, int room) {
    const int n_doors = (rw >= 5.0 && rng_.Bernoulli(0.6)) ? 2 : 1;
    const bool corridor_side_ok = plan_.KindOf(f.parent) == SpaceKind::kHall || f.face >= 0.9;
    for (int k = 0; k < n_doors; ++k) {
      for (int attempt = 0; attempt < 4; ++attempt) {
        const double dw = DoorWidth();
        const double lo = tau + 0.5, hi = tau + rw - 0.5 - dw;
        if (hi < lo) return;
        // Doors sit near a room corner more often than in the middle.
        const double pos =
            rng_.Bernoulli(0.6) ? (rng_.Bernoulli(0.5) ? lo : hi) : rng_.Uniform(lo, hi);
        const Vec2 ca = f.base + f.u * pos + f.n_out * (f.face + T() / 2);
        if (AddDoor(ca, ca + f.u * dw, f.n_out, room, corridor_side_ok)) break;
      }
    }
  }

  void TryAlcove(const Frontage& f, double tau) {
    const double aw = rng_.Uniform(0.8, 2.2), ad = rng_.Uniform(0.3, 1.2);
    if (tau + aw > f.t1) return;
    const Vec2 c = f.base + f.u * (tau + aw / 2) + f.n_out * (f.face + ad / 2 - 0.03);
    const Shape box = Shape::Box(c, std::atan2(f.u.y(), f.u.x()), aw / 2, ad / 2 + 0.03);
    if (!canvas_.IsClear(box, T(), {f.parent})) return;
    canvas_.Claim(box, plan_.NewId(SpaceKind::kAlcove));
    plan_.alcoves.push_back(box);
  }

  void Sweep(const Frontage& f) {
    double tau = f.t0 + rng_.Uniform(0, 0.6);
    int prev_room = 0;
    double prev_depth = 0;
    while (tau < f.t1 - 2.0) {
      if (rng_.Bernoulli(p_.gap_prob)) {
        tau += rng_.Uniform(0.8, 3.0);
        prev_room = 0;
        continue;
      }
      const double rw = std::min(RoomWidth(), f.t1 - tau);
      double rd = rng_.Uniform(p_.min_depth_m, p_.max_depth_m) * (rw > 7 ? 1.3 : 1.0);
      bool placed = false;
      Shape box;
      for (int attempt = 0; attempt < 4 && rw >= 2.0 && rd >= 2.2; ++attempt, rd *= 0.72) {
        box = RoomBox(f, tau, rw, rd);
        if (canvas_.IsClear(box, T())) {
          placed = true;
          break;
        }
      }
      if (!placed) {
        if (rng_.Bernoulli(p_.alcove_prob)) TryAlcove(f, tau);
        tau += 1.0;
        prev_room = 0;
        continue;
      }
      const int id = plan_.NewId(SpaceKind::kRoom);
      canvas_.Claim(box, id);
      plan_.rooms.push_back({id, box, {}});
      const size_t doors_before = plan_.doors.size();
      AddFrontDoors(f, tau, rw, id);
      // A door through the shared wall into the previous room.
      if (prev_room != 0 && rng_.Bernoulli(p_.connect_prob)) {
        const double dw = DoorWidth();
        const double hi = std::min(rd, prev_depth) - 0.6 - dw;
        if (hi > 0.6) {
          const Vec2 ca =
              f.base + f.u * (tau - T() / 2) + f.n_out * (f.face + T() + rng_.Uniform(0.6, hi));
          AddDoor(ca, ca + f.n_out * dw, f.u, id, false);
        }
      }
      if (plan_.doors.size() == doors_before) {
        // A room nobody can enter is no room: give it back as unknown solid block.
        canvas_.Paint(box, common::map::kUnknown);
        canvas_.ForEachCell(box, 0.0, [&](int ix, int iy, double sd) {
          if (sd < 0 && canvas_.owner(ix, iy) == id) canvas_.owner(ix, iy) = 0;
        });
        plan_.rooms.pop_back();
        tau += 1.0;
        prev_room = 0;
        continue;
      }
      for (size_t k = doors_before; k < plan_.doors.size(); ++k) {
        plan_.rooms.back().doors.push_back(static_cast<int>(k));
      }
      prev_room = id;
      prev_depth = rd;
      tau += rw + T();
    }
  }

  // Shallow recesses into the wall face: deeper where nothing lies behind the wall.
  void AddRecesses(const Frontage& f) {
    const int n = static_cast<int>(std::floor((f.t1 - f.t0) * p_.recesses_per_m + rng_.Uniform()));
    for (int k = 0; k < n; ++k) {
      const double rw = rng_.Uniform(0.6, 1.4);
      if (f.t1 - f.t0 < rw + 0.6) return;
      const double tau = rng_.Uniform(f.t0 + 0.3, f.t1 - 0.3 - rw);
      for (double depth :
           {rng_.Uniform(0.15, 0.4), rng_.Uniform(0.05, std::max(0.06, T() - 0.12))}) {
        const Vec2 c = f.base + f.u * (tau + rw / 2) + f.n_out * (f.face + depth / 2 - 0.03);
        const Shape box = Shape::Box(c, std::atan2(f.u.y(), f.u.x()), rw / 2, depth / 2 + 0.03);
        if (!canvas_.IsClear(box, 0.12, {f.parent})) continue;
        bool near_door = false;
        for (const DoorPlan& d : plan_.doors) {
          if ((0.5 * (d.jamb_a + d.jamb_b) - c).norm() < 1.5) near_door = true;
        }
        if (near_door) break;
        canvas_.Claim(box, plan_.NewId(SpaceKind::kRecess));
        plan_.recesses.push_back(box);
        break;
      }
    }
  }

  const RoomParams& p_;
  Plan& plan_;
  Canvas& canvas_;
  common::Rng& rng_;
};

}  // namespace

void DoorPlan::PanelSegment(Vec2* hinge, Vec2* end) const {
  const Vec2 n_swing = swing_into_room ? room_normal : Vec2(-room_normal);
  const Vec2 h = hinge_a ? jamb_a : jamb_b;
  const Vec2 o = hinge_a ? jamb_b : jamb_a;
  const double dw = (o - h).norm();
  const Vec2 d0 = (o - h) / dw;
  const double a = angle_deg * M_PI / 180.0;
  *hinge = h + n_swing * (wall_t_m / 2 - 0.01);
  *end = *hinge + (std::cos(a) * d0 + std::sin(a) * n_swing) * (dw - 0.02);
}

std::vector<int> ClaimSkeleton(Plan* plan, Canvas* canvas) {
  std::vector<int> ids;
  const Skeleton& sk = plan->skeleton;
  for (size_t e = 0; e < sk.edges.size(); ++e) {
    ids.push_back(plan->NewId(SpaceKind::kCorridor));
    canvas->Claim(sk.EdgeBox(e), ids.back());
  }
  for (const Hall& h : sk.halls) {
    ids.push_back(plan->NewId(SpaceKind::kHall));
    for (const Shape& part : h.parts) canvas->Claim(part, ids.back());
  }
  return ids;
}

void PlaceRooms(const RoomParams& params, Plan* plan, Canvas* canvas, common::Rng& rng) {
  const std::vector<int> ids = ClaimSkeleton(plan, canvas);
  Placer(params, plan, canvas, rng).Run(ids);
}

}  // namespace navfeat::sim::gen
