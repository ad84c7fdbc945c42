#include "slam/slam.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "slam/testing_world.h"

namespace navfeat::slam {
namespace {

struct RunErrors {
  double return_m;  // position error where the loop closes (back at the start)
  double final_m;   // at the end, 6 m further along the first (featureless) side
  double max_m;     // worst position error along the loop
  double mean_m;
  SlamStats stats;
};

// Drives the loop once with drifting odometry and returns the SLAM's errors (the SLAM
// frame starts at the first odometry pose = the true start, so they compare directly).
RunErrors DriveLoop(Options options, double noise_m, uint64_t seed) {
  const common::map::OccupancyGrid world = testing::LoopBuilding();
  const std::vector<Pose2> truth = testing::LoopPath(0.2, 1, 6.0);
  common::Rng rng(seed);
  const std::vector<Pose2> odo = testing::DriftingOdometry(truth, 0.03, 0.01, 0.005, 0.002, &rng);
  Slam slam(options);
  for (size_t i = 0; i < truth.size(); ++i) {
    slam.AddScan(testing::MakeScan(world, truth[i], odo[i], 0.1 * i, 271, 1.5 * M_PI,
                                   options.match_range_m, noise_m, &rng));
  }
  slam.Flush();
  RunErrors e{0, 0, 0, 0, slam.stats()};
  const std::vector<TrajectoryPoint> traj = slam.Trajectory();
  for (size_t i = 0; i < truth.size(); ++i) {
    const double d = (traj[i].pose.translation() - truth[i].translation()).norm();
    e.max_m = std::max(e.max_m, d);
    e.mean_m += d / truth.size();
    // The second pass of the start pose (the first is scan 0).
    if (i > truth.size() / 2 && (truth[i].translation() - truth[0].translation()).norm() < 1e-9) {
      e.return_m = d;
    }
  }
  e.final_m = (traj.back().pose.translation() - truth.back().translation()).norm();
  return e;
}

Options ShortRangeOptions() {
  Options o;
  // A 6 m range keeps the long sides of the loop featureless for the matcher, so the
  // front end must lean on the (drifting) odometry there, as in a long real corridor.
  o.match_range_m = 6.0;
  o.insert_range_m = 6.0;
  o.no_return_range_m = 6.0;  // the test sensor reports 6 m for no return
  o.update_distance_m = 0.5;
  o.update_angle_rad = 0.3;
  o.loop_search_radius_m = 6.0;
  return o;
}

TEST(SlamTest, LoopStaysNearTruthAndClosureReducesError) {
  Options with = ShortRangeOptions();
  Options without = with;
  without.loop_closure = false;
  const RunErrors a = DriveLoop(with, 0.01, 7);
  const RunErrors b = DriveLoop(without, 0.01, 7);
  std::printf(
      "with closures: at the start %.3f m, final %.3f m, mean %.3f, max %.3f, closures %d, "
      "degenerate %d\n",
      a.return_m, a.final_m, a.mean_m, a.max_m, a.stats.loop_closures, a.stats.degenerate_matches);
  std::printf("without: at the start %.3f m, final %.3f m, mean %.3f, max %.3f, degenerate %d\n",
              b.return_m, b.final_m, b.mean_m, b.max_m, b.stats.degenerate_matches);
  EXPECT_GT(a.stats.loop_closures, 0);
  EXPECT_EQ(b.stats.loop_closures, 0);
  // Where the loop closes the closures must pull the estimate back to the truth.
  EXPECT_LT(a.return_m, 0.10);
  EXPECT_LT(a.return_m, 0.5 * b.return_m);
  EXPECT_LT(a.max_m, 1.0);  // the drift before the loop closes
  // The last 6 m run along a side that is featureless for the matcher: there only the
  // odometry (3 % scale error) speaks along it, so the error may grow by that much.
  EXPECT_LT(a.final_m, a.return_m + 0.04 * 6.0);
}

TEST(SlamTest, SurvivesBadReadingsAndOdometryJump) {
  const common::map::OccupancyGrid world = testing::LoopBuilding();
  const std::vector<Pose2> truth = testing::LoopPath(0.2);
  common::Rng rng(3);
  Options options;
  Slam slam(options);
  Pose2 jump;
  for (size_t i = 0; i < 120; ++i) {
    Scan s = testing::MakeScan(world, truth[i], jump * truth[i], 0.1 * i, 271, 1.5 * M_PI, 30.0,
                               0.0, &rng);
    s.ranges_m[0] = std::nan("");
    s.ranges_m[1] = INFINITY;
    s.ranges_m[2] = 0.0;
    s.ranges_m[3] = -1.0;
    s.ranges_m[4] = 81.91;                      // no return
    if (i == 60) jump = Pose2(3.0, -2.0, 1.0);  // the odometry teleports once
    if (i == 90) std::fill(s.ranges_m.begin(), s.ranges_m.end(), std::nan(""));
    slam.AddScan(s);
  }
  const SlamStats& st = slam.stats();
  EXPECT_EQ(st.odometry_jumps, 1);
  EXPECT_EQ(st.empty_scans, 1);
  EXPECT_EQ(st.dropped_readings, 119 * 5 + 271);
  EXPECT_FALSE(slam.warnings().empty());
  const Pose2 p = slam.pose();
  // Perfect odometry apart from the jump: within 0.1 m after 24 m (lattice bias included).
  EXPECT_LT((p.translation() - truth[119].translation()).norm(), 0.1);
  EXPECT_LT(std::abs(NormalizeAngle(p.yaw_rad - truth[119].yaw_rad)), 0.01);
}

// The classic failure: in a long featureless corridor the match can slide along it.
// The estimate must keep to the odometry there (no worse than it along the corridor),
// stay exact across it, and say so (counter and warning).
TEST(SlamTest, FeaturelessCorridorFollowsOdometryAlongIt) {
  common::map::MapInfo info;
  info.resolution_m = 0.05;
  common::map::OccupancyGrid world(1280, 60, info, common::map::kFree);  // 64 x 3 m
  testing::FillBox(&world, 0, 0, 64, 0.2);
  testing::FillBox(&world, 0, 2.8, 64, 3.0);
  testing::FillBox(&world, 0, 0, 0.2, 3.0);
  testing::FillBox(&world, 63.8, 0, 64, 3.0);
  std::vector<Pose2> truth;
  for (int i = 0; i <= 200; ++i) truth.push_back(Pose2(2.0 + 0.2 * i, 1.5, 0.0));
  common::Rng rng(11);
  // 5 % too long: after 40 m the odometry is 2 m ahead.
  const std::vector<Pose2> odo = testing::DriftingOdometry(truth, 0.05, 0.0, 0.002, 0.001, &rng);
  Options o;
  o.match_range_m = o.insert_range_m = o.no_return_range_m = 6.0;  // the ends stay unseen
  Slam slam(o);
  for (size_t i = 0; i < truth.size(); ++i) {
    slam.AddScan(
        testing::MakeScan(world, truth[i], odo[i], 0.1 * i, 271, 1.5 * M_PI, 6.0, 0.01, &rng));
  }
  slam.Flush();
  const Pose2 p = slam.Trajectory().back().pose;
  const double odo_along = std::abs(odo.back().x_m - truth.back().x_m);
  std::printf("along: slam %.3f m, odometry %.3f m; across %.3f m; degenerate %d\n",
              std::abs(p.x_m - truth.back().x_m), odo_along, p.y_m - truth.back().y_m,
              slam.stats().degenerate_matches);
  EXPECT_GT(slam.stats().degenerate_matches, 100);
  EXPECT_LT(std::abs(p.x_m - truth.back().x_m), odo_along + 0.3);
  EXPECT_GT(odo_along, 1.5);  // the test is meaningful: the odometry did drift
  EXPECT_LT(std::abs(p.y_m - truth.back().y_m), 0.05);
  EXPECT_LT(std::abs(NormalizeAngle(p.yaw_rad)), 0.01);
  bool warned = false;
  for (const std::string& w : slam.warnings()) warned |= w.find("featureless") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(SlamTest, MapLagsUntilTheMotionThreshold) {
  const common::map::OccupancyGrid world = testing::LoopBuilding();
  const std::vector<Pose2> truth = testing::LoopPath(0.2);
  common::Rng rng(5);
  Options options;
  // 0.9 m: the scans are 0.2 m apart, the estimate may be a few cm short of 1 m.
  options.update_distance_m = 0.9;
  Slam slam(options);
  int updates = 0;
  for (size_t i = 0; i < 21; ++i) {  // 4 m straight ahead
    const AddScanResult r = slam.AddScan(
        testing::MakeScan(world, truth[i], truth[i], 0.1 * i, 271, 1.5 * M_PI, 30.0, 0.0, &rng));
    updates += r.map_updated;
  }
  EXPECT_EQ(updates, 5);  // scans 0, 5, 10, 15, 20
  EXPECT_EQ(slam.stats().keyframes, 5);
}

TEST(SlamTest, WorldFromMapUndoesTheOdometryFrame) {
  Slam slam;
  Scan s;
  s.odometry = Pose2(10.0, 5.0, M_PI / 2);
  s.ranges_m = {1.0};
  s.angles_rad = {0.0};
  slam.AddScan(s);
  const Pose2 w = slam.WorldFromMap(Pose2(1.0, 2.0, 0.0)) * slam.pose();
  EXPECT_NEAR(w.x_m, 1.0, 1e-12);
  EXPECT_NEAR(w.y_m, 2.0, 1e-12);
  EXPECT_NEAR(w.yaw_rad, 0.0, 1e-12);
}

TEST(SlamTest, RejectsMismatchedScan) {
  Slam slam;
  Scan s;
  s.ranges_m = {1.0, 2.0};
  s.angles_rad = {0.0};
  EXPECT_THROW(slam.AddScan(s), common::Error);
}

}  // namespace
}  // namespace navfeat::slam
