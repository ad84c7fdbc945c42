#include "dataset/stats.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dataset/test_frames.h"

namespace navfeat::dataset {
namespace {

using ::testing::HasSubstr;

FrameFeature At(FeatureClass cls, double x, double y) {
  FrameFeature f;
  f.cls = cls;
  f.position_m = {x, y};
  return f;
}

// Train frame: cell (2, 2) holds a closed room and two corridors (2 dropped, pairs C+R 2 and
// R+R 1), cell (0, 0) an open room, and one open room lies outside the 8 m crop but inside
// the local map. Test frames: one closed room each.
DatasetStats TwoSplits() {
  DatasetStats s;
  const GridOptions g;
  Frame a = testing::TinyFrame();
  a.gmap.height_px = a.gmap.width_px = 32;  // 16 m at 0.5 m/px
  a.gmap.cells.assign(32 * 32, -1);
  a.split = Split::kTrain;
  a.features = {At(FeatureClass::kClosedRoom, 0.1, 0), At(FeatureClass::kCorridor, -0.1, 0.2),
                At(FeatureClass::kOpenRoom, 3, 3), At(FeatureClass::kOpenRoom, 6, 0),
                At(FeatureClass::kCorridor, 0, -0.1)};
  AddFrame(a, g, s);
  Frame b = a;
  b.split = Split::kTest;
  b.map = "other";
  b.features.resize(1);
  AddFrame(b, g, s);
  AddFrame(b, g, s);
  return s;
}

TEST(StatsTest, CountsLabelsPerSplitAndClassInBothViews) {
  const DatasetStats s = TwoSplits();
  const SplitStats& train = s.splits[0];
  EXPECT_EQ(train.frames, 1u);
  EXPECT_EQ(train.view, (ClassCounts{1, 1, 2}));
  EXPECT_EQ(train.local_map, (ClassCounts{1, 2, 2}));
  EXPECT_EQ(s.splits[2].frames, 2u);
  EXPECT_EQ(s.splits[2].view, (ClassCounts{2, 0, 0}));
  EXPECT_EQ(s.splits[1].frames, 0u);
  EXPECT_EQ(s.frames(), 3u);
  EXPECT_EQ(s.maps.at("other").frames, (std::array<size_t, 4>{0, 0, 2, 0}));
  EXPECT_EQ(s.maps.at("tiny_map").view_labels, (std::array<size_t, 4>{4, 0, 0, 0}));
  EXPECT_DOUBLE_EQ(s.local_map_m, 16.0);
}

TEST(StatsTest, SameCellPairsByClass) {
  const DatasetStats s = TwoSplits();
  const SplitStats& train = s.splits[0];
  EXPECT_EQ(train.crowded_cells, 1u);
  EXPECT_EQ(train.collisions, 2u);
  EXPECT_EQ(train.pairs[0][2], 2u);  // closed + corridor, twice
  EXPECT_EQ(train.pairs[2][2], 1u);  // corridor + corridor
  EXPECT_EQ(train.pairs[0][0] + train.pairs[0][1] + train.pairs[1][1] + train.pairs[1][2], 0u);
  // The targets' own count agrees.
  std::vector<float> t(GridOptions{}.size());
  Frame a = testing::TinyFrame();
  a.features = {At(FeatureClass::kClosedRoom, 0.1, 0), At(FeatureClass::kCorridor, -0.1, 0.2),
                At(FeatureClass::kCorridor, 0, -0.1)};
  EXPECT_EQ(EncodeTargets(a.features, GridOptions{}, t.data()).collisions, 2);
}

TEST(StatsTest, TableInThePapersLayout) {
  const std::string table = FormatStats(TwoSplits(), GridOptions{});
  // Train: 25 / 25 / 50 % of 4 labels, 1 frame; test: 100 % closed rooms.
  EXPECT_THAT(table, HasSubstr("Train                25 (1)          25 (1)          50 (2)"
                               "         4        1    4.00"));
  EXPECT_THAT(table, HasSubstr("Test                100 (2)           0 (0)           0 (0)"
                               "         2        2    1.00"));
  // Local-map view: the open room outside the crop counts.
  EXPECT_THAT(table, HasSubstr("Train                20 (1)          40 (2)          40 (2)"
                               "         5        1    5.00"));
  EXPECT_THAT(table, HasSubstr("Paper (Table I): Train 29 / 46 / 25 % of 33316"));
  EXPECT_THAT(table, HasSubstr("Reached: Train 0 % (no)"));
  EXPECT_THAT(table, HasSubstr("16 x 16 m local map"));
  EXPECT_THAT(
      table,
      HasSubstr("Train              1    2 (50.0 %)      0      0      2      0      0      1"));
  EXPECT_THAT(table, ::testing::Not(HasSubstr("No split")));
}

}  // namespace
}  // namespace navfeat::dataset
