#include "infer/eval/diagnose.h"

#include <gtest/gtest.h>

#include <cmath>

#include "infer/eval/test_points.h"

namespace navfeat::infer::eval {
namespace {

using test_points::D;
using test_points::F;

using common::map::OccupancyGrid;
constexpr FeatureClass kClosed = FeatureClass::kClosedRoom;
constexpr FeatureClass kOpen = FeatureClass::kOpenRoom;
constexpr FeatureClass kCorridor = FeatureClass::kCorridor;

// 5 x 5 m at 0.05 m per cell, origin (0, 0): cell (ix, iy) covers world
// [0.05 ix, 0.05 (ix + 1)) x [0.05 iy, 0.05 (iy + 1)).
OccupancyGrid Grid(int8_t fill = common::map::kFree) { return OccupancyGrid(100, 100, {}, fill); }

void Fill(OccupancyGrid& g, int x0, int x1, int y0, int y1, int8_t v) {  // inclusive cells
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) g.at(ix, iy) = v;
  }
}

// Free below y = 2 m, a wall 0.15 m thick (rows 40..42) along x, unknown behind it.
OccupancyGrid WallMap(int wall_x0 = 0, int wall_x1 = 99) {
  OccupancyGrid g = Grid();
  Fill(g, 0, 99, 43, 99, common::map::kUnknown);
  Fill(g, wall_x0, wall_x1, 40, 42, common::map::kOccupied);
  return g;
}

TEST(MapCategoryTest, OpenSpaceWhenNothingOccupiedWithinHalfAMetre) {
  OccupancyGrid g = Grid();
  Fill(g, 60, 67, 60, 67, common::map::kOccupied);  // a blob whose nearest cell is 0.55 m away
  EXPECT_EQ(MapCategory(g, {3.2, 2.45}), Category::kOpenSpace);
  EXPECT_EQ(MapCategory(g, {3.2, 2.55}), Category::kClutter);
}

TEST(MapCategoryTest, PlainWallInFrontOfAndOnAStraightWall) {
  const OccupancyGrid g = WallMap();
  EXPECT_EQ(MapCategory(g, {2.5, 1.8}), Category::kPlainWall);
  EXPECT_EQ(MapCategory(g, {2.5, 2.05}), Category::kPlainWall);
}

TEST(MapCategoryTest, RecessIsADoorWideSetBack) {
  OccupancyGrid g = WallMap();
  Fill(g, 40, 59, 40, 41, common::map::kFree);  // 1.0 m wide, 0.1 m deep, x in [2, 3) m
  EXPECT_EQ(MapCategory(g, {2.5, 1.8}), Category::kRecess);
  EXPECT_EQ(MapCategory(g, {1.8, 1.8}), Category::kRecess);     // 0.2 m beside it along the wall
  EXPECT_EQ(MapCategory(g, {0.8, 1.8}), Category::kPlainWall);  // 1.2 m away along the wall
  // A set-back 2 m wide is no door-wide recess: most of the profile lies on it, so it is
  // the face, and in its middle the wall is plain.
  OccupancyGrid wide = WallMap();
  Fill(wide, 30, 69, 40, 41, common::map::kFree);
  EXPECT_EQ(MapCategory(wide, {2.5, 1.8}), Category::kPlainWall);
}

TEST(MapCategoryTest, ClutterIsASmallBlobAndAWallEndIsOther) {
  OccupancyGrid g = Grid();
  Fill(g, 60, 67, 60, 67, common::map::kOccupied);  // 0.4 x 0.4 m
  EXPECT_EQ(MapCategory(g, {3.2, 2.8}), Category::kClutter);
  // A free-standing wall 2.5 m long is not clutter.
  Fill(g, 0, 49, 20, 22, common::map::kOccupied);
  EXPECT_EQ(MapCategory(g, {1.2, 0.8}), Category::kPlainWall);
  // Its end: beyond it the depth rays find nothing.
  EXPECT_EQ(MapCategory(g, {2.6, 0.9}), Category::kOtherWall);
}

TEST(CategoriseTest, NearestLabelWithinSixtyCentimetresFirst) {
  const OccupancyGrid g = Grid();
  const std::vector<PlacedLabel> closed = {{kClosed, {1.5, 1.0}}};
  Categorised c = Categorise(g, {1.0, 1.0}, kClosed, closed);
  EXPECT_EQ(c.category, Category::kClosedDoor);
  EXPECT_EQ(c.label_class, kClosed);
  c = Categorise(g, {1.0, 1.0}, kOpen, closed);
  EXPECT_EQ(c.category, Category::kConfusion);
  EXPECT_EQ(c.label_class, kClosed);
  c = Categorise(g, {1.0, 1.0}, kCorridor, {{kCorridor, {1.61, 1.0}}});
  EXPECT_EQ(c.category, Category::kOpenSpace);
  EXPECT_EQ(c.label_class, std::nullopt);
  c = Categorise(g, {1.0, 1.0}, kCorridor, {{kClosed, {1.55, 1.0}}, {kOpen, {1.0, 1.3}}});
  EXPECT_EQ(c.category, Category::kConfusion);
  EXPECT_EQ(c.label_class, kOpen);
  EXPECT_EQ(Categorise(g, {1, 1}, kCorridor, {{kCorridor, {1.2, 1.2}}}).category,
            Category::kIntersection);
  EXPECT_EQ(Categorise(g, {1, 1}, kOpen, {{kOpen, {1.2, 1.2}}}).category, Category::kOpenDoorway);
}

TEST(DistanceBinTest, TwoMetreBins) {
  EXPECT_EQ(DistanceBin(0.0), 0);
  EXPECT_EQ(DistanceBin(1.99), 0);
  EXPECT_EQ(DistanceBin(2.0), 1);
  EXPECT_EQ(DistanceBin(4.0), 2);
  EXPECT_EQ(DistanceBin(5.7), 2);
}

// The robot at world (2.5, 1.0) facing the wall (+y): robot (x, y) = world (2.5 - y, 1 + x).
struct WallFrame {
  dataset::Frame frame;
  std::vector<Detection> detections;
  DiagnoseOptions options;
  WallFrame() {
    frame.map = "wall";
    frame.true_pose = {2.5, 1.0, M_PI / 2};
    frame.estimated_pose = frame.true_pose;
    frame.gmap.height_px = frame.gmap.width_px = 80;  // free within +-2 m of the robot
    frame.gmap.cells.assign(80 * 80, 0);
    frame.features = {F(kClosed, 1.05, 0.0),      // world (2.5, 2.05), in the wall: found
                      F(kOpen, 1.0, -1.5),        // world (4.0, 2.0): missed
                      F(kCorridor, -3.0, 0.0),    // world (2.5, -2.0): missed, unobservable
                      F(kClosed, 5.0, 0.0)};      // outside the view
    detections = {D(kClosed, 1.0, 0.1, 0.9f),     // TP
                  D(kCorridor, 1.0, -1.4, 0.8f),  // FP at the open-room label: confusion
                  D(kOpen, -1.0, 0.0, 0.7f),      // FP, world (2.5, 0.0): open space
                  D(kOpen, 1.1, -1.3, 0.3f)};     // below the threshold
    options.observability.observed_in = dataset::ObservedIn::kGmap;
    options.observability.input = {8.0, 40};
  }
};

TEST(DiagnoseFrameTest, ExactCategoriesCountsAndConfusion) {
  const WallFrame w;
  Diagnosis d;
  DiagnoseFrame(w.frame, 7, w.detections, nullptr, WallMap(), w.options, d);
  EXPECT_EQ(d.frames, 1u);
  EXPECT_EQ(d.counts[0], (Counts{1, 0, 0}));
  EXPECT_EQ(d.counts[1], (Counts{0, 1, 1}));
  EXPECT_EQ(d.counts[2], (Counts{0, 1, 1}));
  CategoryCounts fp{}, fn{};
  fp[2][static_cast<int>(Category::kConfusion)] = 1;
  fp[1][static_cast<int>(Category::kOpenSpace)] = 1;
  fn[1][static_cast<int>(Category::kPlainWall)] = 1;
  fn[2][static_cast<int>(Category::kOpenSpace)] = 1;
  EXPECT_EQ(d.fp_category, fp);
  EXPECT_EQ(d.fn_category, fn);
  DistanceCounts fn_bins{}, fp_bins{}, label_bins{};
  fn_bins[1][0] = 1;  // open room 1.8 m away
  fn_bins[2][1] = 1;  // corridor 3 m away
  fp_bins[2][0] = fp_bins[1][0] = 1;
  label_bins[0][0] = label_bins[1][0] = 1;
  label_bins[2][1] = 1;
  EXPECT_EQ(d.fn_distance, fn_bins);
  EXPECT_EQ(d.fp_distance, fp_bins);
  EXPECT_EQ(d.labels_distance, label_bins);
  EXPECT_EQ(d.unobservable_labels, (PerClass{0, 0, 1}));
  EXPECT_EQ(d.unobservable_fn, (PerClass{0, 0, 1}));
  std::array<std::array<int64_t, 4>, 4> confusion{};
  confusion[0][0] = 1;  // closed label, closed detection
  confusion[1][2] = 1;  // open label, corridor detection
  confusion[2][3] = 1;  // corridor label, nothing
  confusion[3][1] = 1;  // open detection, no label
  EXPECT_EQ(d.confusion, confusion);
  ASSERT_EQ(d.cases.size(), 4u);
  EXPECT_TRUE(d.cases[0].false_positive);
  EXPECT_EQ(d.cases[0].what.label_class, kOpen);
  EXPECT_EQ(d.cases[0].frame, 7u);
  EXPECT_FALSE(d.cases[2].false_positive);
  EXPECT_EQ(d.cases[2].cls, kOpen);
  EXPECT_FLOAT_EQ(d.cases[2].probability, 0.3f);  // the detection under the threshold
  EXPECT_TRUE(d.cases[2].observable);
  EXPECT_DOUBLE_EQ(d.cases[2].distance_m, std::hypot(1.0, 1.5));
  EXPECT_EQ(d.cases[3].probability, 0.0f);
  EXPECT_FALSE(d.cases[3].observable);

  const std::vector<DiagnosedCase> worst = WorstCases(d, 1);
  ASSERT_EQ(worst.size(), 2u);
  EXPECT_EQ(worst[0].cls, kCorridor);  // the most probable FP (0.8)
  EXPECT_EQ(worst[1].cls, kCorridor);  // the FN with the lowest probability (0)
  EXPECT_FALSE(worst[1].false_positive);
}

TEST(DiagnoseFrameTest, NetworkCellsGiveTheMissedLabelsProbability) {
  const WallFrame w;
  // Cell (row, col) of the 5 x 5 grid: the open-room label at robot (1.0, -1.5) is in row 1
  // (x in [0.8, 2.4)), column 3 (y in [-2.4, -0.8)).
  std::vector<float> cells(5 * 5 * 6, 0.0f);
  float* v = cells.data() + (1 * 5 + 3) * 6;
  v[0] = 0.5f;  // P(object)
  v[4] = 0.2f;  // P(open_room | object)
  Diagnosis d;
  DiagnoseFrame(w.frame, 0, w.detections, &cells, WallMap(), w.options, d);
  ASSERT_EQ(d.cases.size(), 4u);
  EXPECT_FLOAT_EQ(d.cases[2].probability, 0.1f);
}

TEST(DiagnosisMarkdownTest, TablesNameEveryCategoryAndTheConfusion) {
  const WallFrame w;
  Diagnosis d;
  DiagnoseFrame(w.frame, 0, w.detections, nullptr, WallMap(), w.options, d);
  const std::string md = DiagnosisMarkdown(d, "# header");
  EXPECT_EQ(md.rfind("# header\n", 0), 0u);
  EXPECT_NE(md.find("| corridor | 1 | 0 | 0 | 0 | 1 (100 %) | 0 | 0 | 0 | 0 | 0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| open_room | 1 / 1 | 0 / 0 | 0 / 0 | 1 / 1 | 0 / 0 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| nothing | 0 | 1 | 0 | – |"), std::string::npos) << md;
  const nlohmann::json j = DiagnosisJson(d, WorstCases(d, 12));
  EXPECT_EQ(j["classes"]["corridor"]["fp_categories"]["confusion"], 1);
  EXPECT_EQ(j["confusion"]["open_room"]["corridor"], 1);
  EXPECT_EQ(j["gallery"].size(), 4u);
  EXPECT_EQ(j["cases"][3]["observable"], false);
}

}  // namespace
}  // namespace navfeat::infer::eval
