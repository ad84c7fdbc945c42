#include "infer/detect.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "dataset/frame_input.h"
#include "infer/test_detectors.h"
#include "sim/run/test_building.h"

namespace navfeat::infer {
namespace {

using common::map::kFree;
using common::map::kOccupied;
using common::map::kUnknown;
using common::map::OccupancyGrid;

OccupancyGrid Grid(int w, int h, double res, int8_t fill, double x0 = 0.0, double y0 = 0.0) {
  common::map::MapInfo info;
  info.resolution_m = res;
  info.origin = {x0, y0, 0.0};
  return OccupancyGrid(w, h, info, fill);
}

// Walls all round a free box [x0, x1) x [y0, y1) in cells.
void Free(OccupancyGrid& g, int x0, int y0, int x1, int y1) {
  for (int iy = y0; iy < y1; ++iy) {
    for (int ix = x0; ix < x1; ++ix) g.at(ix, iy) = kFree;
  }
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const common::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ResampleMap, FinerSourceCountsEachCellOnceOccupiedFirst) {
  // 0.025 m cells, 2 x 2 per 0.05 m cell. Target (0, 0): one occupied -> occupied;
  // (1, 0): 3 free, 1 unknown -> free; (2, 0): 2 free, 2 unknown -> free (ties free);
  // (3, 0): 1 free, 3 unknown -> unknown.
  OccupancyGrid g = Grid(8, 2, 0.025, kUnknown, 1.0, 2.0);
  g.at(1, 1) = kOccupied;
  g.at(0, 0) = g.at(0, 1) = g.at(1, 0) = kFree;
  g.at(2, 0) = g.at(3, 0) = g.at(2, 1) = kFree;
  g.at(4, 0) = g.at(5, 1) = kFree;
  g.at(6, 0) = kFree;
  const OccupancyGrid r = ResampleMap(g);
  ASSERT_EQ(r.width(), 4);
  ASSERT_EQ(r.height(), 1);
  EXPECT_EQ(r.resolution_m(), 0.05);
  EXPECT_EQ(r.info().origin, Eigen::Vector3d(1.0, 2.0, 0.0));
  EXPECT_EQ(r.at(0, 0), kOccupied);
  EXPECT_EQ(r.at(1, 0), kFree);
  EXPECT_EQ(r.at(2, 0), kFree);
  EXPECT_EQ(r.at(3, 0), kUnknown);
}

TEST(ResampleMap, NonIntegerRatioKeepsAOneCellWall) {
  // 0.02 m cells, 2.5 per target: centres 0.01, 0.03 fall in target 0 ([0, 0.05)), 0.05,
  // 0.07, 0.09 in target 1; a 2 cm wall at source cell 2 makes target 1 occupied only.
  OccupancyGrid g = Grid(5, 1, 0.02, kFree);
  g.at(2, 0) = kOccupied;
  const OccupancyGrid r = ResampleMap(g);
  ASSERT_EQ(r.width(), 2);
  EXPECT_EQ(r.at(0, 0), kFree);
  EXPECT_EQ(r.at(1, 0), kOccupied);
  // A 2 cm wall at source cell 1 (centre 0.03) belongs to target 0 only.
  g.at(2, 0) = kFree;
  g.at(1, 0) = kOccupied;
  const OccupancyGrid r1 = ResampleMap(g);
  EXPECT_EQ(r1.at(0, 0), kOccupied);
  EXPECT_EQ(r1.at(1, 0), kFree);
}

TEST(ResampleMap, CoarserSourceIsNearestAndSameResolutionIsTrinary) {
  // 0.1 m: each cell becomes 2 x 2 cells.
  OccupancyGrid g = Grid(2, 1, 0.1, kFree);
  g.at(1, 0) = kOccupied;
  const OccupancyGrid r = ResampleMap(g);
  ASSERT_EQ(r.width(), 4);
  ASSERT_EQ(r.height(), 2);
  for (int iy = 0; iy < 2; ++iy) {
    EXPECT_EQ(r.at(0, iy), kFree);
    EXPECT_EQ(r.at(1, iy), kFree);
    EXPECT_EQ(r.at(2, iy), kOccupied);
    EXPECT_EQ(r.at(3, iy), kOccupied);
  }
  // 0.05 m: scale values through the map's thresholds (0.65 / 0.196): 70 occupied,
  // 50 unknown, 10 free.
  OccupancyGrid s = Grid(3, 1, 0.05, kFree);
  s.at(0, 0) = 70;
  s.at(1, 0) = 50;
  s.at(2, 0) = 10;
  const OccupancyGrid t = ResampleMap(s);
  EXPECT_EQ(t.at(0, 0), kOccupied);
  EXPECT_EQ(t.at(1, 0), kUnknown);
  EXPECT_EQ(t.at(2, 0), kFree);
}

TEST(CheckDetectMap, NamesTheFileAndWhatIsWrong) {
  EXPECT_EQ(ErrorOf([] { CheckDetectMap(Grid(1000, 1000, 0.01, kFree), "m.yaml", 8.0); }),
            "m.yaml: key 'resolution': resolution 0.01 m/px is outside 0.02..0.2 m/px (the map "
            "is resampled to the network's 0.05 m/px)");
  EXPECT_NE(ErrorOf([] {
              CheckDetectMap(Grid(40, 40, 0.25, kFree), "m.yaml", 8.0);
            }).find("resolution 0.25 m/px is outside"),
            std::string::npos);
  EXPECT_EQ(ErrorOf([] { CheckDetectMap(Grid(400, 40, 0.2, kFree), "m.yaml", 8.0); }), "no error");
  EXPECT_EQ(ErrorOf([] { CheckDetectMap(Grid(400, 400, 0.02, kFree), "m.yaml", 8.0); }),
            "no error");
  EXPECT_EQ(ErrorOf([] { CheckDetectMap(Grid(160, 150, 0.05, kFree), "m.yaml", 8.0); }),
            "m.yaml: the map is 8 x 7.5 m, smaller than the detector's 8 x 8 m crop");
  EXPECT_EQ(ErrorOf([] { CheckDetectMap(Grid(200, 200, 0.05, kOccupied), "m.yaml", 8.0); }),
            "m.yaml: the map has no free space (no cell below free_thresh)");
}

// A corridor 10 m x 2 m (0.05 m cells, x 0.05..10.05, y 0.05..2.05) and, apart, one of
// 8 m x 2 m (y 3.05..5.05) and a 3 m x 2 m room (y 6.05..8.05). The planner's graph stops
// short of a dead end (its spurs pruned): about 1.5 m at each end here.
OccupancyGrid Corridors() {
  OccupancyGrid g = Grid(203, 163, 0.05, kOccupied);
  Free(g, 1, 1, 201, 41);
  Free(g, 1, 61, 161, 101);
  Free(g, 1, 121, 61, 161);
  return g;
}

TEST(WalkSkeleton, EveryCorridorTwiceLongestFirstWithExplicitTimes) {
  WalkOptions o;
  const SkeletonWalk w = WalkSkeleton(Corridors(), o, "c.yaml");
  EXPECT_EQ(w.parts, 3);
  EXPECT_EQ(w.walked_parts, 2);  // the room's skeleton is shorter than 4 m
  ASSERT_GE(w.poses.size(), 20u);
  ASSERT_EQ(w.times_s.size(), w.poses.size());
  for (size_t k = 0; k < w.times_s.size(); ++k) EXPECT_EQ(w.times_s[k], static_cast<double>(k));
  // The 10 m corridor first, there and back on its centreline (y 1.05 +- half a cell),
  // facing along it; then the 6 m one.
  size_t k = 0;
  int turns = 0;
  for (; k < w.poses.size() && w.poses[k].y_m < 2.5; ++k) {
    EXPECT_NEAR(w.poses[k].y_m, 1.05, 0.026) << k;
    EXPECT_NEAR(std::abs(std::cos(w.poses[k].yaw_rad)), 1.0, 1e-9) << k;
    if (k > 0 && std::cos(w.poses[k].yaw_rad) != std::cos(w.poses[k - 1].yaw_rad)) ++turns;
  }
  EXPECT_EQ(turns, 1);  // out and back
  // The graph edges are 7 m and 5 m long: 2 x 7 m walked in 29 poses 0.5 m apart, then
  // 2 x 5 m in 21.
  EXPECT_EQ(k, 29u);
  EXPECT_EQ(w.poses.size(), 29u + 21u);
  for (size_t j = k; j < w.poses.size(); ++j) EXPECT_NEAR(w.poses[j].y_m, 4.05, 0.026) << j;
  EXPECT_NEAR(w.walk_m, 2 * (7.0 + 5.0), 1e-6);
  // Poses 0.5 m apart along the way (the last one of a part up to 1.5 steps).
  for (size_t j = 1; j < k; ++j) {
    EXPECT_LE((w.poses[j].translation() - w.poses[j - 1].translation()).norm(), 0.75 + 1e-9);
  }
}

TEST(WalkSkeleton, ErrorsNameTheMap) {
  OccupancyGrid narrow = Grid(200, 200, 0.05, kOccupied);
  Free(narrow, 10, 10, 190, 22);  // 0.6 m wide: no room for the 0.45 m footprint
  EXPECT_NE(ErrorOf([&] { WalkSkeleton(narrow, {}, "n.yaml"); }).find("n.yaml: "),
            std::string::npos);
  OccupancyGrid small = Grid(200, 200, 0.05, kOccupied);
  Free(small, 10, 10, 50, 50);  // a 2 x 2 m room: a skeleton shorter than 4 m
  EXPECT_EQ(ErrorOf([&] { WalkSkeleton(small, {}, "s.yaml"); }),
            "s.yaml: no corridor to walk along: the free space wide enough for the 0.45 m "
            "footprint has no skeleton part of at least 4 m");
}

// sim/run's test building (0.1 m cells): corridor x 1..21, y 1..3; a room above it behind
// a 1 m doorway at x 9.5..10.5 (the wall y 3..3.2); its door label at (10, 3.1).
TEST(DetectOnMap, OracleFindsTheDoorWhateverTheWorkers) {
  const OccupancyGrid grid = sim::run::TestBuildingGrid();
  const common::map::MapLabels labels = sim::run::TestBuildingLabels("building.yaml");
  OracleDetector a(labels), b(labels), c(labels);
  // The frame: the 16 m GMap at 0.05 m, the simulator's 541-beam scan.
  const auto check = [](const DetectorInput& in) {
    EXPECT_EQ(in.gmap.width_px, 320);
    EXPECT_EQ(in.gmap.resolution_m, 0.05);
    EXPECT_EQ(in.scan.ranges_m.size(), 541u);
  };
  a.on_input = b.on_input = c.on_input = check;
  const MapDetection one = DetectOnMap(grid, "building.yaml", {&a}, {});
  const MapDetection two = DetectOnMap(grid, "building.yaml", {&b, &c}, {});
  const RunResult& run = one.run;
  EXPECT_EQ(a.calls, static_cast<int>(one.walk.poses.size()));
  EXPECT_EQ(b.calls + c.calls, a.calls);
  EXPECT_EQ(run.stats.detector_frames, a.calls);
  EXPECT_EQ(run.trajectory.size(), one.walk.poses.size());
  EXPECT_EQ(one.resampled.resolution_m(), 0.05);
  EXPECT_EQ(one.resampled.width(), 440);
  EXPECT_EQ(run.slam_map.resolution_m(), 0.05);  // the seen map (DetectGmap::kSeen)
  ASSERT_TRUE(run.world_from_map.has_value());
  EXPECT_EQ(run.world_from_map->translation(), Eigen::Vector2d(0, 0));
  // One feature, exactly at the label (every point there), final, and the same with two
  // workers.
  ASSERT_EQ(run.features.size(), 1u);
  const TrackedFeature& f = run.features[0];
  EXPECT_EQ(f.cls, FeatureClass::kClosedRoom);
  EXPECT_NEAR(f.position_m.x(), 10.0, 1e-9);
  EXPECT_NEAR(f.position_m.y(), 3.1, 1e-9);
  EXPECT_TRUE(f.final);
  ASSERT_EQ(two.run.features.size(), 1u);
  EXPECT_EQ(two.run.features[0].position_m, f.position_m);
  EXPECT_EQ(two.run.features[0].num_frames, f.num_frames);
  EXPECT_EQ(two.run.features[0].last_seen_s, f.last_seen_s);
  EXPECT_EQ(run.stats.detections, two.run.stats.detections);
  EXPECT_THROW(DetectOnMap(grid, "building.yaml", {}, {}), common::Error);
}

TEST(DetectOnMap, GmapIsTheSeenMapOrTheMapItself) {
  const OccupancyGrid grid = sim::run::TestBuildingGrid();
  const common::map::MapLabels labels = sim::run::TestBuildingLabels("building.yaml");
  OracleDetector a(labels), b(labels);
  DetectOptions options;
  options.gmap = DetectGmap::kMap;
  const MapDetection as_map = DetectOnMap(grid, "building.yaml", {&a}, options);
  EXPECT_EQ(as_map.run.slam_map.cells(), as_map.resampled.cells());
  options.gmap = DetectGmap::kSeen;
  const MapDetection seen = DetectOnMap(grid, "building.yaml", {&b}, options);
  EXPECT_NE(seen.run.slam_map.cells(), seen.resampled.cells());
  EXPECT_EQ(seen.run.slam_map.width(), seen.resampled.width());
  // The oracle does not look at the GMap: the same walk, the same features.
  EXPECT_EQ(seen.walk.poses.size(), as_map.walk.poses.size());
  ASSERT_EQ(seen.run.features.size(), as_map.run.features.size());
  EXPECT_EQ(seen.run.features[0].position_m, as_map.run.features[0].position_m);
  EXPECT_EQ(ParseDetectGmap("seen"), DetectGmap::kSeen);
  EXPECT_EQ(DetectGmapName(ParseDetectGmap("map")), "map");
  EXPECT_NE(ErrorOf([] { ParseDetectGmap("full"); }).find("expected seen or map"),
            std::string::npos);
}

// A finished map: a corridor y in [0, 1.5), a wall y in [1.5, 1.7), and behind it a room
// mapped from inside (free), 0.05 m cells. Seen from the corridor only the corridor and the
// wall's near face are known; the room stays unknown, as in a GMap of a corridor run.
TEST(SeenMap, OnlyWhatTheLaserReachesIsKnown) {
  OccupancyGrid g = Grid(120, 80, 0.05, kOccupied);
  Free(g, 1, 1, 119, 30);   // corridor: y in [0.05, 1.5)
  Free(g, 1, 34, 119, 79);  // room: y in [1.7, 3.95)
  const Pose2 pose(3.0, 0.75, 0.0);
  const sim::world::RayCaster caster(g, sim::world::UnknownPolicy::kHit);
  const sim::world::LidarConfig config;
  const sim::world::Lidar lidar(config, 0);
  sim::run::Frame f;
  f.true_pose = f.odom_pose = pose.vector();
  f.scan = lidar.MeasureExact(caster, f.true_pose);
  const slam::Scan scan = dataset::SlamScanOf(f, config.mount_offset);
  // Two sightings: a miss is weaker evidence than a hit (slam/log_odds_grid.h).
  const OccupancyGrid seen = SeenMap({scan, scan}, {pose, pose}, g);
  EXPECT_EQ(seen.resolution_m(), 0.05);
  EXPECT_EQ(seen.width(), g.width());  // on the map's lattice and extent
  EXPECT_EQ(seen.height(), g.height());
  EXPECT_EQ(seen.info().origin, g.info().origin);
  auto at = [&](double x, double y) {
    const Eigen::Vector2i c = seen.WorldToCell(Eigen::Vector2d(x, y));
    return seen.Contains(c.x(), c.y()) ? seen.at(c.x(), c.y()) : kUnknown;
  };
  EXPECT_EQ(at(4.0, 0.75), kFree);
  EXPECT_EQ(at(3.3, 0.4), kFree);
  EXPECT_EQ(at(3.0, 1.52), kOccupied);  // the wall's near face, straight ahead of the left beams
  EXPECT_EQ(at(3.0, 3.0), kUnknown);    // the room behind: free in the map, never seen
  EXPECT_EQ(at(3.0, 1.65), kUnknown);   // inside the wall
  EXPECT_THROW(SeenMap({scan}, {}, g), common::Error);
  EXPECT_THROW(SeenMap({scan}, {pose}, Grid(10, 10, 0.1, kFree)), common::Error);
}

// A 4 x 2 m room of 0.1 m cells with a wall at x = 2 m, poses at (1, 1).
TEST(LabelsSeen, InViewAndInSightAtSomePose) {
  OccupancyGrid grid = Grid(40, 20, 0.1, kFree);
  for (int row = 0; row < 20; ++row) grid.at(20, row) = kOccupied;
  const sim::world::RayCaster caster(grid);
  common::map::MapLabels labels;
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(1.5, 1.5), Eigen::Vector2d(2.25, 1.0),
                                   Eigen::Vector2d(3.5, 0.5), Eigen::Vector2d(0.2, 1.0)}) {
    common::map::Feature f;
    f.position_m = p;
    labels.features.push_back(f);
  }
  // Facing +x: the label behind the robot (0.2, 1) is outside the 270° fan; the one 0.25 m
  // into the wall is within the sight tolerance; the next room is not in sight.
  EXPECT_EQ(LabelsSeen(labels, {Pose2(1, 1, 0)}, caster, {}, {0, 0, 0}),
            (std::vector<bool>{true, true, false, false}));
  EXPECT_EQ(LabelsSeen(labels, {Pose2(1, 1, 0), Pose2(1, 1, M_PI)}, caster, {}, {0, 0, 0}),
            (std::vector<bool>{true, true, false, true}));
}

// A wall 0.15 m thick (y 2.0..2.15, 0.05 m cells) between two rooms, with a 1 m gap at
// x 5.0..6.0; the detection 0.25 m off the doorway's middle.
OccupancyGrid WallWithGap() {
  OccupancyGrid g = Grid(220, 90, 0.05, kFree);
  for (int ix = 0; ix < 220; ++ix) {
    g.at(ix, 0) = g.at(ix, 89) = kOccupied;
    for (int iy = 40; iy < 43; ++iy) g.at(ix, iy) = ix >= 100 && ix < 120 ? kFree : kOccupied;
  }
  for (int iy = 0; iy < 90; ++iy) g.at(0, iy) = g.at(219, iy) = kOccupied;
  return g;
}

TEST(EstimateDoorway, JambsAtTheWallEndsOnItsCentreline) {
  const OccupancyGrid g = WallWithGap();
  const sim::world::RayCaster caster(g);
  const std::optional<common::map::Doorway> d = EstimateDoorway(g, caster, {5.6, 2.3});
  ASSERT_TRUE(d.has_value());
  // Exact along the wall; across it within a cell of the centreline y = 2.075 (cells are
  // closed squares, so a chord on a cell boundary touches the wall).
  const double xa = std::min(d->jamb_a_m.x(), d->jamb_b_m.x());
  const double xb = std::max(d->jamb_a_m.x(), d->jamb_b_m.x());
  EXPECT_NEAR(xa, 5.0, 1e-9);
  EXPECT_NEAR(xb, 6.0, 1e-9);
  EXPECT_NEAR(d->jamb_a_m.y(), 2.075, 0.05);
  EXPECT_EQ(d->jamb_a_m.y(), d->jamb_b_m.y());
  EXPECT_NEAR(d->width_m(), 1.0, 1e-9);
  // Defaults for what a map does not show.
  EXPECT_EQ(d->hinge, common::map::Jamb::kA);
  EXPECT_FALSE(d->panel_in_map);
  // Too far from the gap, or in an unbroken wall / corridor: none.
  EXPECT_FALSE(EstimateDoorway(g, caster, {3.0, 2.1}).has_value());
  EXPECT_FALSE(EstimateDoorway(g, caster, {8.0, 3.5}).has_value());
}

// Real scan maps draw walls as unknown cells between sparse occupied ones: the same gap
// with the wall unknown except one occupied cell beside each jamb is still a doorway; with
// no occupied cell within 0.2 m of a jamb (labels check's rule) it is not.
TEST(EstimateDoorway, WallsOfUnknownCellsWithAnOccupiedOneNearEachJamb) {
  OccupancyGrid g = WallWithGap();
  for (int ix = 1; ix < 219; ++ix) {
    for (int iy = 40; iy < 43; ++iy) {
      if (g.at(ix, iy) == kOccupied) g.at(ix, iy) = kUnknown;
    }
  }
  g.at(98, 41) = g.at(122, 41) = kOccupied;  // 0.1 m from the jambs
  const std::optional<common::map::Doorway> d =
      EstimateDoorway(g, sim::world::RayCaster(g), {5.6, 2.3});
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(std::min(d->jamb_a_m.x(), d->jamb_b_m.x()), 5.0, 1e-9);
  EXPECT_NEAR(std::max(d->jamb_a_m.x(), d->jamb_b_m.x()), 6.0, 1e-9);
  g.at(98, 41) = g.at(122, 41) = kUnknown;
  g.at(94, 41) = g.at(126, 41) = kOccupied;  // 0.25 m away
  EXPECT_FALSE(EstimateDoorway(g, sim::world::RayCaster(g), {5.6, 2.3}).has_value());
}

TEST(EstimateDoorway, NoneWhereAPanelClosesTheGapOrAPanelTipMakesANarrowerOne) {
  OccupancyGrid closed = WallWithGap();
  for (int ix = 100; ix < 120; ++ix) closed.at(ix, 41) = kOccupied;  // a closed panel drawn
  EXPECT_FALSE(EstimateDoorway(closed, sim::world::RayCaster(closed), {5.5, 2.1}).has_value());
  // An open panel drawn from the hinge (5.0, 2.1) straight into the room above, 0.8 m long:
  // the chord from its tip to the other jamb is no doorway (the wall does not go on beyond
  // a panel's tip); the doorway is still the gap between the wall ends.
  OccupancyGrid open = WallWithGap();
  for (int iy = 43; iy < 59; ++iy) open.at(100, iy) = kOccupied;
  const std::optional<common::map::Doorway> d =
      EstimateDoorway(open, sim::world::RayCaster(open), {5.5, 2.3});
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(std::min(d->jamb_a_m.x(), d->jamb_b_m.x()), 5.0, 1e-9);
  EXPECT_NEAR(std::max(d->jamb_a_m.x(), d->jamb_b_m.x()), 6.0, 1e-9);
}

TEST(DetectedLabels, DoorsWithJambsCorridorsWithIntersections) {
  MapDetection d;
  d.map = WallWithGap();
  sim::plan::GraphNode junction, dead_end;
  junction.kind = sim::plan::NodeKind::kJunction;
  junction.position_m = {9.0, 3.0};
  dead_end.kind = sim::plan::NodeKind::kDeadEnd;
  dead_end.position_m = {2.0, 3.0};
  d.walk.graph.nodes = {dead_end, junction};
  auto feature = [](int id, FeatureClass c, double x, double y) {
    TrackedFeature f;
    f.id = id;
    f.cls = c;
    f.position_m = {x, y};
    return f;
  };
  d.run.features = {feature(3, FeatureClass::kOpenRoom, 5.6, 2.3),
                    feature(4, FeatureClass::kClosedRoom, 8.0, 3.5),  // no gap there
                    feature(7, FeatureClass::kCorridor, 10.0, 4.5),   // 1.8 m from node 1
                    feature(9, FeatureClass::kCorridor, 2.0, 3.5)};   // no junction within 3 m
  const common::map::MapLabels l = DetectedLabels(d, "../maps/m.yaml");
  EXPECT_EQ(l.map, "../maps/m.yaml");
  ASSERT_EQ(l.features.size(), 4u);
  EXPECT_EQ(l.features[0].id, "d3");
  ASSERT_TRUE(l.features[0].door.has_value());
  EXPECT_NEAR(l.features[0].position_m.x(), 5.5, 1e-9);  // the jambs' midpoint
  EXPECT_NEAR(l.features[0].position_m.y(), l.features[0].door->jamb_a_m.y(), 1e-4);
  EXPECT_EQ(l.features[1].id, "d4");
  EXPECT_FALSE(l.features[1].door.has_value());
  EXPECT_EQ(l.features[1].position_m, Eigen::Vector2d(8.0, 3.5));
  EXPECT_EQ(l.features[2].id, "c7");
  EXPECT_EQ(l.features[2].intersection, "x1");
  EXPECT_EQ(l.features[3].intersection, "");
}

}  // namespace
}  // namespace navfeat::infer
