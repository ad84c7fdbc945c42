#include "slam/sim_truth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"

namespace navfeat::slam {
namespace {

TEST(SimTruthTest, ParsesFramesAndNamesBadOnes) {
  const auto t = ParseRunTruth(
      R"({"format": "navfeat-run", "frames": [{"t": 0.0, "true": [1, 2, 0.5], "odom": [0, 0, 0]},
                                              {"t": 0.1, "true": [1.5, 2, 0.5]}]})",
      "run.json");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[1].time_s, 0.1);
  EXPECT_EQ(t[1].pose.x_m, 1.5);
  EXPECT_EQ(t[0].pose.yaw_rad, 0.5);
  try {
    ParseRunTruth(R"({"frames": [{"t": 0, "true": [1, 2, 0]}, {"t": 1, "true": [1, 2]}]})",
                  "run.json");
    FAIL() << "expected an error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("run.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("frames[1]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseRunTruth("{\"frames\": []}", "r"), common::Error);
  EXPECT_THROW(ParseRunTruth("{\"frames\": [", "r"), common::Error);
}

TEST(SimTruthTest, AteInTheWorldFrame) {
  // Truth: x = 0, 1, 2 at t = 0, 1, 2. Estimate in a map frame shifted by (10, 0): after
  // world_from_map = (-10, 0, 0) the errors are 0, 0.3, 0.4; the t = 5 point has no truth.
  const std::vector<TrajectoryPoint> truth = {
      {0, Pose2(0, 0, 0), false}, {1, Pose2(1, 0, 0), false}, {2, Pose2(2, 0, 0), false}};
  const std::vector<TrajectoryPoint> est = {{0, Pose2(10, 0, 0), true},
                                            {1, Pose2(11, 0.3, 0), false},
                                            {2, Pose2(12.4, 0, 0), false},
                                            {5, Pose2(0, 0, 0), false}};
  const AteStats a = ComputeAte(est, truth, Pose2(-10, 0, 0));
  EXPECT_EQ(a.matched, 3);
  EXPECT_NEAR(a.mean_m, 0.7 / 3, 1e-9);
  EXPECT_NEAR(a.rms_m, std::sqrt(0.25 / 3), 1e-9);
  EXPECT_NEAR(a.median_m, 0.3, 1e-9);
  EXPECT_NEAR(a.max_m, 0.4, 1e-9);
  EXPECT_NEAR(a.final_m, 0.4, 1e-9);
}

TEST(SimTruthTest, RelationsShortAndRevisits) {
  // A square loop of 1 m sides at 1 m/s, back at the start at t = 4 (0.2 s steps).
  std::vector<TrajectoryPoint> truth;
  for (int i = 0; i <= 20; ++i) {
    const double s = 0.2 * i;
    const int side = std::min(3, static_cast<int>(s));
    const double f = s - side;
    const double xs[] = {f, 1, 1 - f, 0}, ys[] = {0, f, 1, 1 - f};
    truth.push_back({s, Pose2(xs[side], ys[side], side * M_PI / 2), false});
  }
  TruthRelationOptions o;
  o.short_dt_s = 0.4;
  o.loop_min_dt_s = 3.5;
  o.loop_max_dist_m = 0.25;
  o.loop_stride = 5;
  const std::vector<Relation> r = MakeTruthRelations(truth, o);
  // Short: scans 0..18 each with the scan two steps on (19 relations); revisits: scan 0
  // with scan 19 (t = 3.8, 0.2 m away); scans 5, 10, 15 have no partner 3.5 s later.
  ASSERT_EQ(r.size(), 20u);
  EXPECT_NEAR(r[0].t2_s, 0.4, 1e-9);
  EXPECT_NEAR(r[0].delta.x_m, 0.4, 1e-9);
  EXPECT_NEAR(r.back().t1_s, 0.0, 1e-9);
  EXPECT_NEAR(r.back().t2_s, 3.8, 1e-9);
  // The truth scores zero error against its own relations.
  const RelationStats s = EvaluateRelations(truth, r);
  EXPECT_EQ(s.used, 20);
  EXPECT_NEAR(s.trans_max_m, 0.0, 1e-9);
}

}  // namespace
}  // namespace navfeat::slam
