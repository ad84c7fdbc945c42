#include "sim/robot/odometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/error.h"

namespace navfeat::sim::robot {
namespace {

OdometryNoise NoNoise() { return {0.0, 0.0, 0.0, 0.0, 0.0}; }

TEST(OdometryTest, WithoutNoiseItFollowsTheTruePose) {
  Odometry odom(NoNoise(), {1.0, 2.0, 0.5}, common::Rng(1));
  const std::vector<Eigen::Vector3d> poses = {{1.5, 2.2, 0.7}, {1.0, 3.0, 2.9}, {0.0, 3.0, -3.0}};
  for (const auto& p : poses) {
    odom.Update(p);
    EXPECT_NEAR(odom.pose().x(), p.x(), 1e-12);
    EXPECT_NEAR(odom.pose().y(), p.y(), 1e-12);
    EXPECT_NEAR(odom.pose().z(), p.z(), 1e-12);
  }
}

TEST(OdometryTest, ScaleErrorStretchesDistances) {
  OdometryNoise noise = NoNoise();
  noise.scale_error = 0.1;
  Odometry odom(noise, {0.0, 0.0, M_PI / 2}, common::Rng(1));
  odom.Update({0.0, 1.0, M_PI / 2});
  EXPECT_NEAR(odom.pose().y(), 1.1, 1e-12);
  EXPECT_NEAR(odom.pose().x(), 0.0, 1e-12);
  EXPECT_NEAR(odom.distance_m(), 1.0, 1e-12);
}

// Drives 1 m straight in 50 steps, many times: the errors' std devs match the model's
// per-metre figures whatever the step count.
TEST(OdometryTest, NoiseGrowsAsDocumentedPerMetre) {
  OdometryNoise noise = NoNoise();
  noise.trans_per_m = 0.1;
  noise.rot_per_m = 0.05;
  const int runs = 2000;
  double sum_x2 = 0.0, sum_yaw2 = 0.0;
  for (int r = 0; r < runs; ++r) {
    Odometry odom(noise, {0, 0, 0}, common::Rng::ForStream(7, r));
    for (int k = 1; k <= 50; ++k) odom.Update({k / 50.0, 0.0, 0.0});
    // Along-track error: the odometry's distance from the start minus 1 m.
    const double along = odom.pose().head<2>().norm() - 1.0;
    sum_x2 += along * along;
    sum_yaw2 += odom.pose().z() * odom.pose().z();
  }
  EXPECT_NEAR(std::sqrt(sum_x2 / runs), 0.1, 0.01);
  EXPECT_NEAR(std::sqrt(sum_yaw2 / runs), 0.05, 0.005);
}

TEST(OdometryTest, SameSeedSameDrift) {
  const OdometryNoise noise;
  Odometry a(noise, {0, 0, 0}, common::Rng(3)), b(noise, {0, 0, 0}, common::Rng(3)),
      c(noise, {0, 0, 0}, common::Rng(4));
  for (int k = 1; k <= 20; ++k) {
    const Eigen::Vector3d p(0.1 * k, 0.01 * k, 0.02 * k);
    a.Update(p);
    b.Update(p);
    c.Update(p);
  }
  EXPECT_EQ(a.pose(), b.pose());
  EXPECT_NE(a.pose(), c.pose());
}

TEST(OdometryTest, NegativeNoiseIsRejected) {
  OdometryNoise noise;
  noise.rot_per_rad = -1;
  EXPECT_THROW(Odometry(noise, {0, 0, 0}, common::Rng(1)), common::Error);
}

TEST(GyroTest, AddsBiasAndNoise) {
  Gyro exact({true, 0.0, 0.01}, common::Rng(1));
  EXPECT_DOUBLE_EQ(exact.Measure(0.5), 0.51);
  Gyro noisy({true, 0.1, 0.0}, common::Rng(1));
  EXPECT_NE(noisy.Measure(0.5), 0.5);
}

TEST(AngleDiffTest, WrapsToHalfOpenInterval) {
  EXPECT_NEAR(AngleDiff(3.0, -3.0), 6.0 - 2 * M_PI, 1e-12);
  EXPECT_NEAR(AngleDiff(-3.0, 3.0), 2 * M_PI - 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(AngleDiff(M_PI, 0.0), M_PI);
  EXPECT_DOUBLE_EQ(AngleDiff(-M_PI, 0.0), M_PI);
}

}  // namespace
}  // namespace navfeat::sim::robot
