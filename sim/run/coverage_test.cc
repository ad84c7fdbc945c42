#include "sim/run/coverage.h"

#include <gtest/gtest.h>

namespace navfeat::sim::run {
namespace {

common::map::Feature At(double x, double y) {
  common::map::Feature f;
  f.position_m = {x, y};
  return f;
}

TEST(CoverageTest, DistanceToSegmentUsesTheNearestPoint) {
  const Eigen::Vector2d a(0, 0), b(4, 0);
  EXPECT_DOUBLE_EQ(DistanceToSegmentM({2, 3}, a, b), 3.0);   // beside the segment
  EXPECT_DOUBLE_EQ(DistanceToSegmentM({7, 4}, a, b), 5.0);   // beyond b: to b
  EXPECT_DOUBLE_EQ(DistanceToSegmentM({-3, 4}, a, a), 5.0);  // degenerate: a point
}

TEST(CoverageTest, CountsLabelsWithinTheRadiusPerSplit) {
  common::map::MapLabels labels;
  // The trajectory runs along y = 0 from x = 0 to 10, then up to (10, 5).
  labels.features = {At(5, 4),     // 4 m beside the first segment: seen (<=)
                     At(5, -4.5),  // 4.5 m: not seen
                     At(14, 5),    // 4 m right of the end point: seen
                     At(-3, 0),    // 3 m behind the start: seen
                     At(20, 20)};  // far: not seen
  // Test region: x >= 4.5 below y = 2 (holds the first two labels); the rest is train.
  labels.regions.push_back(
      {common::map::Split::kTest, {{4.5, -10}, {30, -10}, {30, 4.5}, {4.5, 4.5}}});
  labels.whole_map = common::map::Split::kTrain;
  const LabelCoverage c = LabelsNearTrajectory(labels, {{0, 0}, {10, 0}, {10, 5}});
  EXPECT_EQ(c.labels, 5);
  EXPECT_EQ(c.seen, 3);
  EXPECT_EQ(c.split_labels, (std::array<int, 3>{3, 0, 2}));
  EXPECT_EQ(c.split_seen, (std::array<int, 3>{2, 0, 1}));
}

TEST(CoverageTest, OnePointTrajectoryIsADiscNoneSeesNothing) {
  common::map::MapLabels labels;
  labels.features = {At(3, 0), At(0, 4.01)};
  EXPECT_EQ(LabelsNearTrajectory(labels, {{0, 0}}).seen, 1);
  EXPECT_EQ(LabelsNearTrajectory(labels, {}).seen, 0);
  EXPECT_EQ(LabelsNearTrajectory(labels, {{0, 0}}, 5.0).seen, 2);
  // No split regions, no whole-map split: only the totals count.
  EXPECT_EQ(LabelsNearTrajectory(labels, {{0, 0}}).split_labels, (std::array<int, 3>{0, 0, 0}));
}

}  // namespace
}  // namespace navfeat::sim::run
