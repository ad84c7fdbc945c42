#include "infer/describe.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace navfeat::infer {
namespace {

constexpr FeatureClass kClosed = FeatureClass::kClosedRoom;
constexpr FeatureClass kOpen = FeatureClass::kOpenRoom;
constexpr FeatureClass kCorridor = FeatureClass::kCorridor;

// A robot away from the origin and not axis-aligned, so frame mistakes show.
const Pose2 kRobot(3, -2, 0.7);

// A stable feature (5 frames, class unchanged since t = 0) at range_m, bearing q_deg.
TrackedFeature At(int id, FeatureClass cls, double range_m, double q_deg) {
  TrackedFeature f;
  f.id = id;
  f.cls = cls;
  const double q = q_deg * M_PI / 180.0;
  f.position_m = kRobot.Apply({range_m * std::cos(q), range_m * std::sin(q)});
  f.num_frames = 5;
  f.class_since_s = 0.0;
  return f;
}

std::vector<std::string> Texts(const std::vector<Sentence>& s) {
  std::vector<std::string> out;
  for (const Sentence& x : s) out.push_back(x.text);
  return out;
}

TEST(DescribeTest, BearingIsPositiveToTheLeft) {
  EXPECT_NEAR(BearingDeg(kRobot, At(1, kClosed, 2, 75).position_m), 75.0, 1e-9);
  EXPECT_NEAR(BearingDeg(kRobot, At(1, kClosed, 2, -75).position_m), -75.0, 1e-9);
  // Robot at the origin facing +y: world (-1, 0) is on its left.
  EXPECT_NEAR(BearingDeg(Pose2(0, 0, M_PI / 2), {-1, 0}), 90.0, 1e-9);
}

TEST(DescribeTest, DirectionBoundaries) {
  const DescribeOptions o;
  EXPECT_EQ(DirectionOf(0.0, o), Direction::kFront);
  EXPECT_EQ(DirectionOf(29.9, o), Direction::kFront);
  EXPECT_EQ(DirectionOf(-29.9, o), Direction::kFront);
  EXPECT_EQ(DirectionOf(30.0, o), std::nullopt);
  EXPECT_EQ(DirectionOf(30.1, o), std::nullopt);
  EXPECT_EQ(DirectionOf(-30.1, o), std::nullopt);
  EXPECT_EQ(DirectionOf(49.9, o), std::nullopt);
  EXPECT_EQ(DirectionOf(50.0, o), std::nullopt);
  EXPECT_EQ(DirectionOf(50.1, o), Direction::kLeft);
  EXPECT_EQ(DirectionOf(119.9, o), Direction::kLeft);
  EXPECT_EQ(DirectionOf(120.0, o), std::nullopt);
  EXPECT_EQ(DirectionOf(120.1, o), std::nullopt);
  EXPECT_EQ(DirectionOf(-49.9, o), std::nullopt);
  EXPECT_EQ(DirectionOf(-50.1, o), Direction::kRight);
  EXPECT_EQ(DirectionOf(-119.9, o), Direction::kRight);
  EXPECT_EQ(DirectionOf(-120.1, o), std::nullopt);
  EXPECT_EQ(DirectionOf(180.0, o), std::nullopt);
}

TEST(DescribeTest, AnglesThroughTheDescriber) {
  const std::vector<std::pair<double, std::string>> cases = {{29.9, "corridor in front"},
                                                             {30.1, ""},
                                                             {50.1, "corridor on the left"},
                                                             {119.9, "corridor on the left"},
                                                             {120.1, ""},
                                                             {-29.9, "corridor in front"},
                                                             {-30.1, ""},
                                                             {-50.1, "corridor on the right"},
                                                             {-119.9, "corridor on the right"},
                                                             {-120.1, ""}};
  for (const auto& [q, text] : cases) {
    Describer d;
    const auto s = d.Update(1.0, kRobot, {At(7, kCorridor, 3.0, q)});
    if (text.empty()) {
      EXPECT_TRUE(s.empty()) << q;
    } else {
      ASSERT_EQ(s.size(), 1u) << q;
      EXPECT_EQ(s[0].text, text) << q;
      EXPECT_EQ(s[0].feature_ids, std::vector<int>{7});
    }
  }
}

TEST(DescribeTest, FiveMetreLimit) {
  Describer d;
  EXPECT_TRUE(d.Update(1.0, kRobot, {At(1, kOpen, 5.01, 80)}).empty());
  // Approaching: announced once within 5 m.
  EXPECT_EQ(Texts(d.Update(2.0, kRobot, {At(1, kOpen, 4.99, 80)})),
            std::vector<std::string>{"open-room on the left"});
  DescribeOptions o;
  o.range_m = 3.0;
  Describer near(o);
  EXPECT_TRUE(near.Update(1.0, kRobot, {At(1, kOpen, 3.5, 0)}).empty());
}

TEST(DescribeTest, GroupsByClassWithPlurals) {
  Describer d;
  const auto s = d.Update(4.0, kRobot,
                          {At(3, kCorridor, 2, 90), At(1, kCorridor, 2, -90),
                           At(2, kClosed, 3, -60), At(4, kOpen, 1, 40)});  // 40°: a gap
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].text, "closed-room on the right");
  EXPECT_EQ(s[0].cls, kClosed);
  EXPECT_EQ(s[0].feature_ids, std::vector<int>{2});
  EXPECT_EQ(s[1].text, "corridors on the left and right");
  EXPECT_EQ(s[1].feature_ids, (std::vector<int>{1, 3}));
  EXPECT_EQ(s[1].time_s, 4.0);
  EXPECT_EQ(FormatSentence(s[1]), "[4.00 s] corridors on the left and right");
  EXPECT_EQ(FormatSentence(s[1], 1.5), "[2.50 s] corridors on the left and right");
}

TEST(DescribeTest, Phrases) {
  using D = Direction;
  EXPECT_EQ(Phrase(kCorridor, 1, {D::kFront}), "corridor in front");
  EXPECT_EQ(Phrase(kCorridor, 2, {D::kLeft, D::kLeft}), "corridors on the left");
  EXPECT_EQ(Phrase(kOpen, 2, {D::kRight, D::kLeft}), "open-rooms on the left and right");
  EXPECT_EQ(Phrase(kClosed, 2, {D::kFront, D::kLeft}), "closed-rooms on the left and in front");
  EXPECT_EQ(Phrase(kClosed, 2, {D::kRight, D::kFront}), "closed-rooms in front and on the right");
  EXPECT_EQ(Phrase(kOpen, 3, {D::kRight, D::kFront, D::kLeft}),
            "open-rooms on the left, in front and on the right");
}

TEST(DescribeTest, AnnouncesOnceAndAgainOnClassChange) {
  Describer d;
  TrackedFeature f = At(5, kClosed, 2, 90);
  EXPECT_EQ(Texts(d.Update(1.0, kRobot, {f})), std::vector<std::string>{"closed-room on the left"});
  EXPECT_TRUE(d.Update(1.1, kRobot, {f}).empty());
  // Moving to the front does not re-announce it.
  EXPECT_TRUE(d.Update(1.2, kRobot, {At(5, kClosed, 2, 0)}).empty());
  // The class changes at 2.0 s: announced again once it has held for 0.5 s.
  f.cls = kOpen;
  f.class_since_s = 2.0;
  EXPECT_TRUE(d.Update(2.4, kRobot, {f}).empty());
  EXPECT_EQ(Texts(d.Update(2.5, kRobot, {f})), std::vector<std::string>{"open-room on the left"});
  EXPECT_TRUE(d.Update(3.0, kRobot, {f}).empty());
  // Back to the announced-before class of an earlier announcement still counts as a change.
  f.cls = kClosed;
  f.class_since_s = 3.0;
  EXPECT_EQ(Texts(d.Update(4.0, kRobot, {f})), std::vector<std::string>{"closed-room on the left"});
}

TEST(DescribeTest, StableAfterMinFrames) {
  Describer d;
  TrackedFeature f = At(1, kCorridor, 2, 0);
  f.num_frames = 2;
  EXPECT_TRUE(d.Update(1.0, kRobot, {f}).empty());
  f.num_frames = 3;
  EXPECT_EQ(Texts(d.Update(1.1, kRobot, {f})), std::vector<std::string>{"corridor in front"});
  // A feature in a gap while it becomes stable is announced when it comes into a direction.
  TrackedFeature g = At(2, kOpen, 2, 40);
  EXPECT_TRUE(d.Update(2.0, kRobot, {g}).empty());
  g = At(2, kOpen, 2, 60);
  EXPECT_EQ(Texts(d.Update(2.1, kRobot, {g})), std::vector<std::string>{"open-room on the left"});
}

TEST(DescribeTest, RejectsInconsistentOptions) {
  DescribeOptions o;
  o.side_min_deg = 20;  // below front_max_deg: the ranges would overlap
  EXPECT_THROW(Describer{o}, common::Error);
  o = {};
  o.min_frames = 0;
  EXPECT_THROW(Describer{o}, common::Error);
}

}  // namespace
}  // namespace navfeat::infer
