#include "sim/gen/geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace navfeat::sim::gen {
namespace {

TEST(ShapeTest, BoxSignedDistance) {
  const Shape b = Shape::Box(Vec2(1, 1), 0.0, 2.0, 1.0);  // [-1, 3] x [0, 2]
  EXPECT_DOUBLE_EQ(b.SignedDistance(Vec2(1, 1)), -1.0);
  EXPECT_DOUBLE_EQ(b.SignedDistance(Vec2(4, 1)), 1.0);
  EXPECT_DOUBLE_EQ(b.SignedDistance(Vec2(6, 6)), 5.0);  // corner (3, 2): (3, 4) away
  EXPECT_DOUBLE_EQ(b.SignedDistance(Vec2(2.5, 1)), -0.5);
  EXPECT_FALSE(b.Contains(Vec2(3, 1)));  // on the boundary: not inside
}

TEST(ShapeTest, RotatedBoxAndBounds) {
  const Shape b = Shape::Box(Vec2(0, 0), M_PI / 2, 2.0, 0.5);  // long axis along y
  EXPECT_NEAR(b.SignedDistance(Vec2(0, 2.5)), 0.5, 1e-12);
  EXPECT_NEAR(b.SignedDistance(Vec2(1.5, 0)), 1.0, 1e-12);
  Vec2 lo, hi;
  b.Bounds(&lo, &hi);
  EXPECT_NEAR(lo.x(), -0.5, 1e-12);
  EXPECT_NEAR(hi.y(), 2.0, 1e-12);
}

TEST(ShapeTest, BoxAlongSegmentWithExtensions) {
  const Shape b = Shape::BoxAlong(Vec2(0, 0), Vec2(4, 0), 1.0, 0.5, 1.0);  // [-0.5, 5] x [-1, 1]
  EXPECT_NEAR(b.center().x(), 2.25, 1e-12);
  EXPECT_NEAR(b.hx(), 2.75, 1e-12);
  EXPECT_NEAR(b.SignedDistance(Vec2(-1, 0)), 0.5, 1e-12);
  EXPECT_NEAR(b.SignedDistance(Vec2(5, 3)), 2.0, 1e-12);
}

TEST(ShapeTest, PolygonDiscSegment) {
  // Clockwise input is accepted (re-oriented).
  const Shape p = Shape::Polygon({Vec2(0, 0), Vec2(0, 2), Vec2(2, 2), Vec2(2, 0)});
  EXPECT_DOUBLE_EQ(p.SignedDistance(Vec2(1, 1)), -1.0);
  EXPECT_DOUBLE_EQ(p.SignedDistance(Vec2(1, 3)), 1.0);
  EXPECT_DOUBLE_EQ(p.SignedDistance(Vec2(0.5, 1)), -0.5);
  EXPECT_DOUBLE_EQ(Shape::Disc(Vec2(1, 0), 2).SignedDistance(Vec2(4, 4)), 3.0);
  const Shape s = Shape::Segment(Vec2(0, 0), Vec2(2, 0), 0.25);
  EXPECT_DOUBLE_EQ(s.SignedDistance(Vec2(1, 1)), 0.75);
  EXPECT_DOUBLE_EQ(s.SignedDistance(Vec2(3, 0)), 0.75);
  EXPECT_DOUBLE_EQ(SegmentDistance(Vec2(-3, 4), Vec2(0, 0), Vec2(2, 0)), 5.0);
}

TEST(Rigid2Test, ApplyAndInverse) {
  const Rigid2 t{M_PI / 2, Vec2(10, 0)};
  const Vec2 w = t.Apply(Vec2(1, 0));
  EXPECT_NEAR(w.x(), 10, 1e-12);
  EXPECT_NEAR(w.y(), 1, 1e-12);
  const Vec2 b = t.Inverse(w);
  EXPECT_NEAR(b.x(), 1, 1e-12);
  EXPECT_NEAR(b.y(), 0, 1e-12);
  EXPECT_NEAR(t.ApplyDir(Vec2(0, 1)).x(), -1, 1e-12);
}

}  // namespace
}  // namespace navfeat::sim::gen
