#include "slam/log/carmen.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.h"

namespace navfeat::slam::log {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string ErrorOf(std::string_view text) {
  try {
    ParseCarmenLog(text, "t.log");
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Carmen, ParsesEachMessageType) {
  const std::string text =
      "# message formats defined: PARAM ODOM FLASER\n"
      "PARAM robot_front_laser_max 50 1.5 b21 1.6\n"
      "PARAM robot_use_laser on nohost 0\n"
      "FLASER 3 1.0 2.5 81.91 10 20 0.5 11 21 0.25 100.5 b21 100.6\n"
      "ODOM 1 2 3 0.4 0.5 0.6 101 pippo 102\n"
      "NEFF 30\n"
      "\n"
      "SYNC a b c\n"
      "NEFF 29.9\n"
      "ROBOTLASER1 0 -1.5 3.0 0.75 40 0.01 0 5 1 2 3 4 5 0 0.1 0.2 0.3 1.1 1.2 1.3 0.7 0.8 "
      "0.9 0.1 0 7.5 h 7.6\n"
      "RAWLASER1 0 -1 2 1 30 0.01 1 3 1 2 3 3 7 8 9 8 h 8.5\n";
  const CarmenLog log = ParseCarmenLog(text, "t.log");
  ASSERT_EQ(log.records.size(), 6u);
  EXPECT_EQ(log.num_comments, 1);
  EXPECT_EQ(log.num_skipped(), 3);
  EXPECT_EQ(log.skipped_by_type.at("NEFF"), 2);
  EXPECT_EQ(log.skipped_by_type.at("SYNC"), 1);

  const auto& p = std::get<ParamRecord>(log.records[0]);
  EXPECT_EQ(p.name, "robot_front_laser_max");
  EXPECT_EQ(p.value, "50");
  EXPECT_EQ(p.stamp.ipc_timestamp_s, 1.5);
  EXPECT_EQ(p.stamp.host, "b21");
  const auto& p2 = std::get<ParamRecord>(log.records[1]);
  EXPECT_EQ(p2.value, "on");
  EXPECT_EQ(p2.stamp.host, "nohost");

  const auto& f = std::get<LaserRecord>(log.records[2]);
  EXPECT_EQ(f.type, "FLASER");
  EXPECT_EQ(f.ranges_m, (std::vector<double>{1.0, 2.5, 81.91}));
  EXPECT_EQ(f.laser_pose, Eigen::Vector3d(10, 20, 0.5));
  EXPECT_EQ(f.odom_pose, Eigen::Vector3d(11, 21, 0.25));
  EXPECT_EQ(f.stamp.ipc_timestamp_s, 100.5);
  EXPECT_EQ(f.stamp.logger_timestamp_s, 100.6);
  EXPECT_EQ(f.max_range_m, 50.0);  // from the PARAM before it
  // 3 beams, no resolution PARAM: 180°/(n-1) = 90°, symmetric.
  EXPECT_DOUBLE_EQ(f.angle_increment_rad, M_PI / 2);
  EXPECT_DOUBLE_EQ(f.angle_min_rad, -M_PI / 2);

  const auto& o = std::get<OdomRecord>(log.records[3]);
  EXPECT_EQ(o.pose, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(o.tv_mps, 0.4);
  EXPECT_EQ(o.accel_mps2, 0.6);
  EXPECT_EQ(o.stamp.host, "pippo");

  const auto& r = std::get<LaserRecord>(log.records[4]);
  EXPECT_EQ(r.type, "ROBOTLASER1");
  EXPECT_EQ(r.angle_min_rad, -1.5);
  EXPECT_EQ(r.angle_increment_rad, 0.75);
  EXPECT_EQ(r.max_range_m, 40.0);
  EXPECT_EQ(r.ranges_m.size(), 5u);
  EXPECT_TRUE(r.remissions.empty());
  EXPECT_EQ(r.laser_pose, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(r.odom_pose, Eigen::Vector3d(1.1, 1.2, 1.3));
  EXPECT_EQ(r.tv_mps, 0.7);
  EXPECT_EQ(r.turn_axis, 0.0);
  EXPECT_EQ(r.stamp.logger_timestamp_s, 7.6);

  const auto& raw = std::get<LaserRecord>(log.records[5]);
  EXPECT_EQ(raw.type, "RAWLASER1");
  EXPECT_EQ(raw.remissions, (std::vector<double>{7, 8, 9}));
  EXPECT_EQ(raw.stamp.ipc_timestamp_s, 8.0);
  EXPECT_EQ(log.Lasers().size(), 1u);
  EXPECT_EQ(log.Lasers("ROBOTLASER1").size(), 1u);
  EXPECT_EQ(log.Odoms().size(), 1u);
}

TEST(Carmen, FlaserBeamGeometry) {
  auto geometry = [](const std::string& text) {
    const CarmenLog log = ParseCarmenLog(text, "t.log");
    return *log.Lasers().back();
  };
  std::string r361, r360;
  for (int i = 0; i < 361; ++i) r361 += " 1";
  for (int i = 0; i < 360; ++i) r360 += " 1";
  const LaserRecord a = geometry("FLASER 361" + r361 + " 0 0 0 0 0 0 0 h 0\n");
  EXPECT_DOUBLE_EQ(a.angle_increment_rad, 0.5 * M_PI / 180);
  EXPECT_DOUBLE_EQ(a.angle_min_rad, -M_PI / 2);
  EXPECT_DOUBLE_EQ(a.angle_min_rad + 360 * a.angle_increment_rad, M_PI / 2);
  const LaserRecord b = geometry("FLASER 360" + r360 + " 0 0 0 0 0 0 0 h 0\n");
  EXPECT_DOUBLE_EQ(b.angle_min_rad, -M_PI / 2);  // even counts start at -90°
  const LaserRecord c = geometry("PARAM laser_front_laser_resolution 0.25 h 0\nFLASER 361" + r361 +
                                 " 0 0 0 0 0 0 0 h 0\n");
  EXPECT_DOUBLE_EQ(c.angle_min_rad, -M_PI / 4);
}

TEST(Carmen, MalformedLinesNameFileAndLine) {
  EXPECT_THAT(ErrorOf("# c\nODOM 1 2 x 0 0 0 1 h 1\n"),
              HasSubstr("t.log: line 2: field 4 (x y theta): expected a number, got 'x'"));
  EXPECT_THAT(ErrorOf("ODOM 1 2 3 0 0 0 1 h 1 9\n"),
              HasSubstr("t.log: line 1: expected 10 fields for ODOM, got 11"));
  EXPECT_THAT(ErrorOf("FLASER 5 1 2 3 0 0 0 0 0 0 1 h 1\n"), HasSubstr("t.log: line 1: "));
  EXPECT_THAT(ErrorOf("FLASER -2 0 0 0 0 0 0 1 h 1\n"), HasSubstr("num_readings"));
  EXPECT_THAT(ErrorOf("FLASER 2.5 1 1 0 0 0 0 0 0 1 h 1\n"), HasSubstr("line 1"));
  EXPECT_THAT(ErrorOf("PARAM x\n"), HasSubstr("t.log: line 1: PARAM"));
  EXPECT_THAT(ErrorOf("ODOM 1 2 3 0 0 0 nan h 1\n"), HasSubstr("expected a number, got 'nan'"));
}

TEST(Carmen, TruncatedLastLineIsAnError) {
  const std::string good = "ODOM 1 2 3 0 0 0 1 h 1\nFLASER 3 1 2 3 0 0 0 0 0 0 5 h 5\n";
  EXPECT_EQ(ParseCarmenLog(good, "t.log").records.size(), 2u);
  const std::string cut = good.substr(0, good.size() - 12);  // "FLASER 3 1 2 3 0 0 0 0 0"
  EXPECT_THAT(ErrorOf(cut), HasSubstr("t.log: line 2: FLASER ends early"));
  EXPECT_THAT(ErrorOf(cut), HasSubstr("truncated last line"));
  // A complete last line without its newline is fine (one of the Radish logs ends so).
  EXPECT_EQ(ParseCarmenLog(good.substr(0, good.size() - 1), "t.log").records.size(), 2u);
}

TEST(Carmen, EveryRealLogLoads) {
  const fs::path root = fs::path(NAVFEAT_SHARED_DIR) / "real-logs";
  if (!fs::exists(root)) GTEST_SKIP() << root << " is absent";
  int files = 0;
  for (const auto& dir : fs::directory_iterator(root)) {
    if (!dir.is_directory()) continue;
    for (const auto& e : fs::directory_iterator(dir.path())) {
      const std::string ext = e.path().extension().string();
      if (ext != ".log" && ext != ".clf") continue;
      SCOPED_TRACE(e.path().string());
      const CarmenLog log = ReadCarmenLog(e.path().string());
      const auto lasers = log.Lasers();
      ASSERT_FALSE(lasers.empty());
      for (const LaserRecord* l : lasers) {
        ASSERT_GT(l->ranges_m.size(), 100u);
        // Every front laser of these logs covers 180° from -90°.
        ASSERT_NEAR(l->angle_min_rad, -M_PI / 2, 1e-9);
      }
      ++files;
    }
  }
  EXPECT_GE(files, 11);
}

TEST(Carmen, MitCsailHasTheDocumentedCounts) {
  const fs::path clf = fs::path(NAVFEAT_SHARED_DIR) / "real-logs/mit-csail/mit-csail.clf";
  const fs::path corrected =
      fs::path(NAVFEAT_SHARED_DIR) / "real-logs/mit-csail/csail-corrected.log";
  if (!fs::exists(clf) || !fs::exists(corrected)) GTEST_SKIP() << clf << " is absent";
  const CarmenLog raw = ReadCarmenLog(clf.string());
  EXPECT_EQ(raw.Lasers().size(), 1988u);  // SOURCE.txt: 1988 FLASER, 3 comments, no ODOM
  EXPECT_EQ(raw.num_comments, 3);
  EXPECT_TRUE(raw.Odoms().empty());
  EXPECT_EQ(raw.Lasers()[0]->ranges_m.size(), 361u);
  const CarmenLog fixed = ReadCarmenLog(corrected.string());
  EXPECT_EQ(fixed.Lasers().size(), 406u);
  EXPECT_EQ(fixed.Odoms().size(), 2394u);
  EXPECT_EQ(fixed.skipped_by_type.at("NEFF"), 406);
  EXPECT_EQ(fixed.Lasers()[0]->max_range_m, 50.0);  // PARAM robot_front_laser_max 50
}

}  // namespace
}  // namespace navfeat::slam::log
