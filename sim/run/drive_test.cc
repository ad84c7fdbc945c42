#include "sim/run/drive.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "common/error.h"
#include "common/map/labels.h"
#include "common/map/map_io.h"
#include "sim/plan/waypoints.h"
#include "sim/run/test_building.h"
#include "sim/run/trajectory.h"

namespace navfeat::sim::run {
namespace {

namespace fs = std::filesystem;

class DriveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("navfeat_drive_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    options_.map_path = WriteTestBuilding(dir_ / "maps");
    options_.labels_path = (dir_ / "maps" / "labels.yaml").string();
    options_.seed = 5;
    options_.trajectory = (dir_ / "w.yaml").string();
    plan::Waypoints w;
    w.points_m = {{2.0, 2.0}, {12.0, 2.0}};
    plan::SaveWaypoints(w, options_.trajectory);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  RunOptions options_;
};

// The drive is the world, route and simulator the three users built by hand before: the same
// door states as a World made from the same seed, the route PlanTrajectory gives, and the
// simulator's frames from that seed.
TEST_F(DriveTest, IsTheWorldRouteAndSimulatorOfItsSeed) {
  Drive drive = StartDrive(options_);
  world::World world(common::map::LoadMap(options_.map_path),
                     common::map::LoadLabels(options_.labels_path), options_.world, options_.seed);
  const plan::PlannedPath path =
      PlanTrajectory(world, options_.trajectory, EffectivePlanOptions(options_), options_.map_path);
  ASSERT_EQ(drive.path.points_m.size(), path.points_m.size());
  for (size_t i = 0; i < path.points_m.size(); ++i) {
    EXPECT_EQ(drive.path.points_m[i], path.points_m[i]) << i;
  }
  const world::World& w = drive.simulator->world();
  ASSERT_EQ(w.doors().size(), world.doors().size());
  ASSERT_GT(w.doors().size(), 0u);
  for (size_t i = 0; i < w.doors().size(); ++i) {
    EXPECT_EQ(w.doors()[i].open, world.doors()[i].open) << i;
    EXPECT_EQ(w.doors()[i].angle_deg, world.doors()[i].angle_deg) << i;
  }
  Simulator by_hand(std::move(world), path.points_m, path.start_yaw_rad, options_.sim,
                    options_.seed);
  for (int k = 0; k < 50; ++k) {
    const Frame a = drive.simulator->Step(), b = by_hand.Step();
    ASSERT_EQ(a.true_pose, b.true_pose) << k;
    ASSERT_EQ(a.odom_pose, b.odom_pose) << k;
    ASSERT_EQ(a.scan.ranges_m, b.scan.ranges_m) << k;
  }
}

TEST_F(DriveTest, WithoutLabelsThereAreNoDoors) {
  options_.labels_path.clear();
  const Drive drive = StartDrive(options_);
  EXPECT_TRUE(drive.simulator->world().doors().empty());
  EXPECT_TRUE(drive.simulator->world().labels().features.empty());
}

TEST_F(DriveTest, BadInputNamesTheFile) {
  options_.map_path = (dir_ / "missing.yaml").string();
  try {
    StartDrive(options_);
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.yaml"), std::string::npos) << e.what();
  }
  options_.map_path = (dir_ / "maps" / "building.yaml").string();
  options_.sim.rate_hz = 0.0;
  EXPECT_THROW(StartDrive(options_), common::Error);
}

}  // namespace
}  // namespace navfeat::sim::run
