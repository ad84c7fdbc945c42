#include "slam/scan_matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "slam/testing_world.h"

namespace navfeat::slam {
namespace {

// Map of the building from a few exact scans at known poses.
LogOddsGrid MapFrom(const common::map::OccupancyGrid& world, const std::vector<Pose2>& poses,
                    double range_m) {
  LogOddsOptions lo;
  lo.with_field = true;
  LogOddsGrid grid(lo);
  common::Rng rng(1);
  for (const Pose2& p : poses) {
    const Scan s = testing::MakeScan(world, p, p, 0, 271, 1.5 * M_PI, range_m, 0.0, &rng);
    std::vector<Beam> beams;
    for (size_t i = 0; i < s.ranges_m.size(); ++i) {
      const bool hit = s.ranges_m[i] < range_m;
      beams.push_back({p.Apply(s.ranges_m[i] * Eigen::Vector2d(std::cos(s.angles_rad[i]),
                                                               std::sin(s.angles_rad[i]))),
                       hit});
    }
    grid.InsertScan(p.translation(), beams);
  }
  return grid;
}

std::vector<Eigen::Vector2d> Points(const common::map::OccupancyGrid& world, const Pose2& p,
                                    double range_m) {
  common::Rng rng(2);
  const Scan s = testing::MakeScan(world, p, p, 0, 271, 1.5 * M_PI, range_m, 0.0, &rng);
  std::vector<Eigen::Vector2d> pts;
  for (size_t i = 0; i < s.ranges_m.size(); ++i) {
    if (s.ranges_m[i] < range_m) {
      pts.push_back(s.ranges_m[i] *
                    Eigen::Vector2d(std::cos(s.angles_rad[i]), std::sin(s.angles_rad[i])));
    }
  }
  return pts;
}

TEST(ScanMatcherTest, RecoversAnOffsetPoseInACorner) {
  const common::map::OccupancyGrid world = testing::LoopBuilding();
  const Pose2 truth(2.0, 2.0, 0.3);
  const LogOddsGrid grid = MapFrom(world, {Pose2(1.8, 1.7, 0.0), Pose2(2.2, 2.1, 1.0)}, 30.0);
  const std::vector<Eigen::Vector2d> pts = Points(world, truth, 30.0);
  const MatchResult r = MatchScan(grid, pts, Pose2(2.15, 1.9, 0.36), MatchOptions());
  std::printf("pose %.4f %.4f %.4f score %.3f search %.3f\n", r.pose.x_m, r.pose.y_m,
              r.pose.yaw_rad, r.score, r.search_score);
  EXPECT_TRUE(r.ok);
  EXPECT_FALSE(r.degenerate);
  // Walls on the cell lattice put every hit at the same sub-cell offset: a bias of up to
  // half a cell (0.025 m) is inherent in the map, not the matcher.
  EXPECT_NEAR(r.pose.x_m, truth.x_m, 0.03);
  EXPECT_NEAR(r.pose.y_m, truth.y_m, 0.03);
  EXPECT_NEAR(r.pose.yaw_rad, truth.yaw_rad, 0.003);
}

TEST(ScanMatcherTest, CorridorIsDegenerateAndKeepsTheSeedAlongIt) {
  const common::map::OccupancyGrid world = testing::LoopBuilding();
  // Mid-corridor on the bottom side with a 4 m range: two parallel walls only.
  const Pose2 truth(12.0, 1.6, 0.0);
  const LogOddsGrid grid = MapFrom(world, {Pose2(11.0, 1.6, 0.0), Pose2(12.5, 1.6, 0.0)}, 4.0);
  const std::vector<Eigen::Vector2d> pts = Points(world, truth, 4.0);
  const Pose2 seed(12.2, 1.5, 0.02);
  const MatchResult r = MatchScan(grid, pts, seed, MatchOptions());
  std::printf("pose %.4f %.4f %.4f score %.3f H %g %g %g\n", r.pose.x_m, r.pose.y_m, r.pose.yaw_rad,
              r.score, r.hessian(0, 0), r.hessian(1, 1), r.hessian(0, 1));
  std::printf("ratio %g\n", r.normal_ratio);
  EXPECT_TRUE(r.ok);
  EXPECT_TRUE(r.degenerate);
  EXPECT_NEAR(std::abs(r.weak_direction.x()), 1.0, 0.05);
  EXPECT_NEAR(r.pose.x_m, seed.x_m, 0.01);   // along the corridor: the seed's value
  EXPECT_NEAR(r.pose.y_m, truth.y_m, 0.03);  // across it: matched
  EXPECT_NEAR(r.pose.yaw_rad, truth.yaw_rad, 0.006);
}

TEST(ScanMatcherTest, EmptyMapFails) {
  LogOddsOptions lo;
  lo.with_field = true;
  LogOddsGrid grid(lo);
  const MatchResult r = MatchScan(grid, {{1.0, 0.0}}, Pose2(), MatchOptions());
  EXPECT_FALSE(r.ok);
}

}  // namespace
}  // namespace navfeat::slam
