#include "infer/tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <numeric>

#include "common/error.h"

namespace navfeat::infer {
namespace {

constexpr FeatureClass kClosed = FeatureClass::kClosedRoom;
constexpr FeatureClass kOpen = FeatureClass::kOpenRoom;

// A detection in the robot frame with P(class) = probs; its own class is the argmax.
dataset::Detection Det(double x_m, double y_m, std::array<float, 3> probs = {0.9f, 0.05f, 0.05f}) {
  dataset::Detection d;
  d.class_probability = probs;
  const int best = static_cast<int>(std::max_element(probs.begin(), probs.end()) - probs.begin());
  d.cls = static_cast<FeatureClass>(best);
  d.probability = probs[best];
  d.position_m = {x_m, y_m};
  return d;
}

const Pose2 kOrigin(0, 0, 0);

// The paper's tracker: every track reported from its first detection. The clustering, id,
// finality and lifetime tests below use it, so that each frame's effect shows at once.
TrackerOptions Paper() {
  TrackerOptions o;
  o.support = TrackSupport::Paper();
  o.link = TrackLink::Paper();
  return o;
}

TEST(FieldOfViewTest, CropSquareAndFanBoundaries) {
  const FieldOfView view;
  const Pose2 robot(10, 5, M_PI / 2);  // facing +y: robot x = world +y, robot y = world -x
  auto at = [&](double x, double y) { return robot.Apply({x, y}); };
  EXPECT_TRUE(InFieldOfView(view, robot, at(3.99, 0)));
  EXPECT_FALSE(InFieldOfView(view, robot, at(4.01, 0)));
  EXPECT_TRUE(InFieldOfView(view, robot, at(0, -3.99)));
  EXPECT_FALSE(InFieldOfView(view, robot, at(0, -4.01)));
  const double r = 2.0;
  auto polar = [&](double deg) {
    return at(r * std::cos(deg * M_PI / 180), r * std::sin(deg * M_PI / 180));
  };
  EXPECT_TRUE(InFieldOfView(view, robot, polar(134.9)));
  EXPECT_FALSE(InFieldOfView(view, robot, polar(135.1)));
  EXPECT_TRUE(InFieldOfView(view, robot, polar(-134.9)));
  EXPECT_FALSE(InFieldOfView(view, robot, polar(180)));
  FieldOfView short_view;
  short_view.max_range_m = 1.5;
  EXPECT_FALSE(InFieldOfView(short_view, robot, polar(0)));
}

TEST(TrackerTest, ClusterRadiusJoinsAt099AndSplitsAt101) {
  Tracker join(Paper());
  EXPECT_EQ(join.Update(0, kOrigin, {Det(1, 0), Det(1.99, 0)}).size(), 1u);
  EXPECT_EQ(join.features()[0].num_points, 2);
  Tracker apart(Paper());
  EXPECT_EQ(apart.Update(0, kOrigin, {Det(1, 0), Det(2.01, 0)}).size(), 2u);
  // Diagonal links: 0.99 m joins, 1.018 m does not.
  Tracker diagonal(Paper());
  EXPECT_EQ(diagonal.Update(0, kOrigin, {Det(1, 0), Det(1.7, 0.7)}).size(), 1u);
  Tracker diagonal_apart(Paper());
  EXPECT_EQ(diagonal_apart.Update(0, kOrigin, {Det(1, 0), Det(1.72, 0.72)}).size(), 2u);
  // Across frames too.
  Tracker frames(Paper());
  frames.Update(0, kOrigin, {Det(1, 0)});
  EXPECT_EQ(frames.Update(1, kOrigin, {Det(1, 0.99)}).size(), 1u);
  EXPECT_EQ(frames.Update(2, kOrigin, {Det(1, -1.01)}).size(), 2u);
}

TEST(TrackerTest, SingleLinkageChainsAndIgnoresOrder) {
  // 0.9 m links chain three points 1.8 m apart end to end; a fourth point stays alone.
  const std::vector<dataset::Detection> a = {Det(1, 0), Det(1.9, 0), Det(2.8, 0), Det(1, 3)};
  const std::vector<dataset::Detection> b = {a[3], a[2], a[0], a[1]};
  Tracker ta(Paper()), tb(Paper());
  const auto fa = ta.Update(0, kOrigin, a);
  const auto fb = tb.Update(0, kOrigin, b);
  ASSERT_EQ(fa.size(), 2u);
  ASSERT_EQ(fb.size(), 2u);
  auto sizes = [](std::vector<TrackedFeature> f) {
    std::vector<int> n;
    for (const auto& x : f) n.push_back(x.num_points);
    std::sort(n.begin(), n.end());
    return n;
  };
  EXPECT_EQ(sizes(fa), (std::vector<int>{1, 3}));
  EXPECT_EQ(sizes(fb), (std::vector<int>{1, 3}));
  // Ids follow the earliest point: the chain in `a`, the lone point in `b`.
  EXPECT_EQ(fa[0].num_points, 3);
  EXPECT_EQ(fb[0].num_points, 1);
}

// Two corridor mouths 1.2 m apart, each seen as 6 points within 0.1 m, joined by single
// linkage (0.6 m) through two scattered points between them: one feature without the mode
// split. With corridor-modes=0.4 the mean shift climbs to the two mouths; each scattered
// point stalls on a mode of its own, too light to stand (under a quarter of the heaviest),
// and joins the nearest mouth: two features.
TEST(TrackLinkTest, ModeSplitSeparatesChainedCorridorMouths) {
  const std::array<float, 3> corr = {0.05f, 0.05f, 0.9f};
  std::vector<dataset::Detection> dets;
  for (double x0 : {2.0, 3.2}) {
    for (const auto& [dx, dy] : std::vector<std::pair<double, double>>{
             {0, 0}, {0.1, 0}, {-0.1, 0}, {0, 0.1}, {0, -0.1}, {0.05, 0.05}}) {
      dets.push_back(Det(x0 + dx, dy, corr));
    }
  }
  dets.push_back(Det(2.45, 0.0, corr));
  dets.push_back(Det(2.8, 0.05, corr));
  TrackerOptions o = Paper();
  o.link = ParseTrackLink("corridor=0.6+cross=0.5");
  Tracker chained(o);
  EXPECT_EQ(chained.Update(0, kOrigin, dets).size(), 1u);

  o.link = ParseTrackLink("corridor=0.6+cross=0.5+corridor-modes=0.4");
  Tracker split(o);
  const std::vector<TrackedFeature> f = split.Update(0, kOrigin, dets);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].num_points, 7);  // the mouth at 2.0 and the point at 2.45
  EXPECT_EQ(f[1].num_points, 7);  // the mouth at 3.2 and the point at 2.8
  EXPECT_NEAR(f[0].position_m.x(), (6 * 2.0 + 0.05 + 2.45) / 7, 1e-12);
  EXPECT_NEAR(f[0].position_m.y(), 0.05 / 7, 1e-12);
  EXPECT_NEAR(f[1].position_m.x(), (6 * 3.2 + 0.05 + 2.8) / 7, 1e-12);
  EXPECT_EQ(f[0].cls, FeatureClass::kCorridor);

  // A compact cluster (every point within the radius of the mean) is never split, and the
  // other classes are left alone.
  Tracker compact(o);
  EXPECT_EQ(compact.Update(0, kOrigin, {Det(2.0, 0.0, corr), Det(2.3, 0.0, corr)}).size(), 1u);
  Tracker doors(o);
  EXPECT_EQ(doors.Update(0, kOrigin, {Det(2.0, 0.0), Det(2.6, 0.0), Det(3.2, 0.0)}).size(), 1u);
}

TEST(TrackLinkTest, ModeSplitTextForms) {
  const TrackLink l = ParseTrackLink("corridor=0.6+cross=0.5+corridor-modes=0.4");
  EXPECT_EQ(l.mode_m, (std::array<double, 3>{0.0, 0.0, 0.4}));
  EXPECT_EQ(TrackLinkName(l), "closed=1+open=1+corridor=0.6+cross=0.5+corridor-modes=0.4");
  EXPECT_EQ(ParseTrackLink(TrackLinkName(l)), l);
  EXPECT_EQ(TrackLinkName(ParseTrackLink("closed-modes=0.3")), "closed-modes=0.3");
  for (const char* bad : {"corridor-modes=0", "corridor-modes=-1", "modes=0.4",
                          "corridor-modes=0.4+corridor-modes=0.5"}) {
    EXPECT_THROW(ParseTrackLink(bad), common::Error) << bad;
  }
}

TEST(TrackerTest, StoresDetectionsInTheGlobalFrame) {
  Tracker t(Paper());
  // Robot at (10, 5) facing +y: 2 m ahead is world (10, 7), 1 m left is world (9, 5).
  const auto f = t.Update(0, Pose2(10, 5, M_PI / 2), {Det(2, 0), Det(0, 1)});
  ASSERT_EQ(f.size(), 2u);
  EXPECT_NEAR(f[0].position_m.x(), 10.0, 1e-12);
  EXPECT_NEAR(f[0].position_m.y(), 7.0, 1e-12);
  EXPECT_NEAR(f[1].position_m.x(), 9.0, 1e-12);
  EXPECT_NEAR(f[1].position_m.y(), 5.0, 1e-12);
}

TEST(TrackerTest, AveragesClassesOverFrames) {
  Tracker t(Paper());
  EXPECT_EQ(t.Update(0, kOrigin, {Det(1.0, 0.0, {0.6f, 0.3f, 0.1f})}).at(0).cls, kClosed);
  // Means (0.35, 0.40, 0.15): the open-room wins, at its own point only.
  const auto f = t.Update(1, kOrigin, {Det(1.4, 0.2, {0.1f, 0.5f, 0.2f})});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].cls, kOpen);
  EXPECT_NEAR(f[0].class_probability[0], 0.35, 1e-6);
  EXPECT_NEAR(f[0].class_probability[1], 0.40, 1e-6);
  EXPECT_NEAR(f[0].class_probability[2], 0.15, 1e-6);
  EXPECT_NEAR(f[0].position_m.x(), 1.4, 1e-12);
  EXPECT_NEAR(f[0].position_m.y(), 0.2, 1e-12);
  EXPECT_EQ(f[0].num_frames, 2);
  EXPECT_EQ(f[0].class_since_s, 1.0);
  // A third, corridor-leaning frame does not change the winner.
  EXPECT_EQ(t.Update(2, kOrigin, {Det(1.2, 0.1, {0.1f, 0.3f, 0.6f})}).at(0).cls, kOpen);
  EXPECT_EQ(t.features()[0].class_since_s, 1.0);
}

TEST(TrackerTest, ClassIsTheBestMeanProbabilityAndPositionTheMeanOfItsPoints) {
  Tracker t(Paper());
  const auto f = t.Update(0, kOrigin,
                          {Det(1.0, 0.0, {0.6f, 0.3f, 0.1f}), Det(1.4, 0.2, {0.1f, 0.5f, 0.2f}),
                           Det(1.6, 0.4, {0.2f, 0.6f, 0.1f})});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].cls, kOpen);  // means (0.3, 0.4667, 0.1333)
  EXPECT_NEAR(f[0].class_probability[0], 0.3, 1e-6);
  EXPECT_NEAR(f[0].class_probability[1], 1.4 / 3, 1e-6);
  EXPECT_NEAR(f[0].class_probability[2], 0.4 / 3, 1e-6);
  // The closed-room point at (1, 0) does not pull the position.
  EXPECT_NEAR(f[0].position_m.x(), 1.5, 1e-12);
  EXPECT_NEAR(f[0].position_m.y(), 0.3, 1e-12);
  EXPECT_EQ(f[0].num_frames, 1);
}

TEST(TrackerTest, WinnerWithoutItsOwnPointsUsesProbabilityWeights) {
  Tracker t(Paper());
  // Means (0.275, 0.45, 0.275): open-room wins though neither point is an open-room.
  const auto f = t.Update(
      0, kOrigin, {Det(1.0, 0.0, {0.5f, 0.45f, 0.05f}), Det(1.5, 0.0, {0.05f, 0.45f, 0.5f})});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].cls, kOpen);
  EXPECT_NEAR(f[0].position_m.x(), 1.25, 1e-6);
}

TEST(TrackerTest, PointsLiveThirtySeconds) {
  Tracker t(Paper());
  t.Update(0, kOrigin, {Det(1, 0, {0.9f, 0.05f, 0.05f})});
  t.Update(10, kOrigin, {Det(1.2, 0, {0.05f, 0.9f, 0.05f}), Det(1.3, 0, {0.05f, 0.8f, 0.15f})});
  EXPECT_EQ(t.Update(29.9, kOrigin, {}).at(0).num_points, 3);
  // At 30 s the first point is gone; the two open-room points remain.
  const auto f = t.Update(30.0, kOrigin, {});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].num_points, 2);
  EXPECT_EQ(f[0].cls, kOpen);
  EXPECT_EQ(f[0].class_since_s, 10.0);  // open since the second frame
  EXPECT_EQ(t.Update(39.9, kOrigin, {}).size(), 1u);
  EXPECT_TRUE(t.Update(40.0, kOrigin, {}).empty());
  EXPECT_EQ(t.num_points(), 0u);
  EXPECT_TRUE(t.Map().empty());  // never left the view: dropped, not archived
}

TEST(TrackerTest, LifetimeIsConfigurable) {
  TrackerOptions o = Paper();
  o.lifetime_s = 5;
  Tracker t(o);
  t.Update(0, kOrigin, {Det(1, 0)});
  EXPECT_EQ(t.Update(4.9, kOrigin, {}).size(), 1u);
  EXPECT_TRUE(t.Update(5.0, kOrigin, {}).empty());
}

TEST(TrackerTest, IdsAreStableAcrossFramesAndDetectionOrder) {
  Tracker t(Paper());
  const auto f1 = t.Update(0, kOrigin, {Det(1, 0), Det(1, 3)});
  ASSERT_EQ(f1.size(), 2u);
  EXPECT_EQ(f1[0].id, 1);
  EXPECT_EQ(f1[1].id, 2);
  // Next frame lists them the other way round and adds a third feature.
  const auto f2 = t.Update(1, kOrigin, {Det(1, -2.5), Det(1.1, 3), Det(1.1, 0)});
  ASSERT_EQ(f2.size(), 3u);
  EXPECT_EQ(f2[0].id, 1);
  EXPECT_NEAR(f2[0].position_m.y(), 0.0, 1e-12);
  EXPECT_EQ(f2[0].num_frames, 2);
  EXPECT_EQ(f2[1].id, 2);
  EXPECT_NEAR(f2[1].position_m.y(), 3.0, 1e-12);
  EXPECT_EQ(f2[2].id, 3);
  EXPECT_NEAR(f2[2].position_m.y(), -2.5, 1e-12);
  EXPECT_EQ(f2[2].first_seen_s, 1.0);
}

TEST(TrackerTest, MergeKeepsTheOldestId) {
  Tracker t(Paper());
  t.Update(0, kOrigin, {Det(1, 0), Det(1, 1.8)});
  // A point 0.9 m from both bridges the two clusters.
  const auto f = t.Update(1, kOrigin, {Det(1, 0.9)});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].id, 1);
  EXPECT_EQ(f[0].num_points, 3);
  EXPECT_EQ(f[0].first_seen_s, 0.0);
  ASSERT_EQ(t.Map().size(), 1u);
}

TEST(TrackerTest, SplitLeavesTheIdWithTheLargerPart) {
  Tracker t(Paper());
  t.Update(0, kOrigin, {Det(1, 0), Det(1, 0.9)});
  t.Update(10, kOrigin, {Det(1, 1.8), Det(1, 1.85)});
  EXPECT_EQ(t.Update(20, kOrigin, {Det(1.05, 0)}).size(), 1u);
  // At 30 s the bridge (1, 0.9) expires: {(1, 1.8), (1, 1.85)} keeps id 1, (1.05, 0) gets 2.
  const auto f = t.Update(30, kOrigin, {});
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].id, 1);
  EXPECT_EQ(f[0].num_points, 2);
  EXPECT_NEAR(f[0].position_m.y(), 1.825, 1e-12);
  EXPECT_EQ(f[0].first_seen_s, 0.0);
  EXPECT_EQ(f[1].id, 2);
  EXPECT_NEAR(f[1].position_m.x(), 1.05, 1e-12);
  EXPECT_EQ(f[1].first_seen_s, 30.0);
}

TEST(TrackerTest, FinalOnceOutOfViewFrozenThenArchived) {
  Tracker t(Paper());
  t.Update(0, kOrigin, {Det(2, 0)});
  auto f = t.Update(10, kOrigin, {Det(2, 0.5)});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_TRUE(f[0].in_view);
  EXPECT_FALSE(f[0].final);
  // Driving on to x = 6: the feature is 4 m behind, out of the fan.
  f = t.Update(11, Pose2(6, 0, 0), {});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_FALSE(f[0].in_view);
  EXPECT_TRUE(f[0].final);
  EXPECT_NEAR(f[0].position_m.y(), 0.25, 1e-12);
  // The first point expires; the final estimate stays the one of the moment it left.
  f = t.Update(30, Pose2(6, 0, 0), {});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].num_points, 2);
  EXPECT_NEAR(f[0].position_m.y(), 0.25, 1e-12);
  // All points gone: archived in the map.
  EXPECT_TRUE(t.Update(40, Pose2(6, 0, 0), {}).empty());
  const auto map = t.Map();
  ASSERT_EQ(map.size(), 1u);
  EXPECT_EQ(map[0].id, 1);
  EXPECT_TRUE(map[0].final);
  EXPECT_NEAR(map[0].position_m.x(), 2.0, 1e-12);
  EXPECT_NEAR(map[0].position_m.y(), 0.25, 1e-12);
  // A revisit near the archived feature gets its id back.
  f = t.Update(50, kOrigin, {Det(2.1, 0.2)});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].id, 1);
  EXPECT_EQ(f[0].first_seen_s, 0.0);
  EXPECT_FALSE(f[0].final);
  EXPECT_EQ(t.Map().size(), 1u);
}

TEST(TrackerTest, BackInViewIsLiveAgain) {
  Tracker t(Paper());
  t.Update(0, kOrigin, {Det(2, 0)});
  EXPECT_TRUE(t.Update(1, Pose2(0, 0, M_PI), {}).at(0).final);  // turned around
  const auto f = t.Update(2, kOrigin, {Det(2, 0.4)});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_FALSE(f[0].final);
  EXPECT_EQ(f[0].num_points, 2);
  EXPECT_NEAR(f[0].position_m.y(), 0.2, 1e-12);
}

TEST(TrackerTest, GlobalFrameCorrectionMovesEverything) {
  Tracker t(Paper());
  t.Update(0, kOrigin, {Det(2, 0)});
  t.ApplyCorrection(Pose2(1, 0, M_PI / 2));  // new = R(90°) old + (1, 0)
  EXPECT_NEAR(t.features()[0].position_m.x(), 1.0, 1e-12);
  EXPECT_NEAR(t.features()[0].position_m.y(), 2.0, 1e-12);
  // The stored point moved too: a detection at the corrected place joins it.
  const auto f = t.Update(1, Pose2(1, 0, M_PI / 2), {Det(2.5, 0)});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0].position_m.y(), 2.25, 1e-12);
}

TEST(TrackerTest, RejectsBadInput) {
  Tracker t;
  t.Update(5, kOrigin, {});
  EXPECT_THROW(t.Update(4.9, kOrigin, {}), common::Error);
  EXPECT_THROW(t.Update(6, kOrigin, {Det(NAN, 0)}), common::Error);
  TrackerOptions o;
  o.link.same_class_m[1] = 0;
  EXPECT_THROW(Tracker{o}, common::Error);
  o = {};
  o.link.cross_class_m = 1.5;  // longer than the same-class links
  EXPECT_THROW(Tracker{o}, common::Error);
  o = {};
  o.lifetime_s = -1;
  EXPECT_THROW(Tracker{o}, common::Error);
}

// --- Class-aware linking. ---

constexpr FeatureClass kCorridor = FeatureClass::kCorridor;
const std::array<float, 3> kOpenP = {0.05f, 0.9f, 0.05f};
const std::array<float, 3> kCorridorP = {0.05f, 0.05f, 0.9f};

TrackerOptions Linked(const std::string& link) {
  TrackerOptions o = Paper();
  o.link = ParseTrackLink(link);
  return o;
}

TEST(TrackLinkTest, PaperLinksAnyClassesWithinOneMetre) {
  Tracker t(Paper());
  EXPECT_EQ(t.Update(0, kOrigin, {Det(1, 0), Det(1.9, 0, kOpenP)}).size(), 1u);
}

TEST(TrackLinkTest, CrossClassLinkKeepsADoorBesideACorridorMouthApart) {
  // A closed door and a corridor mouth 0.9 m apart: one feature under the paper's rule, two
  // when different classes link only within 0.5 m.
  Tracker t(Linked("cross=0.5"));
  const auto& f = t.Update(0, kOrigin, {Det(1, 0), Det(1.9, 0, kCorridorP)});
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].cls, kClosed);
  EXPECT_EQ(f[1].cls, kCorridor);
  // A misclassified detection of the door within 0.5 m still joins it.
  Tracker u(Linked("cross=0.5"));
  const auto& g = u.Update(0, kOrigin, {Det(1, 0), Det(1.1, 0), Det(1.45, 0, kOpenP)});
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].cls, kClosed);
  EXPECT_EQ(g[0].num_points, 3);
  // "class": points of different classes never link, however close.
  Tracker v(Linked("class"));
  EXPECT_EQ(v.Update(0, kOrigin, {Det(1, 0), Det(1.01, 0, kOpenP)}).size(), 2u);
}

TEST(TrackLinkTest, PerClassLengthSeparatesTheMouthsOfAT) {
  // Two corridor mouths 0.8 m apart (mouths of a T are 1.1-1.6 m apart; detections scatter).
  Tracker paper(Paper());
  EXPECT_EQ(paper.Update(0, kOrigin, {Det(1, 0, kCorridorP), Det(1.8, 0, kCorridorP)}).size(), 1u);
  Tracker t(Linked("corridor=0.6+cross=0.5"));
  EXPECT_EQ(t.Update(0, kOrigin, {Det(1, 0, kCorridorP), Det(1.8, 0, kCorridorP)}).size(), 2u);
  // The other classes keep 1 m; exactly the length joins.
  Tracker u(Linked("corridor=0.6+cross=0.5"));
  EXPECT_EQ(u.Update(0, kOrigin, {Det(1, 0, kOpenP), Det(1.8, 0, kOpenP)}).size(), 1u);
  Tracker w(Linked("corridor=0.5+cross=0.5"));
  EXPECT_EQ(w.Update(0, kOrigin, {Det(1, 0, kCorridorP), Det(1.5, 0, kCorridorP)}).size(), 1u);
}

// Brute force: union-find over every pair under the link rule, against the tracker's
// linear-time clustering, on random clouds of mixed classes (cluster sizes compared).
TEST(TrackLinkTest, MatchesBruteForceOnRandomClouds) {
  const std::array<std::string, 4> links = {"paper", "cross=0.4", "class+corridor=0.7",
                                            "same=0.8+cross=0.3"};
  const std::array<std::array<float, 3>, 3> probs = {{{0.9f, 0.05f, 0.05f}, kOpenP, kCorridorP}};
  uint64_t state = 12345;
  const auto next = [&] {  // a fixed LCG: the same clouds everywhere
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (const std::string& text : links) {
    const TrackLink link = ParseTrackLink(text);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<dataset::Detection> dets;
      for (int i = 0; i < 60; ++i) {
        dets.push_back(Det(next() * 6 - 3, next() * 6 - 3, probs[static_cast<int>(next() * 3)]));
      }
      std::vector<int> parent(dets.size());
      std::iota(parent.begin(), parent.end(), 0);
      const std::function<int(int)> find = [&](int i) {
        return parent[i] == i ? i : parent[i] = find(parent[i]);
      };
      for (size_t i = 0; i < dets.size(); ++i) {
        for (size_t j = i + 1; j < dets.size(); ++j) {
          const double r = dets[i].cls == dets[j].cls
                               ? link.same_class_m[static_cast<int>(dets[i].cls)]
                               : link.cross_class_m;
          if ((dets[i].position_m - dets[j].position_m).norm() <= r) {
            parent[find(static_cast<int>(i))] = find(static_cast<int>(j));
          }
        }
      }
      std::map<int, int> size_of_root;
      for (size_t i = 0; i < dets.size(); ++i) ++size_of_root[find(static_cast<int>(i))];
      std::vector<int> expected;
      for (const auto& [root, n] : size_of_root) expected.push_back(n);
      TrackerOptions o = Paper();
      o.link = link;
      o.view.half_extent_m = 10;
      o.view.fan_half_angle_rad = M_PI;
      Tracker t(o);
      std::vector<int> got;
      for (const TrackedFeature& f : t.Update(0, kOrigin, dets)) got.push_back(f.num_points);
      std::sort(expected.begin(), expected.end());
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, expected) << text << ", trial " << trial;
    }
  }
}

TEST(TrackLinkTest, DefaultIsClassAware) {
  EXPECT_EQ(TrackerOptions().link, TrackLink::Default());
  EXPECT_EQ(TrackLinkName(TrackLink::Default()),
            "closed=1+open=1+corridor=0.6+cross=0.5+corridor-modes=0.5");
}

TEST(TrackLinkTest, ParsesAndNamesLinks) {
  EXPECT_EQ(ParseTrackLink("paper"), TrackLink::Paper());
  EXPECT_EQ(TrackLinkName(TrackLink::Paper()), "paper");
  EXPECT_EQ(TrackLinkName(ParseTrackLink("class")), "cross=0");
  EXPECT_EQ(TrackLinkName(ParseTrackLink("same=1")), "paper");
  EXPECT_EQ(TrackLinkName(ParseTrackLink("cross=0.5+same=0.8")), "same=0.8+cross=0.5");
  const TrackLink t = ParseTrackLink("class+corridor=0.6");
  EXPECT_EQ(t.same_class_m, (std::array<double, 3>{1.0, 1.0, 0.6}));
  EXPECT_EQ(t.cross_class_m, 0.0);
  EXPECT_EQ(TrackLinkName(t), "closed=1+open=1+corridor=0.6+cross=0");
  EXPECT_EQ(ParseTrackLink(TrackLinkName(t)), t);
  // An unnamed cross link follows the shortest same-class length down.
  EXPECT_EQ(ParseTrackLink("same=0.8").cross_class_m, 0.8);
  EXPECT_EQ(ParseTrackLink("corridor=0.6").cross_class_m, 0.6);
  EXPECT_EQ(ParseTrackLink("corridor=0.6+cross=0.5").cross_class_m, 0.5);
  for (const char* bad : {"", "class+", "cross", "cross=-1", "cross=x", "same=0", "open=1.5x",
                          "door=1", "cross=1+cross=0", "class+cross=0.2", "same=1+open=0.5",
                          "corridor=0.5+cross=0.6", "same=inf"}) {
    try {
      ParseTrackLink(bad);
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const common::Error& e) {
      EXPECT_NE(std::string(e.what()).find("track link \"" + std::string(bad) + "\""),
                std::string::npos);
    }
  }
}

// --- Support: only confirmed tracks are reported. ---

TEST(TrackSupportTest, DefaultIsThreeFramesAndPaperIsOneFrame) {
  EXPECT_EQ(TrackerOptions().support, (TrackSupport{3, 0.0}));
  EXPECT_EQ(TrackSupport::Paper(), (TrackSupport{1, 0.0}));
}

TEST(TrackSupportTest, OneFrameFalseDetectionIsNeverReportedByDefault) {
  Tracker t;
  EXPECT_TRUE(t.Update(0, kOrigin, {Det(2, 0)}).empty());
  ASSERT_EQ(t.tentative().size(), 1u);
  EXPECT_EQ(t.tentative()[0].id, 1);
  EXPECT_EQ(t.tentative()[0].num_frames, 1);
  EXPECT_NEAR(t.tentative()[0].support, 0.9, 1e-6);
  EXPECT_FALSE(t.tentative()[0].confirmed);
  // The robot drives on: the track leaves the view (final) unconfirmed, and is dropped, not
  // archived, when its point expires.
  EXPECT_TRUE(t.Update(11, Pose2(6, 0, 0), {}).empty());
  ASSERT_EQ(t.tentative().size(), 1u);
  EXPECT_TRUE(t.tentative()[0].final);
  EXPECT_TRUE(t.Map().empty());
  EXPECT_TRUE(t.Update(30, Pose2(6, 0, 0), {}).empty());
  EXPECT_TRUE(t.tentative().empty());
  EXPECT_TRUE(t.Map().empty());
  EXPECT_EQ(t.num_points(), 0u);
  // A detection there later is a new track (nothing archived to revisit).
  t.Update(40, kOrigin, {Det(2, 0)});
  ASSERT_EQ(t.tentative().size(), 1u);
  EXPECT_EQ(t.tentative()[0].id, 2);
}

TEST(TrackSupportTest, FeatureSeenInThreeFramesIsReported) {
  Tracker t;
  EXPECT_TRUE(t.Update(0, kOrigin, {Det(2, 0)}).empty());
  EXPECT_TRUE(t.Update(0.5, kOrigin, {Det(2, 0.2)}).empty());
  const auto f = t.Update(1.0, kOrigin, {Det(2, 0.4)});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_TRUE(t.tentative().empty());
  EXPECT_EQ(f[0].id, 1);
  EXPECT_TRUE(f[0].confirmed);
  EXPECT_EQ(f[0].num_frames, 3);
  EXPECT_NEAR(f[0].support, 3 * 0.9, 1e-6);
  EXPECT_EQ(f[0].first_seen_s, 0.0);  // the id's creation, not its confirmation
  EXPECT_NEAR(f[0].position_m.x(), 2.0, 1e-12);
  EXPECT_NEAR(f[0].position_m.y(), 0.2, 1e-12);
  // It leaves the view, its points expire: archived in the map, confirmed.
  t.Update(11, Pose2(6, 0, 0), {});
  EXPECT_TRUE(t.Update(31, Pose2(6, 0, 0), {}).empty());
  const auto map = t.Map();
  ASSERT_EQ(map.size(), 1u);
  EXPECT_EQ(map[0].id, 1);
  EXPECT_TRUE(map[0].confirmed);
  EXPECT_TRUE(map[0].final);
  // A revisit gets its id back and is reported at once (confirmed before).
  const auto again = t.Update(50, kOrigin, {Det(2.1, 0.2)});
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].id, 1);
  EXPECT_EQ(again[0].num_frames, 1);
}

TEST(TrackSupportTest, PaperRuleReportsBoth) {
  Tracker t(Paper());
  // A one-frame detection at y = 3 and a feature seen in three frames at y = 0.
  EXPECT_EQ(t.Update(0, kOrigin, {Det(2, 0), Det(2, 3)}).size(), 2u);
  t.Update(0.5, kOrigin, {Det(2, 0.2)});
  const auto f = t.Update(1.0, kOrigin, {Det(2, 0.4)});
  ASSERT_EQ(f.size(), 2u);
  EXPECT_TRUE(t.tentative().empty());
  EXPECT_EQ(f[0].num_frames, 3);
  EXPECT_EQ(f[1].num_frames, 1);
  EXPECT_TRUE(f[1].confirmed);
  t.Update(11, Pose2(6, 0, 0), {});
  t.Update(31, Pose2(6, 0, 0), {});
  ASSERT_EQ(t.Map().size(), 2u);
  // The default rule on the same frames: the three-frame feature only.
  Tracker d;
  d.Update(0, kOrigin, {Det(2, 0), Det(2, 3)});
  d.Update(0.5, kOrigin, {Det(2, 0.2)});
  d.Update(1.0, kOrigin, {Det(2, 0.4)});
  d.Update(11, Pose2(6, 0, 0), {});
  d.Update(31, Pose2(6, 0, 0), {});
  const auto map = d.Map();
  ASSERT_EQ(map.size(), 1u);
  EXPECT_EQ(map[0].id, 1);
  EXPECT_EQ(map[0].num_frames, 3);
}

TEST(TrackSupportTest, MinSupportSumsTheDetectionsProbabilities) {
  TrackerOptions o;
  o.support = {2, 1.0};  // two frames and a summed P(own class) of 1
  Tracker t(o);
  const std::array<float, 3> p = {0.4f, 0.1f, 0.1f};
  t.Update(0, kOrigin, {Det(2, 0, p)});
  EXPECT_TRUE(t.Update(1, kOrigin, {Det(2, 0.1, p)}).empty());  // 2 frames, support 0.8
  EXPECT_NEAR(t.tentative().at(0).support, 0.8, 1e-6);
  const auto f = t.Update(2, kOrigin, {Det(2, 0.2, p)});  // 3 frames, support 1.2
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0].support, 1.2, 1e-6);
  // Support alone: one frame of two detections joined in one cluster is enough.
  o.support = {1, 1.0};
  Tracker one_frame(o);
  EXPECT_EQ(
      one_frame.Update(0, kOrigin, {Det(2, 0, {0.6f, 0.1f, 0.1f}), Det(2, 0.5, {0.6f, 0.1f, 0.1f})})
          .size(),
      1u);
  // Frames alone do not count two detections of one frame twice.
  o.support = {2, 0.0};
  Tracker frames(o);
  EXPECT_TRUE(frames.Update(0, kOrigin, {Det(2, 0), Det(2, 0.5)}).empty());
}

TEST(TrackSupportTest, ConfirmationIsKeptWhenPointsExpire) {
  Tracker t;
  t.Update(0, kOrigin, {Det(2, 0)});
  t.Update(1, kOrigin, {Det(2, 0)});
  t.Update(2, kOrigin, {Det(2, 0)});
  t.Update(29, kOrigin, {Det(2, 0.3)});
  // At 32 s only the point of 29 s is left: one frame, still confirmed.
  const auto f = t.Update(32, kOrigin, {});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].num_frames, 1);
  EXPECT_TRUE(f[0].confirmed);
}

TEST(TrackSupportTest, ConfirmationIsKeptThroughSplits) {
  Tracker t;
  t.Update(0, kOrigin, {Det(1, 0), Det(1, 0.9)});
  t.Update(10, kOrigin, {Det(1, 1.8), Det(1, 1.85)});
  EXPECT_EQ(t.Update(20, kOrigin, {Det(1.05, 0)}).size(), 1u);  // 3 frames: confirmed
  // At 30 s the bridge expires: both parts (one frame each) stay confirmed, the new id too.
  const auto f = t.Update(30, kOrigin, {});
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].id, 1);
  EXPECT_EQ(f[0].num_frames, 1);
  EXPECT_EQ(f[1].id, 2);
  EXPECT_EQ(f[1].num_frames, 1);
  EXPECT_TRUE(t.tentative().empty());
}

TEST(TrackSupportTest, ConfirmationIsKeptThroughMergesIntoAnOlderId) {
  TrackerOptions o;
  o.lifetime_s = 5;
  o.support = {1, 2.5};
  Tracker t(o);
  const std::array<float, 3> weak = {0.3f, 0.05f, 0.05f};
  t.Update(0, kOrigin, {Det(1, 1.8, weak)});  // id 1, support 0.3
  t.Update(1, kOrigin, {Det(1, 0)});          // id 2
  t.Update(1.5, kOrigin, {Det(1, 0)});
  ASSERT_EQ(t.Update(2, kOrigin, {Det(1, 0)}).size(), 1u);  // id 2 confirmed: 2.7
  EXPECT_EQ(t.features()[0].id, 2);
  t.Update(4, kOrigin, {Det(1, 1.8, weak)});  // id 1: 0.6, tentative
  EXPECT_EQ(t.tentative().at(0).id, 1);
  // At 6.6 s the points of 0, 1 and 1.5 s are gone; a bridge joins (1, 1.8) and (1, 0).
  // The merged track keeps the older id 1 and support 0.3 + 0.9 + 0.3 = 1.5 < 2.5, but it
  // holds a point of the confirmed id 2: confirmed.
  const auto f = t.Update(6.6, kOrigin, {Det(1, 0.9, weak)});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].id, 1);
  EXPECT_EQ(f[0].num_points, 3);
  EXPECT_NEAR(f[0].support, 1.5, 1e-6);
  EXPECT_TRUE(t.tentative().empty());
}

TEST(TrackSupportTest, ParsesAndNamesRules) {
  EXPECT_EQ(ParseTrackSupport("paper"), TrackSupport::Paper());
  EXPECT_EQ(ParseTrackSupport("frames=3"), (TrackSupport{3, 0.0}));
  EXPECT_EQ(ParseTrackSupport("support=1.5"), (TrackSupport{1, 1.5}));
  EXPECT_EQ(ParseTrackSupport("frames=2+support=1"), (TrackSupport{2, 1.0}));
  EXPECT_EQ(ParseTrackSupport("support=1+frames=2"), (TrackSupport{2, 1.0}));
  EXPECT_EQ(TrackSupportName(TrackSupport::Paper()), "paper");
  EXPECT_EQ(TrackSupportName({3, 0.0}), "frames=3");
  EXPECT_EQ(TrackSupportName({1, 1.5}), "support=1.5");
  EXPECT_EQ(TrackSupportName({2, 1.0}), "frames=2+support=1");
  EXPECT_EQ(ParseTrackSupport("frames=1"), TrackSupport::Paper());
  for (const char* bad :
       {"", "Paper", "frames", "frames=", "frames=0", "frames=2.5", "frames=x", "support=-1",
        "support=nan", "frames=2+frames=3", "frames=2+", "depth=1"}) {
    EXPECT_THROW(ParseTrackSupport(bad), common::Error) << bad;
  }
  try {
    ParseTrackSupport("frames=0");
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected paper, frames=N"), std::string::npos);
  }
  TrackerOptions o;
  o.support.min_frames = 0;
  EXPECT_THROW(Tracker{o}, common::Error);
  o.support = {1, -0.5};
  EXPECT_THROW(Tracker{o}, common::Error);
}

}  // namespace
}  // namespace navfeat::infer
