#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/error.h"
#include "slam/log/carmen.h"

namespace navfeat::slam::log {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(Carmen, WriteReadRoundTrip) {
  CarmenWriter w;
  w.Comment("run 7\nseed 3");
  const std::vector<double> ranges = {1.2345, 20.0, 0.0, 3.1416};
  const double inc = 0.5 * M_PI / 180;
  w.AddOdom({1.5, -2.25, 0.125}, 0.5, -0.1, 0.05);
  w.AddFlaser(ranges, -2 * inc, inc, 20.0, {1.5, -2.25, 0.125}, 0.1);
  w.AddFlaser(ranges, -2 * inc, inc, 20.0, {1.6, -2.25, -3.0}, 0.2);
  EXPECT_THROW(w.AddFlaser(ranges, -inc, inc, 20.0, {0, 0, 0}, 0.3), common::Error);
  const fs::path path = fs::temp_directory_path() / "navfeat_carmen_test.log";
  w.Write(path.string());
  const CarmenLog log = ReadCarmenLog(path.string());
  fs::remove(path);
  EXPECT_EQ(log.num_comments, 6);  // 4 header lines + 2 comment lines
  const auto lasers = log.Lasers();
  ASSERT_EQ(lasers.size(), 2u);
  for (size_t i = 0; i < ranges.size(); ++i) EXPECT_NEAR(lasers[0]->ranges_m[i], ranges[i], 5e-4);
  EXPECT_DOUBLE_EQ(lasers[0]->angle_increment_rad, inc);
  EXPECT_DOUBLE_EQ(lasers[0]->angle_min_rad, -2 * inc);
  EXPECT_EQ(lasers[0]->max_range_m, 20.0);
  EXPECT_EQ(lasers[1]->laser_pose, Eigen::Vector3d(1.6, -2.25, -3.0));
  EXPECT_EQ(lasers[1]->odom_pose, lasers[1]->laser_pose);  // both the odometry
  EXPECT_EQ(lasers[1]->stamp.ipc_timestamp_s, 0.2);
  ASSERT_EQ(log.Odoms().size(), 1u);
  EXPECT_EQ(log.Odoms()[0]->pose, Eigen::Vector3d(1.5, -2.25, 0.125));
  EXPECT_EQ(log.Odoms()[0]->rv_radps, -0.1);
  // Formatting what was read gives the same lines back.
  for (const Record& r : log.records) {
    const std::string line = FormatRecord(r);
    EXPECT_EQ(FormatRecord(ParseCarmenLog(line + "\n", "x").records.at(0)), line);
  }
  EXPECT_THAT(w.text(), HasSubstr("PARAM laser_front_laser_resolution 0.5 0.100000 navfeat"));
}

TEST(CarmenWriter, FormatsEachRecordType) {
  OdomRecord o;
  o.pose = {1.5, -2.0, 0.25};
  o.tv_mps = 0.5;
  o.stamp = {12.5, "h", 12.5};
  EXPECT_EQ(FormatRecord(o),
            "ODOM 1.500000 -2.000000 0.250000 0.500000 0.000000 0.000000 12.500000 h 12.500000");
  LaserRecord f;
  f.ranges_m = {1.0, 2.0006};
  f.laser_pose = {1, 2, 3};
  f.odom_pose = {4, 5, -0.0000001};
  f.stamp = {1, "h", 2};
  EXPECT_EQ(FormatRecord(f),
            "FLASER 2 1.000 2.001 1.000000 2.000000 3.000000 4.000000 5.000000 0.000000 "
            "1.000000 h 2.000000");
  EXPECT_EQ(FormatRecord(ParamRecord{"a_b", "1 0.0", {0, "nohost", 0}}),
            "PARAM a_b 1 0.0 0.000000 nohost 0.000000");
  EXPECT_THROW(FormatRecord(ParamRecord{"two words", "x", {}}), common::Error);
  f.type = "LASER9";
  EXPECT_THROW(FormatRecord(f), common::Error);
}

}  // namespace
}  // namespace navfeat::slam::log
