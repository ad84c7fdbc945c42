#include "sim/plan/waypoints.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace navfeat::sim::plan {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseWaypoints(text, "w.yaml");
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}

TEST(WaypointsTest, ParsesTheDocumentedFormat) {
  const Waypoints w = ParseWaypoints(
      "version: 1\nframe: map\nstart_yaw_rad: 1.5\nwaypoints:\n  - [1.5, 2]\n  - [-3, 4.25]\n",
      "w.yaml");
  ASSERT_EQ(w.points_m.size(), 2u);
  EXPECT_EQ(w.points_m[0], Eigen::Vector2d(1.5, 2.0));
  EXPECT_EQ(w.points_m[1], Eigen::Vector2d(-3.0, 4.25));
  ASSERT_TRUE(w.start_yaw_rad.has_value());
  EXPECT_EQ(*w.start_yaw_rad, 1.5);
}

TEST(WaypointsTest, RoundTripsExactly) {
  Waypoints w;
  w.points_m = {{0.1, 0.2}, {1.0 / 3.0, -7.125}};
  w.start_yaw_rad = M_PI;
  const Waypoints back = ParseWaypoints(WaypointsToYaml(w), "x");
  EXPECT_EQ(back.points_m, w.points_m);
  EXPECT_EQ(back.start_yaw_rad, w.start_yaw_rad);
  w.start_yaw_rad.reset();
  EXPECT_FALSE(ParseWaypoints(WaypointsToYaml(w), "x").start_yaw_rad.has_value());
}

TEST(WaypointsTest, BadFilesNameTheFileAndThePlace) {
  EXPECT_EQ(ErrorOf("waypoints: [[1, 2]]\n"), "w.yaml: key 'version': expected version: 1");
  EXPECT_EQ(ErrorOf("version: 1\nwaypoints: []\n"),
            "w.yaml: key 'waypoints': expected a non-empty list of [x_m, y_m]");
  EXPECT_EQ(ErrorOf("version: 1\nwaypoints: [[1, 2], [3]]\n"),
            "w.yaml: waypoints[1]: expected [x_m, y_m]");
  EXPECT_EQ(ErrorOf("version: 1\nwaypoints: [[1, 2], [3, x]]\n"),
            "w.yaml: waypoints[1][1]: expected a finite number");
  EXPECT_EQ(ErrorOf("version: 1\nframe: odom\nwaypoints: [[1, 2]]\n"),
            "w.yaml: key 'frame': expected 'map' (world metres, map frame)");
  EXPECT_NE(ErrorOf("version: 1\nwaypoints: [[1, 2]\n").find("w.yaml: line "), std::string::npos);
}

TEST(WaypointsTest, MissingFileIsAnError) {
  EXPECT_THROW(LoadWaypoints("/nonexistent/w.yaml"), common::Error);
}

}  // namespace
}  // namespace navfeat::sim::plan
