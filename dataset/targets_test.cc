#include "dataset/targets.h"

#include <gtest/gtest.h>

namespace navfeat::dataset {
namespace {

FrameFeature At(FeatureClass cls, double x, double y) {
  FrameFeature f;
  f.cls = cls;
  f.position_m = {x, y};
  return f;
}

TEST(TargetsTest, LocatesPointsInTheGrid) {
  const GridOptions g;  // 5 x 5 over 8 x 8 m: 1.6 m cells
  int row, col;
  double x, y;
  // The robot (the crop centre) is the centre of cell (2, 2).
  ASSERT_TRUE(LocateInGrid({0, 0}, g, row, col, x, y));
  EXPECT_EQ(row, 2);
  EXPECT_EQ(col, 2);
  EXPECT_DOUBLE_EQ(x, 0.5);
  EXPECT_DOUBLE_EQ(y, 0.5);
  // 3.6 m ahead, 2.8 m to the right: v = (0.5 - 0.45) * 5 = 0.25, u = (0.5 + 0.35) * 5 = 4.25.
  ASSERT_TRUE(LocateInGrid({3.6, -2.8}, g, row, col, x, y));
  EXPECT_EQ(row, 0);
  EXPECT_EQ(col, 4);
  EXPECT_NEAR(x, 0.25, 1e-12);
  EXPECT_NEAR(y, 0.25, 1e-12);
  EXPECT_TRUE(GridToRobot(0, 4, 0.25, 0.25, g).isApprox(Eigen::Vector2d(3.6, -2.8)));
  // Like pixels, cells hold their top and left edges: x = 4 m is in row 0, x = -4 m outside.
  ASSERT_TRUE(LocateInGrid({4.0, 4.0}, g, row, col, x, y));
  EXPECT_EQ(row, 0);
  EXPECT_EQ(col, 0);
  EXPECT_FALSE(LocateInGrid({-4.0, 0}, g, row, col, x, y));
  EXPECT_FALSE(LocateInGrid({0, -4.0}, g, row, col, x, y));
  EXPECT_TRUE(LocateInGrid({-4.0 + 1e-9, 0}, g, row, col, x, y));
  EXPECT_FALSE(LocateInGrid({0, 4.01}, g, row, col, x, y));
}

TEST(TargetsTest, EncodesExactValues) {
  const GridOptions g;
  std::vector<float> t(g.size(), -1.0f);
  const EncodeStats s = EncodeTargets(
      {At(FeatureClass::kCorridor, 3.6, -2.8), At(FeatureClass::kOpenRoom, 9, 0)}, g, t.data());
  EXPECT_EQ(s.encoded, 1);
  EXPECT_EQ(s.outside, 1);
  EXPECT_EQ(s.collisions, 0);
  const float* cell = &t[(0 * 5 + 4) * 6];
  EXPECT_EQ(cell[0], 1.0f);
  EXPECT_NEAR(cell[1], 0.25f, 1e-6);
  EXPECT_NEAR(cell[2], 0.25f, 1e-6);
  EXPECT_EQ(cell[3], 0.0f);
  EXPECT_EQ(cell[4], 0.0f);
  EXPECT_EQ(cell[5], 1.0f);
  float sum = 0;
  for (float v : t) sum += v;
  EXPECT_NEAR(sum, 2.5f, 1e-6);  // every other value is 0
}

TEST(TargetsTest, CollisionKeepsTheFeatureNearestTheCellCentre) {
  const GridOptions g;
  std::vector<float> t(g.size());
  // Both in cell (2, 2): the corridor at 0.2 m from the centre, the closed room at 0.5 m.
  const EncodeStats s = EncodeTargets(
      {At(FeatureClass::kClosedRoom, 0.5, 0), At(FeatureClass::kCorridor, 0, 0.2)}, g, t.data());
  EXPECT_EQ(s.encoded, 1);
  EXPECT_EQ(s.collisions, 1);
  const float* cell = &t[(2 * 5 + 2) * 6];
  EXPECT_EQ(cell[5], 1.0f);
  EXPECT_EQ(cell[3], 0.0f);
  EXPECT_NEAR(cell[1], 0.5 - 0.2 / 1.6, 1e-6);
  // Equal distances: the lower class wins, whatever the order.
  EncodeTargets({At(FeatureClass::kCorridor, 0.3, 0), At(FeatureClass::kOpenRoom, -0.3, 0)}, g,
                t.data());
  EXPECT_EQ(cell[4], 1.0f);
  EXPECT_NEAR(cell[2], 0.5 + 0.3 / 1.6, 1e-6);
}

TEST(TargetsTest, EncodeThenDecodeReturnsTheFeatures) {
  const GridOptions g;
  const std::vector<FrameFeature> in = {At(FeatureClass::kClosedRoom, 3.1, 1.7),
                                        At(FeatureClass::kOpenRoom, -0.4, -3.9),
                                        At(FeatureClass::kCorridor, -3.3, 2.2)};
  std::vector<float> t(g.size());
  EncodeTargets(in, g, t.data());
  const std::vector<Detection> out = DecodeTargets(t.data(), g, 0.5f);
  ASSERT_EQ(out.size(), 3u);  // row-major: row 0 first
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(out[k].cls, in[k].cls);
    EXPECT_FLOAT_EQ(out[k].probability, 1.0f);
    EXPECT_NEAR((out[k].position_m - in[k].position_m).norm(), 0.0, 1e-5);
  }
  EXPECT_EQ(out[1].row, 2);
  EXPECT_EQ(out[1].col, 4);
}

TEST(TargetsTest, DecodeMultipliesClassByObjectProbability) {
  const GridOptions g;
  std::vector<float> p(g.size(), 0.0f);
  float* a = &p[(1 * 5 + 3) * 6];
  a[0] = 0.8f;  // P(object)
  a[1] = 1.4f;  // clamped to 1
  a[2] = 0.5f;
  a[3] = 0.1f;
  a[4] = 0.7f;
  a[5] = 0.2f;
  float* b = &p[(4 * 5 + 0) * 6];
  b[0] = 0.9f;
  b[3] = 0.4f;
  b[4] = 0.3f;
  b[5] = 0.3f;  // P(closed) = 0.36 < threshold
  const std::vector<Detection> out = DecodeTargets(p.data(), g, 0.5f);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].cls, FeatureClass::kOpenRoom);
  EXPECT_FLOAT_EQ(out[0].probability, 0.56f);
  EXPECT_FLOAT_EQ(out[0].class_probability[0], 0.08f);
  EXPECT_TRUE(out[0].position_m.isApprox(GridToRobot(1, 3, 1.0, 0.5, g)));
  EXPECT_EQ(DecodeTargets(p.data(), g, 0.3f).size(), 2u);
}

}  // namespace
}  // namespace navfeat::dataset
