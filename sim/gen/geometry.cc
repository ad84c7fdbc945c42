#include "sim/gen/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace navfeat::sim::gen {

double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

Shape Shape::Box(const Vec2& c, double yaw_rad, double hx, double hy) {
  Shape s;
  s.kind_ = Kind::kBox;
  s.c_ = c;
  s.u_ = Dir(yaw_rad);
  s.hx_ = hx;
  s.hy_ = hy;
  return s;
}

Shape Shape::BoxAlong(const Vec2& a, const Vec2& b, double half_width, double ext_a, double ext_b) {
  const Vec2 d = b - a;
  const double len = d.norm();
  const Vec2 u = len > 0 ? Vec2(d / len) : Vec2(1, 0);
  Shape s;
  s.kind_ = Kind::kBox;
  s.u_ = u;
  s.c_ = a + u * (0.5 * (len + ext_b - ext_a));
  s.hx_ = 0.5 * (len + ext_a + ext_b);
  s.hy_ = half_width;
  return s;
}

Shape Shape::Polygon(std::vector<Vec2> vertices) {
  double area2 = 0;
  for (size_t i = 0; i < vertices.size(); ++i) {
    area2 += Cross(vertices[i], vertices[(i + 1) % vertices.size()]);
  }
  if (area2 < 0) std::reverse(vertices.begin(), vertices.end());
  Shape s;
  s.kind_ = Kind::kPolygon;
  s.poly_ = std::move(vertices);
  return s;
}

Shape Shape::Disc(const Vec2& c, double radius) {
  Shape s;
  s.kind_ = Kind::kDisc;
  s.c_ = c;
  s.hx_ = radius;
  return s;
}

Shape Shape::Segment(const Vec2& a, const Vec2& b, double half_thickness) {
  Shape s;
  s.kind_ = Kind::kSegment;
  s.a_ = a;
  s.b_ = b;
  s.hx_ = half_thickness;
  return s;
}

double Shape::SignedDistance(const Vec2& p) const {
  switch (kind_) {
    case Kind::kBox: {
      const Vec2 d = p - c_;
      const double qx = std::abs(d.dot(u_)) - hx_;
      const double qy = std::abs(Cross(u_, d)) - hy_;
      const double outside = Vec2(std::max(qx, 0.0), std::max(qy, 0.0)).norm();
      return outside + std::min(std::max(qx, qy), 0.0);
    }
    case Kind::kDisc:
      return (p - c_).norm() - hx_;
    case Kind::kSegment:
      return SegmentDistance(p, a_, b_) - hx_;
    case Kind::kPolygon: {
      double dist = std::numeric_limits<double>::infinity();
      bool inside = true;
      for (size_t i = 0; i < poly_.size(); ++i) {
        const Vec2& a = poly_[i];
        const Vec2& b = poly_[(i + 1) % poly_.size()];
        dist = std::min(dist, SegmentDistance(p, a, b));
        if (Cross(b - a, p - a) <= 0) inside = false;
      }
      return inside ? -dist : dist;
    }
  }
  return 0;
}

std::vector<Vec2> Shape::Corners() const {
  if (kind_ == Kind::kPolygon) return poly_;
  const Vec2 n = Left(u_);
  return {c_ - hx_ * u_ - hy_ * n, c_ + hx_ * u_ - hy_ * n, c_ + hx_ * u_ + hy_ * n,
          c_ - hx_ * u_ + hy_ * n};
}

void Shape::Bounds(Vec2* lo, Vec2* hi) const {
  switch (kind_) {
    case Kind::kDisc:
      *lo = c_ - Vec2(hx_, hx_);
      *hi = c_ + Vec2(hx_, hx_);
      return;
    case Kind::kSegment:
      *lo = a_.cwiseMin(b_) - Vec2(hx_, hx_);
      *hi = a_.cwiseMax(b_) + Vec2(hx_, hx_);
      return;
    default: {
      const std::vector<Vec2> corners = Corners();
      *lo = corners[0];
      *hi = corners[0];
      for (const Vec2& v : corners) {
        *lo = lo->cwiseMin(v);
        *hi = hi->cwiseMax(v);
      }
    }
  }
}

Vec2 Rigid2::Apply(const Vec2& p) const { return ApplyDir(p) + t; }

Vec2 Rigid2::ApplyDir(const Vec2& v) const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

Vec2 Rigid2::Inverse(const Vec2& p) const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const Vec2 d = p - t;
  return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
}

}  // namespace navfeat::sim::gen
