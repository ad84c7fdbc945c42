#include "common/map/label_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "common/map/map_io.h"

namespace navfeat::common::map {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

// 20 x 10 cells of 0.1 m, origin (0, 0): a wall along row iy = 5 (y in [0.5, 0.6)) with a
// doorway gap at ix = 5..13 (x in [0.5, 1.4)), free elsewhere, unknown in column 19.
OccupancyGrid Map() {
  MapInfo info;
  info.resolution_m = 0.1;
  OccupancyGrid g(20, 10, info, kFree);
  for (int ix = 0; ix < 20; ++ix) {
    if (ix < 5 || ix > 13) g.at(ix, 5) = kOccupied;
  }
  for (int iy = 0; iy < 10; ++iy) g.at(19, iy) = kUnknown;
  return g;
}

Feature Door(const std::string& id, Eigen::Vector2d a, Eigen::Vector2d b) {
  Feature f;
  f.id = id;
  f.cls = FeatureClass::kOpenRoom;
  f.door = Doorway{};
  f.door->jamb_a_m = a;
  f.door->jamb_b_m = b;
  f.position_m = 0.5 * (a + b);
  return f;
}

Feature Corridor(const std::string& id, Eigen::Vector2d p, const std::string& x) {
  Feature f;
  f.id = id;
  f.cls = FeatureClass::kCorridor;
  f.position_m = p;
  f.intersection = x;
  return f;
}

MapLabels Good() {
  MapLabels l;
  l.features.push_back(Door("d1", {0.5, 0.55}, {1.4, 0.55}));  // 0.9 m gap, jambs on wall ends
  l.features.push_back(Corridor("c1", {0.25, 0.25}, "x1"));
  l.features.push_back(Corridor("c2", {1.65, 0.85}, "x1"));
  l.regions.push_back({Split::kTest, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}});
  return l;
}

TEST(LabelCheckTest, GoodLabelsPass) { EXPECT_THAT(CheckLabels(Map(), Good()), IsEmpty()); }

TEST(LabelCheckTest, DuplicateId) {
  MapLabels l = Good();
  l.features[2].id = "c1";
  EXPECT_THAT(CheckLabels(Map(), l),
              ElementsAre("feature 'c1' (corridor): duplicate id (features[1] and features[2])"));
}

TEST(LabelCheckTest, OutsideTheMap) {
  MapLabels l = Good();
  l.features[1].position_m = {2.05, 0.5};
  EXPECT_THAT(CheckLabels(Map(), l),
              ElementsAre("feature 'c1' (corridor): position (2.050, 0.500) is outside the map"));
}

TEST(LabelCheckTest, CorridorMustBeOnFreeSpace) {
  MapLabels l = Good();
  l.features[1].position_m = {0.25, 0.55};  // in the wall
  EXPECT_THAT(CheckLabels(Map(), l),
              ElementsAre(HasSubstr("feature 'c1' (corridor): position (0.250, 0.550) is not "
                                    "on free space (cell value 100)")));
  l.features[1].position_m = {1.95, 0.25};  // unknown
  EXPECT_THAT(CheckLabels(Map(), l), ElementsAre(HasSubstr("(cell value -1)")));
}

TEST(LabelCheckTest, CorridorNeedsAnIntersectionWithAnotherBranch) {
  MapLabels l = Good();
  l.features[2].intersection = "x2";
  EXPECT_THAT(CheckLabels(Map(), l),
              ElementsAre(HasSubstr("feature 'c1' (corridor): intersection 'x1' has no other"),
                          HasSubstr("feature 'c2' (corridor): intersection 'x2' has no other")));
  l.features[2].intersection = "";
  EXPECT_THAT(CheckLabels(Map(), l), testing::Contains("feature 'c2' (corridor): names no "
                                                       "intersection"));
}

TEST(LabelCheckTest, DoorInsideWallUnlessPanelDrawn) {
  MapLabels l = Good();
  l.features[0] = Door("d1", {0.0, 0.55}, {0.65, 0.55});  // midpoint in the wall
  const auto out = CheckLabels(Map(), l);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_THAT(out[0], HasSubstr("feature 'd1' (open_room): position (0.325, 0.550) is inside "
                                "a wall"));
  l.features[0].door->panel_in_map = true;
  EXPECT_THAT(CheckLabels(Map(), l), IsEmpty());
}

TEST(LabelCheckTest, DoorWidthJambsAndMidpoint) {
  MapLabels l = Good();
  l.features[0] = Door("d1", {0.5, 0.55}, {0.9, 0.55});  // 0.4 m, jamb_b in the open
  EXPECT_THAT(CheckLabels(Map(), l),
              ElementsAre("feature 'd1' (open_room): doorway width 0.40 m is implausible "
                          "(expected 0.60..2.00 m)",
                          "feature 'd1' (open_room): jamb_b (0.900, 0.550) has no wall within "
                          "0.2 m"));
  l = Good();
  l.features[0].position_m.x() += 0.1;
  EXPECT_THAT(CheckLabels(Map(), l),
              ElementsAre("feature 'd1' (open_room): position (1.050, 0.550) is not the "
                          "jambs' midpoint (0.950, 0.550)"));
  l = Good();
  l.features[0].door.reset();
  EXPECT_THAT(CheckLabels(Map(), l),
              ElementsAre("feature 'd1' (open_room): has no door geometry (jamb_a, jamb_b)"));
}

TEST(LabelCheckTest, Regions) {
  MapLabels l = Good();
  l.regions[0].polygon_m = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};  // a bow tie
  EXPECT_THAT(CheckLabels(Map(), l), ElementsAre("region 0 (test): polygon intersects itself"));
  l.regions[0].polygon_m = {{0, 0}, {2.5, 0}, {0, 1}};
  EXPECT_THAT(CheckLabels(Map(), l),
              ElementsAre("region 0 (test): vertex 1 (2.500, 0.000) is outside the map"));
  l.regions[0].polygon_m = {{0, 0}, {1, 0}};
  EXPECT_THAT(CheckLabels(Map(), l),
              ElementsAre("region 0 (test): polygon has 2 vertices (expected at least 3)"));
  // The whole extent, edges included, is inside.
  l.regions[0].polygon_m = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_THAT(CheckLabels(Map(), l), IsEmpty());
}

TEST(LabelCheckTest, SimplePolygons) {
  EXPECT_TRUE(IsSimplePolygon({{0, 0}, {2, 0}, {2, 1}, {1, 0.5}, {0, 1}}));  // concave
  EXPECT_FALSE(IsSimplePolygon({{0, 0}, {1, 0}, {2, 0}}));                   // degenerate
  EXPECT_FALSE(IsSimplePolygon({{0, 0}, {2, 0}, {1, 0}, {1, 1}}));           // folds back
  EXPECT_FALSE(IsSimplePolygon({{0, 0}, {1, 0}, {1, 0}, {0, 1}}));           // repeated
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {1, 1}, {0, 1}, {1, 0}));
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {1, 0}, {1, 0}, {1, 1}));  // touching end
  EXPECT_FALSE(SegmentsIntersect({0, 0}, {1, 0}, {0, 1}, {1, 1}));
}

TEST(LabelCheckTest, CountsPerSplitAndClass) {
  MapLabels l = Good();  // region covers x, y in [0, 1]: d1 (0.95, 0.55) and c1 are test
  LabelCounts c = CountLabels(l);
  EXPECT_EQ(c[static_cast<int>(Split::kTest)][static_cast<int>(FeatureClass::kOpenRoom)], 1);
  EXPECT_EQ(c[static_cast<int>(Split::kTest)][static_cast<int>(FeatureClass::kCorridor)], 1);
  EXPECT_EQ(c[kNoSplit][static_cast<int>(FeatureClass::kCorridor)], 1);
  l.whole_map = Split::kTrain;
  c = CountLabels(l);
  EXPECT_EQ(c[kNoSplit][static_cast<int>(FeatureClass::kCorridor)], 0);
  EXPECT_EQ(c[static_cast<int>(Split::kTrain)][static_cast<int>(FeatureClass::kCorridor)], 1);
}

}  // namespace
}  // namespace navfeat::common::map

namespace navfeat::common::map {
namespace {

using ::testing::IsEmpty;

// The shipped real-map labels load and pass every check against their maps.
TEST(RealLabelsTest, ShippedRealLabelsAreClean) {
  namespace fs = std::filesystem;
  if (!fs::exists(fs::path(NAVFEAT_SHARED_DIR) / "real-maps")) {
    GTEST_SKIP() << "no " << NAVFEAT_SHARED_DIR << "/real-maps (third-party maps absent)";
  }
  const fs::path dir = fs::path(NAVFEAT_SOURCE_DIR) / "labels" / "real";
  int files = 0;
  for (const char* name : {"willow_garage.yaml", "g4s_office.yaml"}) {
    const fs::path path = dir / name;
    ASSERT_TRUE(fs::exists(path)) << path;
    const MapLabels labels = LoadLabels(path.string());
    const OccupancyGrid grid = LoadMap((dir / labels.map).string());
    EXPECT_THAT(CheckLabels(grid, labels), IsEmpty()) << path;
    EXPECT_GE(labels.features.size(), 10u) << path;
    ++files;
  }
  EXPECT_EQ(files, 2);
}

}  // namespace
}  // namespace navfeat::common::map
