#include "sim/gen/skeleton.h"

#include <algorithm>
#include <cmath>

namespace navfeat::sim::gen {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kClearance_m = 3.5;  // between corridors / halls that do not meet
constexpr double kMargin_m = 1.5;     // between the network and the canvas edge
constexpr double kMinEdge_m = 5.0;    // shortest edge, and spacing of junctions along one

Vec2 Rotate(const Vec2& v, double a) {
  return Vec2(std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y());
}

// Points on the boundary of a box or polygon, about step_m apart (corners included).
std::vector<Vec2> BoundarySamples(const Shape& s, double step_m) {
  const std::vector<Vec2> c = s.Corners();
  std::vector<Vec2> out;
  for (size_t i = 0; i < c.size(); ++i) {
    const Vec2& a = c[i];
    const Vec2& b = c[(i + 1) % c.size()];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_m)));
    for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return out;
}

// Approximate distance between two convex shapes (exact to within the sampling step).
double ShapeDistance(const Shape& a, const Shape& b) {
  double d = 1e300;
  for (const Vec2& p : BoundarySamples(a, 0.25)) d = std::min(d, b.SignedDistance(p));
  for (const Vec2& p : BoundarySamples(b, 0.25)) d = std::min(d, a.SignedDistance(p));
  return d;
}

class Grower {
 public:
  Grower(const SkeletonParams& p, common::Rng& rng) : p_(p), rng_(rng) {}

  Skeleton Run() {
    switch (p_.style) {
      case Style::kOffice:
        if (rng_.Bernoulli(0.35)) {
          StartRing();
        } else {
          StartSpine(0.0);
        }
        break;
      case Style::kCampus:
        StartSpine(rng_.Uniform(-35, 35) * kDeg);
        break;
      case Style::kHall:
        StartHub();
        break;
    }
    for (int step = 0; step < p_.growth_steps; ++step) {
      const double r = rng_.Uniform();
      if (r < 0.55) {
        TryBranch();
      } else if (r < 0.85 || s_.halls.empty()) {
        TryExtendDeadEnd();
      } else {
        TryCorridorFromHall(static_cast<int>(rng_.UniformInt(s_.halls.size())));
      }
    }
    return s_;
  }

 private:
  double Width(double max_w) {
    return rng_.Uniform(p_.min_width_m, std::max(p_.min_width_m, max_w));
  }
  // A right angle, or with odd_angle_prob an angle 25..50 degrees off it.
  double BranchAngle() {
    if (!rng_.Bernoulli(p_.odd_angle_prob)) return 90 * kDeg;
    return (90 + (rng_.Bernoulli(0.5) ? 1 : -1) * rng_.Uniform(25, 50)) * kDeg;
  }
  int AddNode(const Vec2& p, int hall = -1) {
    s_.nodes.push_back({p, hall});
    return static_cast<int>(s_.nodes.size()) - 1;
  }
  void AddEdge(int a, int b, double w) { s_.edges.push_back({a, b, w}); }

  bool InCanvas(const Shape& s) const {
    Vec2 lo, hi;
    s.Bounds(&lo, &hi);
    return lo.x() >= kMargin_m && lo.y() >= kMargin_m && hi.x() <= p_.size_m.x() - kMargin_m &&
           hi.y() <= p_.size_m.y() - kMargin_m;
  }
  // The candidate shapes fit: on the canvas and clear of every edge / hall not skipped.
  bool Fits(const std::vector<Shape>& cand, const std::vector<int>& skip_edges,
            const std::vector<int>& skip_halls) const {
    for (const Shape& c : cand) {
      if (!InCanvas(c)) return false;
      for (size_t e = 0; e < s_.edges.size(); ++e) {
        if (std::find(skip_edges.begin(), skip_edges.end(), e) != skip_edges.end()) continue;
        if (ShapeDistance(c, s_.EdgeBox(e)) < kClearance_m) return false;
      }
      for (size_t h = 0; h < s_.halls.size(); ++h) {
        if (std::find(skip_halls.begin(), skip_halls.end(), h) != skip_halls.end()) continue;
        for (const Shape& part : s_.halls[h].parts) {
          if (ShapeDistance(c, part) < kClearance_m) return false;
        }
      }
    }
    return true;
  }

  void StartSpine(double yaw) {
    const Vec2 mid(p_.size_m.x() * rng_.Uniform(0.4, 0.6), p_.size_m.y() * rng_.Uniform(0.3, 0.7));
    const Vec2 u = Dir(yaw);
    // Clip the spine to the canvas, then shorten each end by a random amount.
    double half = 1e9;
    for (int k = 0; k < 2; ++k) {
      if (std::abs(u[k]) > 1e-9) {
        // Keep the corners of a tilted spine on the canvas too.
        const double keep = kMargin_m + 2 + p_.max_width_m;
        const double lim = (u[k] > 0 ? p_.size_m[k] - keep - mid[k] : mid[k] - keep);
        half = std::min(half, std::abs(lim / u[k]));
      }
    }
    const double h0 = half * rng_.Uniform(0.6, 1.0), h1 = half * rng_.Uniform(0.6, 1.0);
    AddNode(mid - u * h0);
    AddNode(mid + u * h1);
    AddEdge(0, 1, Width(p_.max_width_m));
  }

  void StartRing() {
    const Vec2 sz = p_.size_m;
    const double x0 = rng_.Uniform(3, 0.2 * sz.x()), x1 = sz.x() - rng_.Uniform(3, 0.2 * sz.x());
    const double y0 = rng_.Uniform(3, 0.25 * sz.y()), y1 = sz.y() - rng_.Uniform(3, 0.25 * sz.y());
    AddNode({x0, y0});
    AddNode({x1, y0});
    AddNode({x1, y1});
    AddNode({x0, y1});
    const double w = Width(std::min(p_.max_width_m, 2.6));
    for (int i = 0; i < 4; ++i) AddEdge(i, (i + 1) % 4, w);
  }

  Hall MakeHall(const Vec2& c, double yaw, double hx, double hy) {
    Hall h;
    const Vec2 u = Dir(yaw), n = Left(u);
    const double r = rng_.Uniform();
    if (r < 0.3) {
      h.parts.push_back(Shape::Box(c, yaw, hx, hy));
    } else if (r < 0.65) {
      // Cut corners (an irregular octagon-ish hall).
      std::vector<Vec2> v;
      const Vec2 corner[4] = {c - hx * u - hy * n, c + hx * u - hy * n, c + hx * u + hy * n,
                              c - hx * u + hy * n};
      for (int i = 0; i < 4; ++i) {
        const double cut = rng_.Bernoulli(0.6) ? rng_.Uniform(1.0, std::max(1.1, hy - 2.2)) : 0.0;
        const Vec2 prev = corner[(i + 3) % 4], next = corner[(i + 1) % 4];
        if (cut <= 0) {
          v.push_back(corner[i]);
        } else {
          v.push_back(corner[i] + (prev - corner[i]).normalized() * cut);
          v.push_back(corner[i] + (next - corner[i]).normalized() * cut);
        }
      }
      h.parts.push_back(Shape::Polygon(v));
    } else {
      // A main box with a wing box overlapping one of its long sides (L / T shaped hall).
      h.parts.push_back(Shape::Box(c, yaw, hx, hy));
      const double wx = rng_.Uniform(0.35, 0.7) * hx, wy = rng_.Uniform(1.5, 3.5);
      const double along = rng_.Uniform(-1, 1) * (hx - wx);
      const double side = rng_.Bernoulli(0.5) ? 1 : -1;
      h.parts.push_back(Shape::Box(c + along * u + side * (hy + wy - 0.5) * n, yaw, wx, wy));
    }
    return h;
  }

  void StartHub() {
    const double hx = rng_.Uniform(5, 9), hy = rng_.Uniform(4, 7);
    const Vec2 c(p_.size_m.x() * rng_.Uniform(0.35, 0.65),
                 p_.size_m.y() * rng_.Uniform(0.35, 0.65));
    s_.halls.push_back(
        MakeHall(c, rng_.Uniform(0, 180) * kDeg * (rng_.Bernoulli(0.5) ? 0 : 1), hx, hy));
    const int n = static_cast<int>(rng_.UniformInt(3, 5));
    for (int k = 0; k < 3 * n; ++k) TryCorridorFromHall(0);
  }

  // A corridor leaving hall h through one of its parts' sides.
  void TryCorridorFromHall(int h) {
    const Hall& hall = s_.halls[h];
    const Shape& part = hall.parts[rng_.UniformInt(hall.parts.size())];
    const std::vector<Vec2> c = part.Corners();
    const size_t k = rng_.UniformInt(c.size());
    const Vec2 a = c[k], b = c[(k + 1) % c.size()];
    const double len = (b - a).norm();
    const double w = Width(p_.max_width_m);
    if (len < w + 2.0) return;
    const Vec2 u = (b - a) / len;
    const Vec2 out = -Left(u);  // corners run counter-clockwise: the outside is on the right
    const Vec2 mid = a + u * rng_.Uniform(w / 2 + 1.0, len - w / 2 - 1.0);
    const Vec2 d =
        Rotate(out, (rng_.Bernoulli(p_.odd_angle_prob) ? rng_.Uniform(-35, 35) : 0) * kDeg);
    for (const Shape& other : hall.parts) {  // the exit side must face outside the union
      if (&other != &part && other.SignedDistance(mid + out * 0.3) < 0) return;
    }
    const Vec2 start = mid - d * 0.6;
    for (double length = rng_.Uniform(6, 20); length >= kMinEdge_m; length *= 0.7) {
      const Vec2 end = mid + d * length;
      if (!Fits({Shape::BoxAlong(mid + d * 0.5, end, w / 2)}, {}, {h})) continue;
      const int n0 = AddNode(start, h);
      AddEdge(n0, AddNode(end), w);
      return;
    }
  }

  void TryBranch() {
    // Pick an edge weighted by length.
    double total = 0;
    for (const Edge& e : s_.edges) total += (s_.nodes[e.b].p - s_.nodes[e.a].p).norm();
    double pick = rng_.Uniform(0, total);
    size_t ei = 0;
    for (; ei + 1 < s_.edges.size(); ++ei) {
      pick -= (s_.nodes[s_.edges[ei].b].p - s_.nodes[s_.edges[ei].a].p).norm();
      if (pick <= 0) break;
    }
    const Edge e = s_.edges[ei];
    const Vec2 pa = s_.nodes[e.a].p, pb = s_.nodes[e.b].p;
    const double len = (pb - pa).norm();
    if (len < 2 * kMinEdge_m + 1) return;
    const Vec2 u = (pb - pa) / len;
    const Vec2 m = pa + u * rng_.Uniform(kMinEdge_m, len - kMinEdge_m);
    const double wb = Width(e.width_m);
    const double phi = BranchAngle();
    const double side = rng_.Bernoulli(0.5) ? 1 : -1;
    const Vec2 d = Rotate(u, side * phi);
    const bool cross = rng_.Bernoulli(p_.x_prob);
    for (double length = rng_.Uniform(6, 24); length >= kMinEdge_m; length *= 0.7) {
      std::vector<Shape> cand = {
          Shape::BoxAlong(m + d * (e.width_m / 2 + 0.5), m + d * length, wb / 2)};
      const double length2 = length * rng_.Uniform(0.6, 1.0);
      if (cross)
        cand.push_back(Shape::BoxAlong(m - d * (e.width_m / 2 + 0.5), m - d * length2, wb / 2));
      if (!Fits(cand, {static_cast<int>(ei)}, {})) continue;
      const int nm = AddNode(m);
      s_.edges[ei].b = nm;
      AddEdge(nm, e.b, e.width_m);
      AddEdge(nm, AddNode(m + d * length), wb);
      if (cross) AddEdge(nm, AddNode(m - d * length2), wb);
      return;
    }
  }

  void TryExtendDeadEnd() {
    std::vector<int> ends;
    for (size_t n = 0; n < s_.nodes.size(); ++n) {
      if (s_.Kind(n) == NodeKind::kDeadEnd) ends.push_back(static_cast<int>(n));
    }
    if (ends.empty()) return;
    const int n = ends[rng_.UniformInt(ends.size())];
    const int ei = s_.EdgesAt(n)[0];
    const Vec2 p = s_.nodes[n].p;
    const Vec2 din = -s_.DirFrom(ei, n);  // pointing on, past the end
    const double we = s_.edges[ei].width_m;
    const double r = rng_.Uniform();
    if (r < p_.hall_prob) {
      const double yaw = std::atan2(din.y(), din.x());
      const double hx = rng_.Uniform(4, 8), hy = rng_.Uniform(std::max(3.5, we / 2 + 2.5), 7);
      Hall hall = MakeHall(p + din * (hx - 0.6), yaw, hx, hy);
      if (!Fits(hall.parts, {ei}, {})) return;
      s_.halls.push_back(hall);
      s_.nodes[n].hall = static_cast<int>(s_.halls.size()) - 1;
      return;
    }
    const bool tee = r > 0.65;
    const double phi = tee ? 90 * kDeg : BranchAngle();
    const double side = rng_.Bernoulli(0.5) ? 1 : -1;
    const double w = Width(tee ? std::max(we, p_.min_width_m) : p_.max_width_m);
    for (double length = rng_.Uniform(6, 20); length >= kMinEdge_m; length *= 0.7) {
      const Vec2 d1 = Rotate(din, side * phi);
      std::vector<Shape> cand = {Shape::BoxAlong(p + d1 * (we / 2 + 0.5), p + d1 * length, w / 2)};
      const double length2 = length * rng_.Uniform(0.6, 1.0);
      if (tee) cand.push_back(Shape::BoxAlong(p - d1 * (we / 2 + 0.5), p - d1 * length2, w / 2));
      if (!Fits(cand, {ei}, {})) continue;
      AddEdge(n, AddNode(p + d1 * length), w);
      if (tee) AddEdge(n, AddNode(p - d1 * length2), w);
      return;
    }
  }

  const SkeletonParams& p_;
  common::Rng& rng_;
  Skeleton s_;
};

}  // namespace

const char* ToString(Style s) {
  switch (s) {
    case Style::kOffice:
      return "office";
    case Style::kHall:
      return "hall";
    case Style::kCampus:
      return "campus";
  }
  return "?";
}

std::vector<int> Skeleton::EdgesAt(int node) const {
  std::vector<int> out;
  for (size_t e = 0; e < edges.size(); ++e) {
    if (edges[e].a == node || edges[e].b == node) out.push_back(static_cast<int>(e));
  }
  return out;
}

Vec2 Skeleton::DirFrom(int e, int node) const {
  const Edge& ed = edges[e];
  const Vec2 d = nodes[ed.b].p - nodes[ed.a].p;
  return (ed.a == node ? d : Vec2(-d)).normalized();
}

NodeKind Skeleton::Kind(int node) const {
  const size_t deg = EdgesAt(node).size();
  if (deg == 1) return nodes[node].hall >= 0 ? NodeKind::kHallEnd : NodeKind::kDeadEnd;
  if (deg == 2) return NodeKind::kL;
  if (deg == 3) return NodeKind::kT;
  if (deg == 4) return NodeKind::kX;
  return NodeKind::kOther;
}

Shape Skeleton::EdgeBox(int e) const {
  const Edge& ed = edges[e];
  double ext[2] = {0, 0};
  const int ends[2] = {ed.a, ed.b};
  for (int k = 0; k < 2; ++k) {
    if (Kind(ends[k]) != NodeKind::kL) continue;
    for (int o : EdgesAt(ends[k])) {
      if (o != e) ext[k] = edges[o].width_m / 2;
    }
  }
  return Shape::BoxAlong(nodes[ed.a].p, nodes[ed.b].p, ed.width_m / 2, ext[0], ext[1]);
}

std::vector<Shape> Skeleton::AllShapes() const {
  std::vector<Shape> out;
  for (size_t e = 0; e < edges.size(); ++e) out.push_back(EdgeBox(e));
  for (const Hall& h : halls) out.insert(out.end(), h.parts.begin(), h.parts.end());
  return out;
}

Vec2 MouthPoint(const Vec2& node, const Vec2& dir, double width_m,
                const std::vector<Shape>& others) {
  const Vec2 n = Left(dir);
  auto inside = [&](double tau, double side) {
    const Vec2 q = node + dir * tau + n * (side * width_m / 2);
    for (const Shape& s : others) {
      if (s.SignedDistance(q) < -1e-9) return true;
    }
    return false;
  };
  // docs/labels.md: the mouth joins the two corners where the branch's walls stop; if one
  // wall runs on (it is not inside the junction at all), the mouth is the perpendicular
  // from the other corner. The label is where the centreline crosses the mouth.
  double tau[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? -1.0 : 1.0;
    if (!inside(0, side)) continue;
    // March out of the connected inside run, then bisect its end.
    double lo = 0, hi = 0;
    constexpr double kStep = 0.01;
    while (hi < 50 && inside(hi, side)) {
      lo = hi;
      hi += kStep;
    }
    for (int it = 0; it < 50; ++it) {
      const double mid = 0.5 * (lo + hi);
      (inside(mid, side) ? lo : hi) = mid;
    }
    tau[k] = hi;
  }
  const double t = (tau[0] > 0 && tau[1] > 0) ? 0.5 * (tau[0] + tau[1]) : std::max(tau[0], tau[1]);
  return node + dir * t;
}

Skeleton GrowSkeleton(const SkeletonParams& params, common::Rng& rng) {
  return Grower(params, rng).Run();
}

}  // namespace navfeat::sim::gen
