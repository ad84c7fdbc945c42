#include "sim/world/lidar.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"

namespace navfeat::sim::world {
namespace {

// An 11 x 11 room at 1 m per cell: a ring of wall around free cells 1..9.
World Room() {
  common::map::MapInfo info;
  info.resolution_m = 1.0;
  common::map::OccupancyGrid g(11, 11, info, common::map::kFree);
  for (int i = 0; i < 11; ++i) {
    g.at(i, 0) = g.at(i, 10) = g.at(0, i) = g.at(10, i) = common::map::kOccupied;
  }
  return World(g, common::map::MapLabels{}, WorldConfig{}, 1);
}

TEST(Lidar, DefaultsAreTheLms111) {
  const LidarConfig c;
  EXPECT_EQ(c.num_beams, 541);
  EXPECT_DOUBLE_EQ(c.fov_rad, 1.5 * M_PI);
  EXPECT_DOUBLE_EQ(c.max_range_m, 20.0);
  EXPECT_DOUBLE_EQ(c.angle_increment_rad(), 0.5 * M_PI / 180.0);
}

TEST(Lidar, FirstAndLastBeamsOnTheFovEdges) {
  for (int n : {2, 3, 181, 541, 1000}) {
    LidarConfig c;
    c.num_beams = n;
    const Scan s = Lidar(c, 1).MeasureExact(Room(), {5.5, 5.5, 0.0});
    ASSERT_EQ(s.ranges_m.size(), size_t(n));
    EXPECT_DOUBLE_EQ(s.BeamAngle(0), -0.75 * M_PI);
    EXPECT_DOUBLE_EQ(s.BeamAngle(n - 1), 0.75 * M_PI);
    // Both edge beams run into a room corner 4.5 cells away on each axis.
    EXPECT_NEAR(s.ranges_m[0], 4.5 * std::sqrt(2.0), 1e-9);
    EXPECT_NEAR(s.ranges_m[n - 1], 4.5 * std::sqrt(2.0), 1e-9);
  }
  LidarConfig one;
  one.num_beams = 1;
  const Scan s = Lidar(one, 1).MeasureExact(Room(), {5.5, 5.5, 0.0});
  EXPECT_EQ(s.BeamAngle(0), 0.0);
  EXPECT_NEAR(s.ranges_m[0], 4.5, 1e-12);
}

TEST(Lidar, MountOffsetAndMaxRange) {
  LidarConfig c;
  c.mount_offset = {1.0, 0.0, M_PI / 2};
  c.max_range_m = 3.0;
  // Robot at (5.5, 4.5) facing +y: the sensor sits 1 m ahead at (5.5, 5.5) facing -x.
  const Scan s = Lidar(c, 1).MeasureExact(Room(), {5.5, 4.5, M_PI / 2});
  EXPECT_NEAR(s.sensor_pose.x(), 5.5, 1e-12);
  EXPECT_NEAR(s.sensor_pose.y(), 5.5, 1e-12);
  EXPECT_NEAR(s.sensor_pose.z(), M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(s.ranges_m[270], 3.0);  // the wall is 4.5 m off: max range
  c.max_range_m = 20.0;
  const Scan far = Lidar(c, 1).MeasureExact(Room(), {5.5, 4.5, M_PI / 2});
  EXPECT_NEAR(far.ranges_m[270], 4.5, 1e-9);
  EXPECT_NEAR(far.Endpoint(270).x(), 1.0, 1e-9);
}

TEST(Lidar, NoiseIsSeededAndGaussian) {
  LidarConfig c;
  c.range_noise_stddev_m = 0.05;
  Lidar a(c, 42), b(c, 42), other(c, 43);
  const World w = Room();
  const Scan exact = a.MeasureExact(w, {5.5, 5.5, 0.3});
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int k = 0; k < 20; ++k) {
    const Scan sa = a.Measure(w, {5.5, 5.5, 0.3});
    EXPECT_EQ(sa.ranges_m, b.Measure(w, {5.5, 5.5, 0.3}).ranges_m);
    EXPECT_NE(sa.ranges_m, other.Measure(w, {5.5, 5.5, 0.3}).ranges_m);
    for (size_t i = 0; i < sa.ranges_m.size(); ++i) {
      const double e = sa.ranges_m[i] - exact.ranges_m[i];
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.003);  // 10820 draws: standard error 0.0005
  EXPECT_NEAR(sd, 0.05, 0.002);
}

TEST(Lidar, DropoutsReturnMaxRange) {
  LidarConfig c;
  c.dropout_prob = 0.3;
  c.range_noise_stddev_m = 0.0;
  Lidar lidar(c, 5);
  const World w = Room();
  const Scan exact = lidar.MeasureExact(w, {5.5, 5.5, 0.0});
  int dropped = 0, total = 0;
  for (int k = 0; k < 20; ++k) {
    const Scan s = lidar.Measure(w, {5.5, 5.5, 0.0});
    for (size_t i = 0; i < s.ranges_m.size(); ++i, ++total) {
      if (s.ranges_m[i] == c.max_range_m) {
        ++dropped;
      } else {
        EXPECT_EQ(s.ranges_m[i], exact.ranges_m[i]);  // no noise configured
      }
    }
  }
  EXPECT_NEAR(double(dropped) / total, 0.3, 0.02);
  c.dropout_prob = 1.0;
  for (double r : Lidar(c, 5).Measure(w, {5.5, 5.5, 0.0}).ranges_m) EXPECT_EQ(r, 20.0);
}

TEST(Lidar, NoReturnStaysMaxRangeUnderNoise) {
  common::map::MapInfo info;
  common::map::OccupancyGrid g(100, 100, info, common::map::kFree);  // 5 m x 5 m, no walls
  const World w(g, common::map::MapLabels{}, WorldConfig{{}, UnknownPolicy::kFree}, 1);
  LidarConfig c;
  c.range_noise_stddev_m = 0.5;
  for (double r : Lidar(c, 3).Measure(w, {2.5, 2.5, 0.0}).ranges_m) EXPECT_EQ(r, 20.0);
}

TEST(Lidar, RejectsBadConfig) {
  LidarConfig c;
  c.num_beams = 0;
  EXPECT_THROW(Lidar(c, 1), common::Error);
  c = LidarConfig{};
  c.dropout_prob = 1.5;
  EXPECT_THROW(Lidar(c, 1), common::Error);
}

}  // namespace
}  // namespace navfeat::sim::world
