#include "slam/pose2.h"

#include <gtest/gtest.h>

namespace navfeat::slam {
namespace {

TEST(Pose2Test, ComposeInverseBetween) {
  const Pose2 a(1.0, 2.0, M_PI / 2), b(1.0, 0.0, M_PI / 2);
  const Pose2 c = a * b;  // one metre ahead of a = +y in the parent frame
  EXPECT_NEAR(c.x_m, 1.0, 1e-12);
  EXPECT_NEAR(c.y_m, 3.0, 1e-12);
  EXPECT_NEAR(c.yaw_rad, M_PI, 1e-12);
  const Pose2 i = a * a.Inverse();
  EXPECT_NEAR(i.vector().norm(), 0.0, 1e-12);
  const Pose2 d = a.Between(c);
  EXPECT_NEAR(d.x_m, 1.0, 1e-12);
  EXPECT_NEAR(d.y_m, 0.0, 1e-12);
  const Eigen::Vector2d p = a.Apply({1.0, 0.0});
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
}

TEST(Pose2Test, ApplierIsApply) {
  const Pose2 a(1.0, 2.0, 0.3);
  const PoseApplier f = a.Applier();
  EXPECT_EQ(f(Eigen::Vector2d(0.7, -1.1)), a.Apply(Eigen::Vector2d(0.7, -1.1)));
  EXPECT_NEAR(f(Eigen::Vector2d(1.0, 0.0)).x(), 1.0 + std::cos(0.3), 1e-15);
  EXPECT_NEAR(f(Eigen::Vector2d(1.0, 0.0)).y(), 2.0 + std::sin(0.3), 1e-15);
}

TEST(Pose2Test, NormalizeAngle) {
  EXPECT_NEAR(NormalizeAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-0.5), -0.5, 1e-12);
}

}  // namespace
}  // namespace navfeat::slam
