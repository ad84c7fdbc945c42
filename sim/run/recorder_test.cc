#include "sim/run/recorder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/map/labels.h"
#include "sim/plan/waypoints.h"
#include "sim/run/test_building.h"
#include "slam/log/carmen.h"

namespace navfeat::sim::run {
namespace {

namespace fs = std::filesystem;

class RecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("navfeat_recorder_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    map_ = WriteTestBuilding(dir_ / "maps");
  }
  void TearDown() override { fs::remove_all(dir_); }

  RunOptions Options(uint64_t seed) const {
    RunOptions o;
    o.map_path = map_;
    o.labels_path = (dir_ / "maps" / "labels.yaml").string();
    o.seed = seed;
    // A short path keeps the test quick.
    o.trajectory = (dir_ / "w.yaml").string();
    plan::Waypoints w;
    w.points_m = {{2.0, 2.0}, {12.0, 2.0}};
    plan::SaveWaypoints(w, o.trajectory);
    return o;
  }

  fs::path dir_;
  std::string map_;
};

TEST_F(RecorderTest, SameSeedGivesIdenticalBytes) {
  const RunSummary a = RecordRun(Options(11), (dir_ / "a").string());
  RecordRun(Options(11), (dir_ / "b").string());
  RecordRun(Options(12), (dir_ / "c").string());
  for (const char* f : {kLogFile, kSidecarFile, kRunLabelsFile, kTrajectoryFile}) {
    EXPECT_EQ(common::ReadFile((dir_ / "a" / f).string()),
              common::ReadFile((dir_ / "b" / f).string()))
        << f;
  }
  EXPECT_NE(common::ReadFile((dir_ / "a" / kLogFile).string()),
            common::ReadFile((dir_ / "c" / kLogFile).string()));
  EXPECT_GT(a.frames, 100);
  EXPECT_EQ(a.collisions, 0);
  EXPECT_EQ(a.doors, 1);
}

TEST_F(RecorderTest, LogSidecarAndLabelsAgree) {
  const RunSummary s = RecordRun(Options(5), (dir_ / "r").string());
  const slam::log::CarmenLog carmen = slam::log::ReadCarmenLog((dir_ / "r" / kLogFile).string());
  const auto lasers = carmen.Lasers("FLASER");
  ASSERT_EQ(static_cast<int>(lasers.size()), s.frames);
  EXPECT_EQ(lasers[0]->ranges_m.size(), 541u);
  EXPECT_NEAR(lasers[0]->angle_min_rad, -0.75 * M_PI, 1e-9);

  const auto j = nlohmann::json::parse(common::ReadFile((dir_ / "r" / kSidecarFile).string()));
  EXPECT_EQ(j["format"], "navfeat-run");
  EXPECT_EQ(j["map"], "../maps/building.yaml");
  ASSERT_EQ(static_cast<int>(j["frames"].size()), s.frames);
  for (int i : {0, s.frames / 2, s.frames - 1}) {
    const auto& f = j["frames"][i];
    EXPECT_DOUBLE_EQ(f["t"].get<double>(), lasers[i]->stamp.ipc_timestamp_s);
    // The log's poses are the sidecar's odometry (to the log's 6 decimals).
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(f["odom"][k].get<double>(), lasers[i]->odom_pose[k], 1e-6);
      EXPECT_NEAR(f["odom"][k].get<double>(), lasers[i]->laser_pose[k], 1e-6);
    }
  }
  // The run's labels follow its door state.
  ASSERT_EQ(j["doors"].size(), 1u);
  const bool open = j["doors"][0]["open"].get<bool>();
  const common::map::MapLabels labels =
      common::map::LoadLabels((dir_ / "r" / kRunLabelsFile).string());
  ASSERT_EQ(labels.features.size(), 1u);
  EXPECT_EQ(labels.features[0].cls,
            open ? common::map::FeatureClass::kOpenRoom : common::map::FeatureClass::kClosedRoom);
  EXPECT_EQ(labels.map, "../maps/building.yaml");
  // Label coverage: the room's doorway (10, 3.1) lies 1.1 m from the driven corridor.
  EXPECT_EQ(s.labels.labels, 1);
  EXPECT_EQ(s.labels.seen, 1);
  EXPECT_EQ(j["summary"]["labels"]["seen"], 1);
  EXPECT_NEAR(j["config"]["plan"]["passage_radius_m"].get<double>(), 0.435, 1e-12);
  // The trajectory file plans again.
  EXPECT_GE(plan::LoadWaypoints((dir_ / "r" / kTrajectoryFile).string()).points_m.size(), 10u);
}

TEST_F(RecorderTest, AWaypointInAWallIsReportedWithTheFile) {
  RunOptions o = Options(1);
  plan::Waypoints w;
  w.points_m = {{2.0, 2.0}, {2.0, 5.0}};
  plan::SaveWaypoints(w, o.trajectory);
  try {
    RecordRun(o, (dir_ / "bad").string());
    FAIL() << "expected an error";
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              o.trajectory + ": waypoints[1] (2, 5): inside a wall (cell (20, 50) is occupied)");
  }
  EXPECT_FALSE(fs::exists(dir_ / "bad" / kLogFile));
}

TEST(RecorderOptionsTest, RadiiFollowTheRobotsFootprint) {
  RunOptions o;  // the Husky: 0.99 x 0.67 m
  plan::PlanOptions p = EffectivePlanOptions(o);
  EXPECT_NEAR(p.footprint_radius_m, std::hypot(0.495, 0.335) + 0.05, 1e-12);
  EXPECT_NEAR(p.passage_radius_m, 0.435, 1e-12);  // half-width + 0.1 m
  o.sim.robot.width_m = 0.5;
  EXPECT_NEAR(EffectivePlanOptions(o).passage_radius_m, 0.35, 1e-12);
  o.plan.passage_radius_m = 0.0;  // given: kept (0 = no joining)
  o.plan.footprint_radius_m = 0.3;
  p = EffectivePlanOptions(o);
  EXPECT_EQ(p.passage_radius_m, 0.0);
  EXPECT_EQ(p.footprint_radius_m, 0.3);
}

}  // namespace
}  // namespace navfeat::sim::run
