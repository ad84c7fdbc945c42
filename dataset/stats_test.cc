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

TEST(StatsTest, CountsLabelsPerSplitAndClassWithCollisions) {
  DatasetStats s;
  const GridOptions g;
  Frame a = testing::TinyFrame();
  a.split = Split::kTrain;
  // Two in cell (2, 2) (one collision), one open room elsewhere, one outside the crop.
  a.features = {At(FeatureClass::kClosedRoom, 0.1, 0), At(FeatureClass::kCorridor, -0.1, 0.2),
                At(FeatureClass::kOpenRoom, 3, 3), At(FeatureClass::kOpenRoom, 6, 0)};
  AddFrame(a, g, s);
  Frame b = a;
  b.split = Split::kTest;
  b.map = "other";
  b.features.resize(1);
  AddFrame(b, g, s);
  AddFrame(b, g, s);
  const SplitStats& train = s.splits[0];
  EXPECT_EQ(train.frames, 1u);
  EXPECT_EQ(train.labels, (std::array<size_t, 3>{1, 1, 1}));
  EXPECT_EQ(train.collisions, 1u);
  EXPECT_EQ(train.local_map_labels, 4u);
  EXPECT_EQ(s.splits[2].frames, 2u);
  EXPECT_EQ(s.splits[2].labels[0], 2u);
  EXPECT_EQ(s.frames(), 3u);
  EXPECT_EQ(s.frames_per_map.at("other"), 2u);
  const std::string table = FormatStats(s, g);
  EXPECT_THAT(table, HasSubstr("Train"));
  // Train: 33 / 33 / 33 %, 3 labels, 1 frame, 1 same-cell label of 3.
  EXPECT_THAT(table,
              HasSubstr("33           33           33         3         1        1 (33.3 %)"));
  EXPECT_THAT(table, HasSubstr("100            0            0         2         2"));
  EXPECT_THAT(table, ::testing::Not(HasSubstr("No split")));
}

}  // namespace
}  // namespace navfeat::dataset
