#include "slam/log_input.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"

namespace navfeat::slam {
namespace {

TEST(LogInputTest, FlaserBecomesScans) {
  const log::CarmenLog log = log::ParseCarmenLog(
      "# comment\n"
      "FLASER 3 1.0 2.5 81.91 10.1 20 0.5 10 20 0.5 100.5 b21 100.6\n"
      "ODOM 1 2 3 0.4 0.5 0.6 101 pippo 102\n"
      "FLASER 3 1.5 2.0 3.0 11 20 0.5 11 20 0.5 101.5 b21 101.6\n",
      "t.log");
  const LogScans s = ScansFromLog(log);
  ASSERT_EQ(s.scans.size(), 2u);
  EXPECT_EQ(s.laser_type, "FLASER");
  EXPECT_DOUBLE_EQ(s.scans[0].time_s, 100.5);
  EXPECT_DOUBLE_EQ(s.scans[0].odometry.x_m, 10.0);
  // 3 beams over 180 degrees from -90.
  EXPECT_NEAR(s.scans[0].angles_rad[0], -M_PI / 2, 1e-12);
  EXPECT_NEAR(s.scans[0].angles_rad[2], M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(s.scans[0].ranges_m[2], 81.91);
  // Laser 0.1 m ahead of the odometry pose, along the heading 0.5 rad.
  EXPECT_NEAR(s.scans[0].sensor_offset.x_m, 0.1 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(s.scans[0].sensor_offset.y_m, -0.1 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(s.scans[1].sensor_offset.translation().norm(), 0.0, 1e-12);
}

TEST(LogInputTest, BadLogLineIsReportedWithItsLine) {
  try {
    ScansFromLog(
        log::ParseCarmenLog("FLASER 3 1.0 2.5 81.91 10 20 0.5 10 20 0.5 100.5 b21 100.6\n"
                            "FLASER 3 1.0 oops 81.91 10 20 0.5 10 20 0.5 100.5 b21 100.6\n",
                            "bad.log"));
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.log: line 2"), std::string::npos) << e.what();
  }
}

TEST(LogInputTest, TruncatedLastLineIsReported) {
  try {
    log::ParseCarmenLog("FLASER 3 1.0 2.5 81.91 10 20 0.5 10 20 0.5 100.5 b21 100.6\nFLASER 3 1.0",
                        "cut.log");
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.log: line 2"), std::string::npos) << e.what();
  }
}

TEST(LogInputTest, LogEndingMidLineLosesOnlyThatLine) {
  const std::string good = "FLASER 3 1.0 2.5 81.91 10 20 0.5 10 20 0.5 100.5 b21 100.6\n";
  std::string warning = "stale";
  const log::CarmenLog log = ParseLogTolerant(good + good + "FLASER 3 1.0", "cut.log", &warning);
  EXPECT_EQ(ScansFromLog(log).scans.size(), 2u);
  EXPECT_NE(warning.find("cut.log: line 3"), std::string::npos) << warning;
  // A complete log: no warning.
  ParseLogTolerant(good, "ok.log", &warning);
  EXPECT_TRUE(warning.empty());
  // A bad line before the end is still an error naming that line.
  try {
    ParseLogTolerant(
        "FLASER 3 1.0 oops 81.91 10 20 0.5 10 20 0.5 100.5 b21 100.6\n" + good + "FLASER 3",
        "bad.log", &warning);
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.log: line 1"), std::string::npos) << e.what();
  }
  // A bad last line that does end with a newline is not a cut: an error.
  EXPECT_THROW(ParseLogTolerant(good + "FLASER 3 1.0\n", "nl.log", &warning), common::Error);
}

}  // namespace
}  // namespace navfeat::slam
