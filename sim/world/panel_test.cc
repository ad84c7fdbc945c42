#include "sim/world/panel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace navfeat::sim::world {
namespace {

const double kS = std::sqrt(0.5);

TEST(Panel, GeometryAndIntersection) {
  Panel p{{2.0, 0.0}, M_PI / 2, 1.0, 0.1};  // from (2,0) up to (2,1), 0.1 thick
  EXPECT_TRUE(p.Contains({2.04, 0.5}));
  EXPECT_FALSE(p.Contains({2.06, 0.5}));
  EXPECT_FALSE(p.Contains({2.0, 1.01}));
  const auto c = p.Corners();
  EXPECT_NEAR(c[0].x(), 2.05, 1e-12);
  EXPECT_NEAR(c[2].x(), 1.95, 1e-12);
  EXPECT_NEAR(c[2].y(), 1.0, 1e-12);
  EXPECT_NEAR(IntersectPanel(p, {0.0, 0.5}, {1, 0}), 1.95, 1e-12);
  EXPECT_NEAR(IntersectPanel(p, {4.0, 0.5}, {-1, 0}), 1.95, 1e-12);
  EXPECT_NEAR(IntersectPanel(p, {2.0, -3.0}, {0, 1}), 3.0, 1e-12);  // end face
  EXPECT_EQ(IntersectPanel(p, {0.0, 1.5}, {1, 0}), std::numeric_limits<double>::infinity());
  EXPECT_EQ(IntersectPanel(p, {0.0, 0.5}, {-1, 0}), std::numeric_limits<double>::infinity());
  EXPECT_EQ(IntersectPanel(p, {2.0, 0.5}, {1, 0}), 0.0);  // inside
  // 45° onto the face x = 1.95 at y = 0.5: from (1.45, 0.0).
  EXPECT_NEAR(IntersectPanel(p, {1.45, 0.0}, {kS, kS}), 0.5 / kS, 1e-12);
}

}  // namespace
}  // namespace navfeat::sim::world
