#include "sim/robot/controller.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "sim/plan/test_util.h"
#include "sim/robot/robot.h"

namespace navfeat::sim::robot {
namespace {

// A 20 m x 20 m walled hall of 0.5 m cells.
common::map::OccupancyGrid Hall() {
  std::vector<std::string> rows(40, "#" + std::string(38, '.') + "#");
  rows.front() = rows.back() = std::string(40, '#');
  return plan::AsciiGrid(rows, 0.5);
}

struct DriveResult {
  Eigen::Vector3d pose;
  double max_v = 0.0;
  double seconds = 0.0;
  bool done = false;
  size_t collisions = 0;
};

DriveResult Drive(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector3d& start,
                  double time_limit_s = 200.0) {
  Robot robot(Hall(), {}, RobotConfig{}, start);
  PathFollower follower(path, ControllerConfig{});
  DriveResult r;
  while (!follower.done() && robot.time_s() < time_limit_s) {
    const Command c = follower.Update(robot.pose());
    robot.Step(c.v_mps, c.w_radps);
    r.max_v = std::max(r.max_v, robot.linear_velocity_mps());
  }
  r.pose = robot.pose();
  r.seconds = robot.time_s();
  r.done = follower.done();
  r.collisions = robot.collisions().size();
  return r;
}

TEST(PathFollowerTest, ReachesTheEndOfAnLPath) {
  const std::vector<Eigen::Vector2d> path = {{3, 3}, {15, 3}, {15, 15}};
  const DriveResult r = Drive(path, {3, 3, 0});
  ASSERT_TRUE(r.done);
  EXPECT_LE((r.pose.head<2>() - path.back()).norm(), ControllerConfig{}.goal_tolerance_m + 0.01);
  EXPECT_EQ(r.collisions, 0u);
  EXPECT_LE(r.max_v, 0.8 + 1e-9);
  EXPECT_GE(r.max_v, 0.79);
  // 24 m at no more than 0.8 m/s takes at least 30 s; slowing for the corner costs some.
  EXPECT_GT(r.seconds, 30.0);
  EXPECT_LT(r.seconds, 45.0);
}

TEST(PathFollowerTest, TurnsBackAtACusp) {
  const std::vector<Eigen::Vector2d> path = {{3, 10}, {12, 10}, {4, 10.5}};
  PathFollower follower(path, ControllerConfig{});
  EXPECT_EQ(follower.num_legs(), 2);
  EXPECT_NEAR(follower.length_m(), 9.0 + std::hypot(8.0, 0.5), 1e-6);
  const DriveResult r = Drive(path, {3, 10, 0});
  ASSERT_TRUE(r.done);
  EXPECT_LE((r.pose.head<2>() - path.back()).norm(), 0.16);
  EXPECT_EQ(r.collisions, 0u);
}

TEST(PathFollowerTest, StartsFacingAwayFromThePath) {
  const std::vector<Eigen::Vector2d> path = {{10, 10}, {16, 10}};
  const DriveResult r = Drive(path, {10, 10, M_PI});
  ASSERT_TRUE(r.done);
  EXPECT_LE((r.pose.head<2>() - path.back()).norm(), 0.16);
}

TEST(PathFollowerTest, SpeedStaysInRangeAndSlowsForTurns) {
  PathFollower follower({{0, 0}, {10, 0}}, ControllerConfig{});
  const Command straight = follower.Update({0, 0, 0});
  EXPECT_NEAR(straight.v_mps, 0.8, 1e-9);
  EXPECT_NEAR(straight.w_radps, 0.0, 1e-9);
  PathFollower follower2({{0, 0}, {10, 0}}, ControllerConfig{});
  const Command turning = follower2.Update({0, 0, 0.6});  // heading 0.6 rad off
  EXPECT_LT(turning.v_mps, 0.8);
  EXPECT_GE(turning.v_mps, 0.3);
  EXPECT_LT(turning.w_radps, 0.0);  // steer right, back to the path
}

TEST(PathFollowerTest, BadInputThrows) {
  EXPECT_THROW(PathFollower({}, ControllerConfig{}), common::Error);
  ControllerConfig c;
  c.min_speed_mps = 2.0;
  EXPECT_THROW(PathFollower({{0, 0}}, c), common::Error);
}

}  // namespace
}  // namespace navfeat::sim::robot
