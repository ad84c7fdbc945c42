#include "infer/alignment.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace navfeat::infer {
namespace {

void ExpectPose(const Pose2& got, const Pose2& want) {
  EXPECT_NEAR(got.x_m, want.x_m, 1e-12);
  EXPECT_NEAR(got.y_m, want.y_m, 1e-12);
  EXPECT_NEAR(got.yaw_rad, want.yaw_rad, 1e-12);
}

TEST(LocalAlignmentTest, WithoutDriftEveryPlaceHasTheGlobalAlignment) {
  const Pose2 world_from_map(3, -1, 0.5);
  std::vector<Pose2> slam, truth;
  for (int i = 0; i < 5; ++i) {
    slam.emplace_back(i, 0.5 * i, 0.1 * i);
    truth.push_back(world_from_map * slam.back());
  }
  const LocalAlignment a(slam, truth);
  ExpectPose(a.WorldFromMapAt({2.2, 1.0}), world_from_map);
  ExpectPose(a.MapFromWorldAt({0, 0}), world_from_map.Inverse());
}

TEST(LocalAlignmentTest, EachPlaceTakesItsNearestScan) {
  // The map is exact near the start and 1 m off (in +y) from x = 10 on: a door seen at map
  // (10, 1) stands at world (10, 0).
  const std::vector<Pose2> slam = {{0, 0, 0}, {10, 1, 0}};
  const std::vector<Pose2> truth = {{0, 0, 0}, {10, 0, 0}};
  const LocalAlignment a(slam, truth);
  const Eigen::Vector2d door_world = a.WorldFromMapAt({10.2, 1.5}).Apply({10.2, 1.5});
  EXPECT_NEAR(door_world.x(), 10.2, 1e-12);
  EXPECT_NEAR(door_world.y(), 0.5, 1e-12);
  const Eigen::Vector2d label_map = a.MapFromWorldAt({10.2, 0.5}).Apply({10.2, 0.5});
  EXPECT_NEAR(label_map.x(), 10.2, 1e-12);
  EXPECT_NEAR(label_map.y(), 1.5, 1e-12);
  // Near the start: no offset.
  ExpectPose(a.WorldFromMapAt({1, 0}), Pose2());
  // A rotated pose pair: the robot at world (5, 5) facing +y, its map estimate at (0, 0)
  // facing +x; the point 1 m ahead of it maps to 1 m ahead in the world.
  const LocalAlignment r({{0, 0, 0}}, {{5, 5, M_PI / 2}});
  const Eigen::Vector2d ahead = r.WorldFromMapAt({1, 0}).Apply({1, 0});
  EXPECT_NEAR(ahead.x(), 5, 1e-12);
  EXPECT_NEAR(ahead.y(), 6, 1e-12);
}

TEST(LocalAlignmentTest, RejectsBadInput) {
  EXPECT_THROW(LocalAlignment({}, {}), common::Error);
  EXPECT_THROW(LocalAlignment({Pose2()}, {Pose2(), Pose2()}), common::Error);
  EXPECT_EQ(ParseAlignment("local"), Alignment::kLocal);
  EXPECT_EQ(ParseAlignment("global"), Alignment::kGlobal);
  EXPECT_STREQ(ToString(Alignment::kGlobal), "global");
  try {
    ParseAlignment("world");
    ADD_FAILURE();
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("alignment \"world\": expected local or global"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace navfeat::infer
