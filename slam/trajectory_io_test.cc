#include "slam/trajectory_io.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace navfeat::slam {
namespace {

TEST(TrajectoryIoTest, RoundTrips) {
  const std::vector<TrajectoryPoint> t = {{1.5, Pose2(1, 2, 0.5), true},
                                          {2.25, Pose2(-3, 4.125, -1), false}};
  const std::string text = FormatTrajectory(t);
  EXPECT_NE(text.find("1.500000 1.000000 2.000000 0.500000 1\n"), std::string::npos);
  const std::vector<TrajectoryPoint> r = ParseTrajectory(text, "t.txt");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[1].pose.y_m, 4.125);
  EXPECT_FALSE(r[1].keyframe);
}

TEST(TrajectoryIoTest, BadLineNamesFileAndLine) {
  try {
    ParseTrajectory("# c\n1 2 3 4 1\n5 6 x 8 0\n", "traj.txt");
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("traj.txt: line 3: expected a number, got 'x'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ParseRelations("1 2 3\n", "r.txt"), common::Error);
}

TEST(TrajectoryIoTest, RelationErrors) {
  // Straight line; relations say 1 m per second, the estimate covers 1.1 m and turns 0.1.
  const std::vector<TrajectoryPoint> t = {{0.0, Pose2(0, 0, 0), true},
                                          {1.0, Pose2(1.1, 0, 0.1), true},
                                          {2.0, Pose2(2.1, 0, 0.1), true}};
  const std::vector<Relation> rel =
      ParseRelations("0 1 1 0 0 0 0 0\n1.0001 2 1 0 0 0 0 0\n5 6 1 0 0 0 0 0\n", "r.txt");
  const RelationStats s = EvaluateRelations(t, rel, 0.001);
  EXPECT_EQ(s.relations, 3);
  EXPECT_EQ(s.used, 2);  // t = 5, 6 are not in the trajectory
  // Relation 1: error (0.1, 0, 0.1); relation 2: estimated step (cos .1 ... ) in frame 1.
  const Pose2 e2 = Pose2(1, 0, 0).Inverse() * Pose2(1.1, 0, 0.1).Between(Pose2(2.1, 0, 0.1));
  const double t2 = e2.translation().norm();
  EXPECT_NEAR(s.trans_mean_m, (0.1 + t2) / 2, 1e-9);
  EXPECT_NEAR(s.trans_std_m, std::abs(0.1 - t2) / 2, 1e-9);
  EXPECT_NEAR(s.rot_mean_rad, 0.05, 1e-9);
  EXPECT_NEAR(s.rot_std_rad, 0.05, 1e-9);
  // Two errors: the median (nearest rank) is the smaller, p90 and max the larger.
  EXPECT_NEAR(s.trans_median_m, std::min(0.1, t2), 1e-9);
  EXPECT_NEAR(s.trans_p90_m, std::max(0.1, t2), 1e-9);
  EXPECT_NEAR(s.trans_max_m, std::max(0.1, t2), 1e-9);
  EXPECT_NEAR(s.rot_median_rad, 0.0, 1e-9);
  EXPECT_NEAR(s.rot_max_rad, 0.1, 1e-9);
  // Both relations span (nearly) 1 s: with a 1 s cut the first is long, the second short.
  EXPECT_EQ(s.short_used, 1);
  EXPECT_NEAR(s.short_trans_mean_m, t2, 1e-9);
  EXPECT_NEAR(s.long_trans_mean_m, 0.1, 1e-9);
  EXPECT_NEAR(s.long_rot_mean_rad, 0.1, 1e-9);
}

}  // namespace
}  // namespace navfeat::slam
