#include "sim/robot/robot.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "sim/plan/test_util.h"

namespace navfeat::sim::robot {
namespace {

using plan::AsciiGrid;

TEST(MergeSolidCellsTest, MergesRunsIntoRectangles) {
  const auto grid = AsciiGrid({"##..", "##.?", "#..#"});
  EXPECT_EQ(MergeSolidCells(grid, false),
            (std::vector<CellRect>{{0, 0, 1, 1}, {3, 0, 4, 1}, {0, 1, 2, 3}}));
  EXPECT_EQ(MergeSolidCells(grid, true),
            (std::vector<CellRect>{{0, 0, 1, 1}, {3, 0, 4, 2}, {0, 1, 2, 3}}));  // the ? joins
}

// A 10 m x 4 m room of 0.5 m cells with walls all round; the east wall's inner face is
// at x = 9.5 m.
common::map::OccupancyGrid Room() {
  std::vector<std::string> rows(8, "#" + std::string(18, '.') + "#");
  rows.front() = rows.back() = std::string(20, '#');
  return AsciiGrid(rows, 0.5);
}

TEST(RobotTest, DrivingIntoAWallStopsBeforeItAndReportsTheContact) {
  Robot robot(Room(), {}, RobotConfig{}, {2.0, 2.0, 0.0});
  EXPECT_LE(robot.num_wall_fixtures(), 4 + 4);         // 3 merged rects + the outside frame
  for (int i = 0; i < 600; ++i) robot.Step(1.0, 0.0);  // 12 s at up to 1 m/s
  ASSERT_GE(robot.collisions().size(), 1u);
  const Collision& c = robot.collisions().front();
  EXPECT_EQ(c.panel, -1);
  EXPECT_NEAR(c.point_m.x(), 9.5, 0.02);
  const double front_x = robot.pose().x() + 0.5 * 0.99;
  EXPECT_LE(front_x, 9.5 + 1e-3);  // never through the wall
  EXPECT_GE(front_x, 9.5 - 0.03);  // stopped at it (Box2D keeps a ~1 cm skin)
  EXPECT_NEAR(robot.pose().y(), 2.0, 1e-3);
  EXPECT_NEAR(robot.pose().z(), 0.0, 1e-3);
  EXPECT_TRUE(robot.in_contact());
}

TEST(RobotTest, DoorPanelsAreObstaclesToo) {
  world::Panel door;
  door.hinge_m = {6.0, 0.5};
  door.yaw_rad = M_PI / 2;
  door.length_m = 3.0;
  door.thickness_m = 0.04;
  Robot robot(Room(), {door}, RobotConfig{}, {2.0, 2.0, 0.0});
  for (int i = 0; i < 400; ++i) robot.Step(0.8, 0.0);
  ASSERT_GE(robot.collisions().size(), 1u);
  EXPECT_EQ(robot.collisions().front().panel, 0);
  const double front_x = robot.pose().x() + 0.5 * 0.99;
  EXPECT_LE(front_x, 6.0 - 0.02 + 1e-3);
  EXPECT_GE(front_x, 6.0 - 0.02 - 0.03);
}

TEST(RobotTest, AccelerationAndSpeedAreLimited) {
  RobotConfig config;
  config.max_linear_accel_mps2 = 1.0;
  config.max_linear_speed_mps = 0.6;
  Robot robot(Room(), {}, config, {2.0, 2.0, 0.0});
  for (int i = 0; i < 10; ++i) robot.Step(5.0, 0.0);
  EXPECT_NEAR(robot.linear_velocity_mps(), 0.2, 1e-12);
  // Velocity after step k is 0.02 k, so x moved 0.02 * 0.02 * (1 + ... + 10) = 0.022 m.
  EXPECT_NEAR(robot.pose().x(), 2.022, 1e-5);
  for (int i = 0; i < 100; ++i) robot.Step(5.0, 0.0);
  EXPECT_NEAR(robot.linear_velocity_mps(), 0.6, 1e-12);
  EXPECT_NEAR(robot.time_s(), 110 * 0.02, 1e-9);
  EXPECT_TRUE(robot.collisions().empty());
}

TEST(RobotTest, TurnsInPlace) {
  Robot robot(Room(), {}, RobotConfig{}, {5.0, 2.0, 3.0});
  // 3 rad/s^2 up to 2 rad/s: after 1 s the yaw grew by 2 - 2^2 / (2 * 3) = 1.333 rad.
  for (int i = 0; i < 50; ++i) robot.Step(0.0, 5.0);
  EXPECT_NEAR(robot.pose().z(), std::remainder(3.0 + 1.3333, 2 * M_PI), 0.05);
  EXPECT_NEAR(robot.pose().x(), 5.0, 1e-4);
  EXPECT_TRUE(robot.collisions().empty());
}

TEST(RobotTest, BadConfigThrows) {
  RobotConfig config;
  config.width_m = 0.0;
  EXPECT_THROW(Robot(Room(), {}, config, {2, 2, 0}), common::Error);
}

}  // namespace
}  // namespace navfeat::sim::robot
