// Planar shapes of the building generator: oriented boxes, convex polygons, discs and
// thick segments, each with an exact signed distance (negative inside), plus the rigid
// transform that places the building frame in the map frame.
//
// Coordinates: metres. Shapes live in the BUILDING frame (x right, y up, the frame the
// layout is drawn in); Rigid2 maps building-frame points to the map (world) frame of
// common/map/grid.h. Angles in radians, counter-clockwise from +x.
#ifndef NAVFEAT_SIM_GEN_GEOMETRY_H_
#define NAVFEAT_SIM_GEN_GEOMETRY_H_

#include <Eigen/Core>
#include <vector>

namespace navfeat::sim::gen {

using Vec2 = Eigen::Vector2d;

// The unit vector at angle yaw_rad and its left normal.
inline Vec2 Dir(double yaw_rad) { return Vec2(std::cos(yaw_rad), std::sin(yaw_rad)); }
inline Vec2 Left(const Vec2& v) { return Vec2(-v.y(), v.x()); }
inline double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Distance from p to the segment [a, b].
double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);

class Shape {
 public:
  enum class Kind { kBox, kPolygon, kDisc, kSegment };

  // Box centred at c, long axis at yaw_rad, half extents hx (along the axis), hy.
  static Shape Box(const Vec2& c, double yaw_rad, double hx, double hy);
  // Box covering the segment a -> b widened by half_width on each side, extended by
  // ext_a beyond a and ext_b beyond b.
  static Shape BoxAlong(const Vec2& a, const Vec2& b, double half_width, double ext_a = 0.0,
                        double ext_b = 0.0);
  // Convex polygon, vertices in either orientation.
  static Shape Polygon(std::vector<Vec2> vertices);
  static Shape Disc(const Vec2& c, double radius);
  // The points within half_thickness of segment [a, b].
  static Shape Segment(const Vec2& a, const Vec2& b, double half_thickness);

  Kind kind() const { return kind_; }
  // Exact Euclidean signed distance (boxes, discs, segments, polygons): < 0 inside.
  double SignedDistance(const Vec2& p) const;
  bool Contains(const Vec2& p) const { return SignedDistance(p) < 0.0; }
  // Axis-aligned bounds in the building frame.
  void Bounds(Vec2* lo, Vec2* hi) const;

  // Box accessors (kBox only).
  const Vec2& center() const { return c_; }
  const Vec2& axis() const { return u_; }
  double hx() const { return hx_; }
  double hy() const { return hy_; }
  // Box -> its four corners (counter-clockwise); polygon -> its vertices.
  std::vector<Vec2> Corners() const;

 private:
  Kind kind_ = Kind::kBox;
  Vec2 c_{0, 0}, u_{1, 0};
  double hx_ = 0, hy_ = 0;  // box half extents; disc radius in hx_; segment half thickness
  Vec2 a_{0, 0}, b_{0, 0};  // segment
  std::vector<Vec2> poly_;  // counter-clockwise
};

// world = R(yaw) * building + t.
struct Rigid2 {
  double yaw_rad = 0.0;
  Vec2 t{0, 0};
  Vec2 Apply(const Vec2& p) const;
  Vec2 Inverse(const Vec2& p) const;
  Vec2 ApplyDir(const Vec2& v) const;
};

}  // namespace navfeat::sim::gen

#endif  // NAVFEAT_SIM_GEN_GEOMETRY_H_
