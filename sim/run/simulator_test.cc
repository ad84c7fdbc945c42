#include "sim/run/simulator.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "sim/run/test_building.h"
#include "sim/run/trajectory.h"

namespace navfeat::sim::run {
namespace {

world::World Building(uint64_t seed) {
  return world::World(TestBuildingGrid(), TestBuildingLabels("building.yaml"), {}, seed);
}

std::vector<Frame> RunAll(uint64_t seed, const std::vector<Eigen::Vector2d>& path, double yaw) {
  Simulator sim(Building(seed), path, yaw, SimConfig{}, seed);
  std::vector<Frame> frames;
  do {
    frames.push_back(sim.Step());
  } while (!sim.done());
  return frames;
}

TEST(SimulatorTest, DrivesTheCorridorRouteToItsEnd) {
  const world::World world = Building(5);
  const plan::PlannedPath path = PlanTrajectory(world, "every-edge", {0.435}, "building");
  // The corridor is one edge between two dead ends, driven there and back.
  EXPECT_EQ(path.route_edges, 1);
  EXPECT_EQ(path.route_steps, 2);
  Simulator sim(Building(5), path.points_m, path.start_yaw_rad, SimConfig{}, 5);
  Frame f = sim.Step();
  EXPECT_EQ(f.index, 0);
  EXPECT_EQ(f.time_s, 0.0);
  EXPECT_EQ(f.true_pose, f.odom_pose);  // odometry starts at the true start pose
  EXPECT_EQ(f.scan.ranges_m.size(), 541u);
  int n = 1;
  double max_v = 0.0;
  while (!sim.done()) {
    f = sim.Step();
    ++n;
    EXPECT_DOUBLE_EQ(f.time_s, f.index / 10.0);
    max_v = std::max(max_v, f.v_mps);
  }
  EXPECT_EQ(f.index + 1, n);
  EXPECT_LE((f.true_pose.head<2>() - path.points_m.back()).norm(), 0.2);
  EXPECT_EQ(f.num_collisions, 0);
  EXPECT_GT(max_v, 0.7);
  EXPECT_LE(max_v, 0.8 + 1e-9);
  // ~36 m at up to 0.8 m/s with two turns on the spot.
  EXPECT_GT(f.time_s, 40.0);
  EXPECT_LT(f.time_s, 80.0);
  EXPECT_GT((f.odom_pose - f.true_pose).norm(), 1e-4);  // the odometry drifted
  EXPECT_NEAR(sim.distance_m(), path.length_m, 1.5);
}

TEST(SimulatorTest, SameSeedSameFramesOtherSeedOtherNoise) {
  const std::vector<Eigen::Vector2d> path = {{2.0, 2.0}, {6.0, 2.0}};
  const std::vector<Frame> a = RunAll(3, path, 0.0), b = RunAll(3, path, 0.0),
                           c = RunAll(4, path, 0.0);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].true_pose, b[i].true_pose);
    EXPECT_EQ(a[i].odom_pose, b[i].odom_pose);
    EXPECT_EQ(a[i].scan.ranges_m, b[i].scan.ranges_m);
    EXPECT_EQ(a[i].gyro_yaw_rate_radps, b[i].gyro_yaw_rate_radps);
  }
  EXPECT_NE(a.back().odom_pose, c.back().odom_pose);
}

TEST(SimulatorTest, AStuckRobotIsAnError) {
  // A path straight through the corridor's end wall: the robot pushes against it.
  SimConfig config;
  config.stall_timeout_s = 5.0;
  Simulator sim(Building(1), {{19.0, 2.0}, {24.0, 2.0}}, 0.0, config, 1);
  EXPECT_THROW(
      {
        while (!sim.done()) sim.Step();
      },
      common::Error);
  EXPECT_GE(sim.collisions().size(), 1u);
}

// The test corridor with a 0.2 m pillar whose corner the straight path's robot hooks
// (0.67 m wide on y = 2, its left side at y = 2.335; the pillar spans y in [2.3, 2.5]).
world::World PillarBuilding() {
  common::map::OccupancyGrid grid = TestBuildingGrid();
  for (int iy = 23; iy < 25; ++iy) {
    for (int ix = 60; ix < 62; ++ix) grid.at(ix, iy) = common::map::kOccupied;
  }
  return world::World(grid, TestBuildingLabels("building.yaml"), {}, 1);
}

TEST(SimulatorTest, AHookedRobotBacksOffAndGoesOn) {
  const std::vector<Eigen::Vector2d> path = {{2.0, 2.0}, {12.0, 2.0}};
  auto drive = [&](double recovery_after_s, int* recoveries) {
    SimConfig config;
    config.stall_timeout_s = 30.0;
    config.recovery_after_s = recovery_after_s;
    Simulator sim(PillarBuilding(), path, 0.0, config, 1);
    try {
      while (!sim.done()) sim.Step();
    } catch (const common::Error& e) {
      *recoveries = sim.num_recoveries();
      return std::string(e.what());
    }
    *recoveries = sim.num_recoveries();
    return std::string("done");
  };
  int without = -1, with = -1;
  const std::string stuck = drive(0.0, &without);
  EXPECT_NE(stuck.find("the robot is stuck"), std::string::npos) << stuck;
  EXPECT_NE(stuck.find("0 recoveries"), std::string::npos) << stuck;
  EXPECT_EQ(without, 0);
  EXPECT_EQ(drive(3.0, &with), "done");
  EXPECT_GE(with, 1);
}

TEST(SimulatorTest, BadConfigIsRejected) {
  SimConfig config;
  config.rate_hz = 0.0;
  EXPECT_THROW(Simulator(Building(1), {{2.0, 2.0}}, 0.0, config, 1), common::Error);
  config = SimConfig();
  config.recovery_s = 0.0;
  EXPECT_THROW(Simulator(Building(1), {{2.0, 2.0}}, 0.0, config, 1), common::Error);
}

}  // namespace
}  // namespace navfeat::sim::run
