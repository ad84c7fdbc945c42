#include "infer/eval/classical.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/error.h"

namespace navfeat::infer::eval {
namespace {

std::string ErrorOf(const std::vector<std::string>& settings) {
  try {
    ApplyClassicalSettings({}, settings);
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}

TEST(ClassicalSettings, EveryKeySetsItsOptionAndNothingElse) {
  const std::vector<std::string> keys = ClassicalSettingKeys();
  ASSERT_EQ(keys.size(), 13u);
  EXPECT_EQ(keys.front(), "scan.split_tolerance_m");
  EXPECT_EQ(keys.back(), "sources");
  const ClassicalOptions o = ApplyClassicalSettings(
      {},
      {"scan.split_tolerance_m=0.01", "scan.max_point_gap_m=0.02", "door.min_m=0.03",
       "door.max_m=0.04", "closed.min_depth_m=0.05", "closed.max_depth_m=0.06",
       "open.min_depth_m=0.07", "wall_half_m=0.08", "door.max_range_m=0.09",
       "corridor.min_half_width_m=0.1", "corridor.footprint_m=0.11", "corridor.min_bend_deg=90"});
  EXPECT_EQ(o.doors.split_tolerance_m, 0.01);
  EXPECT_EQ(o.doors.max_point_gap_m, 0.02);
  EXPECT_EQ(o.doors.min_door_m, 0.03);
  EXPECT_EQ(o.doors.max_door_m, 0.04);
  EXPECT_EQ(o.doors.closed_min_depth_m, 0.05);
  EXPECT_EQ(o.doors.closed_max_depth_m, 0.06);
  EXPECT_EQ(o.doors.open_min_depth_m, 0.07);
  EXPECT_EQ(o.doors.wall_half_thickness_m, 0.08);
  EXPECT_EQ(o.doors.max_range_m, 0.09);
  EXPECT_EQ(o.corridors.min_half_width_m, 0.1);
  EXPECT_EQ(o.corridors.footprint_radius_m, 0.11);
  EXPECT_DOUBLE_EQ(o.corridors.min_bend_rad, M_PI / 2);  // degrees in, radians kept
  // Untouched options keep their defaults.
  const ClassicalOptions d;
  EXPECT_EQ(o.doors.min_points, d.doors.min_points);
  EXPECT_EQ(o.corridors.probe_m, d.corridors.probe_m);
  EXPECT_TRUE(o.use_laser && o.use_map);
}

TEST(ClassicalSettings, SourcesAndOrder) {
  ClassicalOptions o = ApplyClassicalSettings({}, {"sources=laser"});
  EXPECT_TRUE(o.use_laser);
  EXPECT_FALSE(o.use_map);
  o = ApplyClassicalSettings({}, {"sources=map"});
  EXPECT_FALSE(o.use_laser);
  EXPECT_TRUE(o.use_map);
  // Later settings win.
  o = ApplyClassicalSettings({}, {"sources=map", "sources=both", "door.max_m=1", "door.max_m=2"});
  EXPECT_TRUE(o.use_laser && o.use_map);
  EXPECT_EQ(o.doors.max_door_m, 2.0);
}

TEST(ClassicalSettings, BadSettingsNameThemselves) {
  EXPECT_EQ(ErrorOf({"door.max_m"}), "--set door.max_m: expected KEY=VALUE");
  EXPECT_EQ(ErrorOf({"door.widest=1"}),
            "--set door.widest=1: unknown key 'door.widest' (see --help)");
  EXPECT_EQ(ErrorOf({"door.max_m=1.2m"}), "--set door.max_m=1.2m: expected a number after '='");
  EXPECT_EQ(ErrorOf({"door.max_m="}), "--set door.max_m=: expected a number after '='");
  EXPECT_EQ(ErrorOf({"door.max_m=nan"}), "--set door.max_m=nan: expected a number after '='");
  EXPECT_EQ(ErrorOf({"sources=sonar"}), "--set sources=sonar: expected laser, map or both");
  EXPECT_EQ(ErrorOf({"door.max_m=1.25"}), "");
}

TEST(ClassicalSettings, HelpListsEveryKeyOnce) {
  const std::string help = ClassicalSettingsHelp();
  for (const std::string& k : ClassicalSettingKeys()) {
    const size_t at = help.find(k);
    ASSERT_NE(at, std::string::npos) << k;
    EXPECT_EQ(help.find(k + " ", at + 1), std::string::npos) << k;
  }
  EXPECT_EQ(help.substr(help.size() - 22), "sources=laser|map|both");
}

}  // namespace
}  // namespace navfeat::infer::eval
