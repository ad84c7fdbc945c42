#include "sim/gen/skeleton.h"

#include <gtest/gtest.h>

namespace navfeat::sim::gen {
namespace {

void ExpectNear(const Vec2& a, const Vec2& b) {
  // The walls' exit is bisected to 1e-9 of the boundary.
  EXPECT_NEAR(a.x(), b.x(), 1e-8);
  EXPECT_NEAR(a.y(), b.y(), 1e-8);
}

std::vector<Shape> OthersAt(const Skeleton& s, int node, int e) {
  std::vector<Shape> out;
  for (int o : s.EdgesAt(node)) {
    if (o != e) out.push_back(s.EdgeBox(o));
  }
  return out;
}

Vec2 Mouth(const Skeleton& s, int node, int e) {
  return MouthPoint(s.nodes[node].p, s.DirFrom(e, node), s.edges[e].width_m, OthersAt(s, node, e));
}

TEST(MouthPointTest, TJunction) {
  // A 2 m main corridor along x, a 1.6 m branch up from (0, 0).
  Skeleton s;
  s.nodes = {{Vec2(0, 0)}, {Vec2(-10, 0)}, {Vec2(10, 0)}, {Vec2(0, 10)}};
  s.edges = {{0, 1, 2.0}, {0, 2, 2.0}, {0, 3, 1.6}};
  EXPECT_EQ(s.Kind(0), NodeKind::kT);
  EXPECT_EQ(s.Kind(3), NodeKind::kDeadEnd);
  ExpectNear(Mouth(s, 0, 2), Vec2(0, 1.0));   // the branch opens at the main's wall line
  ExpectNear(Mouth(s, 0, 0), Vec2(-0.8, 0));  // each arm where the branch's walls end
  ExpectNear(Mouth(s, 0, 1), Vec2(0.8, 0));
}

TEST(MouthPointTest, OddAngledBranchJoinsItsTwoCorners) {
  // A 45-degree branch of width sqrt(2) off a 2 m main corridor: its walls leave the main
  // at tau = 0.5 sqrt(2) and 1.5 sqrt(2); the mouth joins those corners and crosses the
  // centreline at tau = sqrt(2), i.e. at (1, 1).
  Skeleton s;
  s.nodes = {{Vec2(0, 0)}, {Vec2(-10, 0)}, {Vec2(10, 0)}, {Vec2(7, 7)}};
  s.edges = {{0, 1, 2.0}, {0, 2, 2.0}, {0, 3, std::sqrt(2.0)}};
  ExpectNear(Mouth(s, 0, 2), Vec2(1, 1));
}

TEST(MouthPointTest, LCornerOfTwoWidths) {
  Skeleton s;
  s.nodes = {{Vec2(0, 0)}, {Vec2(10, 0)}, {Vec2(0, 10)}};
  s.edges = {{0, 1, 2.0}, {0, 2, 3.0}};
  EXPECT_EQ(s.Kind(0), NodeKind::kL);
  // The corner is filled: each box reaches half the other's width behind the node.
  const Shape b0 = s.EdgeBox(0);
  EXPECT_NEAR(b0.center().x() - b0.hx(), -1.5, 1e-12);
  ExpectNear(Mouth(s, 0, 0), Vec2(1.5, 0));
  ExpectNear(Mouth(s, 0, 1), Vec2(0, 1.0));
}

TEST(MouthPointTest, XJunctionAndHall) {
  Skeleton s;
  s.nodes = {{Vec2(0, 0)}, {Vec2(-9, 0)}, {Vec2(9, 0)}, {Vec2(0, 9)}, {Vec2(0, -9)}};
  s.edges = {{0, 1, 2.4}, {0, 2, 2.4}, {0, 3, 1.4}, {0, 4, 1.4}};
  EXPECT_EQ(s.Kind(0), NodeKind::kX);
  ExpectNear(Mouth(s, 0, 3), Vec2(0, -1.2));
  ExpectNear(Mouth(s, 0, 0), Vec2(-0.7, 0));
  // A corridor leaving a hall box [2, 8] x [-3, 3] from a node 0.6 m inside it.
  const std::vector<Shape> hall = {Shape::Box(Vec2(5, 0), 0, 3, 3)};
  ExpectNear(MouthPoint(Vec2(2.6, 0), Vec2(-1, 0), 2.0, hall), Vec2(2.0, 0));
  // Nothing around: the mouth is the node itself.
  ExpectNear(MouthPoint(Vec2(1, 1), Vec2(0, 1), 2.0, {}), Vec2(1, 1));
}

// Distance between two segments that do not cross (0 when they do).
double SegSeg(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  if (d1 * d2 < 0 && d3 * d4 < 0) return 0;
  return std::min({SegmentDistance(a, c, d), SegmentDistance(b, c, d), SegmentDistance(c, a, b),
                   SegmentDistance(d, a, b)});
}

TEST(GrowSkeletonTest, DeterministicInsideTheCanvasAndNoAccidentalCrossings) {
  for (Style style : {Style::kOffice, Style::kHall, Style::kCampus}) {
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      SkeletonParams p;
      p.style = style;
      p.size_m = Vec2(50, 40);
      common::Rng r1(seed), r2(seed);
      const Skeleton a = GrowSkeleton(p, r1), b = GrowSkeleton(p, r2);
      ASSERT_EQ(a.nodes.size(), b.nodes.size());
      for (size_t n = 0; n < a.nodes.size(); ++n) EXPECT_EQ(a.nodes[n].p, b.nodes[n].p);
      EXPECT_GE(a.edges.size(), 1u);
      for (size_t e = 0; e < a.edges.size(); ++e) {
        const Edge& ed = a.edges[e];
        EXPECT_GE(ed.width_m, p.min_width_m);
        EXPECT_LE(ed.width_m, 4.0);
        Vec2 lo, hi;
        a.EdgeBox(e).Bounds(&lo, &hi);
        EXPECT_TRUE(lo.x() >= 0 && lo.y() >= 0 && hi.x() <= 50 && hi.y() <= 40)
            << ToString(style) << " seed " << seed << " edge " << e << " kinds "
            << int(a.Kind(ed.a)) << "," << int(a.Kind(ed.b)) << " lo " << lo.transpose() << " hi "
            << hi.transpose();
        for (size_t f = e + 1; f < a.edges.size(); ++f) {
          const Edge& fd = a.edges[f];
          if (ed.a == fd.a || ed.a == fd.b || ed.b == fd.a || ed.b == fd.b) continue;
          const double d =
              SegSeg(a.nodes[ed.a].p, a.nodes[ed.b].p, a.nodes[fd.a].p, a.nodes[fd.b].p);
          // Corridors meet only at their nodes: elsewhere at least a wall apart.
          EXPECT_GT(d, (ed.width_m + fd.width_m) / 2 + 0.5) << "edges " << e << ", " << f;
        }
      }
    }
  }
}

}  // namespace
}  // namespace navfeat::sim::gen
