#include "common/map/grid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace navfeat::common::map {
namespace {

MapInfo Info(double res, double x, double y, double yaw) {
  MapInfo info;
  info.resolution_m = res;
  info.origin = Eigen::Vector3d(x, y, yaw);
  return info;
}

TEST(GridTest, StorageIsRowMajorFromTheBottom) {
  OccupancyGrid g(3, 2, Info(0.5, 0, 0, 0));
  EXPECT_EQ(g.cells().size(), 6u);
  EXPECT_EQ(g.at(0, 0), kUnknown);  // default fill
  g.at(2, 1) = kOccupied;
  EXPECT_EQ(g.cells()[1 * 3 + 2], kOccupied);
  EXPECT_EQ(g.ValueOr(3, 0, 7), 7);
  EXPECT_EQ(g.ValueOr(2, 1), kOccupied);
  EXPECT_FALSE(g.Contains(-1, 0));
  EXPECT_DOUBLE_EQ(g.width_m(), 1.5);
  EXPECT_DOUBLE_EQ(g.height_m(), 1.0);
}

TEST(GridTest, OccupiedAndFreeUseTheThresholds) {
  OccupancyGrid g(4, 1, Info(1, 0, 0, 0), kFree);
  g.at(1, 0) = 65;  // >= 0.65 * 100
  g.at(2, 0) = 20;  // > 19.6: neither
  g.at(3, 0) = kUnknown;
  EXPECT_TRUE(g.IsFree(0, 0));
  EXPECT_TRUE(g.IsOccupied(1, 0));
  EXPECT_FALSE(g.IsFree(2, 0));
  EXPECT_FALSE(g.IsOccupied(2, 0));
  EXPECT_FALSE(g.IsFree(3, 0));
  EXPECT_FALSE(g.IsOccupied(3, 0));
}

TEST(GridTest, WorldToCellWithOffsetOrigin) {
  const OccupancyGrid g(10, 10, Info(0.5, -1.0, 2.0, 0));
  EXPECT_EQ(g.WorldToCell({-1.0, 2.0}), Eigen::Vector2i(0, 0));
  EXPECT_EQ(g.WorldToCell({-0.51, 2.49}), Eigen::Vector2i(0, 0));
  EXPECT_EQ(g.WorldToCell({-0.5, 2.5}), Eigen::Vector2i(1, 1));
  EXPECT_EQ(g.WorldToCell({-1.01, 2.0}), Eigen::Vector2i(-1, 0));
  const Eigen::Vector2d c = g.CellCenterWorld(2, 3);
  EXPECT_DOUBLE_EQ(c.x(), 0.25);
  EXPECT_DOUBLE_EQ(c.y(), 3.75);
}

TEST(GridTest, RotatedOrigin) {
  // yaw = 90 deg: the grid's +x axis points along world +y.
  const OccupancyGrid g(4, 4, Info(1.0, 10.0, 0.0, M_PI / 2));
  const Eigen::Vector2d w = g.GridToWorld({2.0, 1.0});
  EXPECT_NEAR(w.x(), 9.0, 1e-12);
  EXPECT_NEAR(w.y(), 2.0, 1e-12);
  const Eigen::Vector2d q = g.WorldToGrid({9.0, 2.0});
  EXPECT_NEAR(q.x(), 2.0, 1e-12);
  EXPECT_NEAR(q.y(), 1.0, 1e-12);
  EXPECT_EQ(g.WorldToCell({9.5, 0.5}), Eigen::Vector2i(0, 0));
}

// The locator is the grid's own conversion with the trigonometry done once.
TEST(GridTest, LocatorGivesTheGridsResults) {
  MapInfo info;
  info.resolution_m = 0.05;
  info.origin = {-3.0, 2.0, 0.7};
  const OccupancyGrid g(10, 10, info);
  const GridLocator locate(g);
  // Grid (1.02, 0.5) = 0.051 m along the rotated x axis, 0.025 m along its y axis: cell (1, 0).
  const double c = std::cos(0.7), s = std::sin(0.7);
  EXPECT_EQ(locate.Cell({-3.0 + 0.051 * c - 0.025 * s, 2.0 + 0.051 * s + 0.025 * c}),
            Eigen::Vector2i(1, 0));
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(-3.0, 2.0), Eigen::Vector2d(-2.71, 2.33),
                                   Eigen::Vector2d(1.0, -4.0), Eigen::Vector2d(-2.95, 2.0001)}) {
    EXPECT_EQ(locate.Grid(p), g.WorldToGrid(p));
    EXPECT_EQ(locate.Cell(p), g.WorldToCell(p));
  }
}

TEST(GridTest, EqualityComparesCellsAndMetadata) {
  OccupancyGrid a(2, 2, Info(0.05, 0, 0, 0)), b = a;
  EXPECT_TRUE(a == b);
  b.at(1, 1) = kFree;
  EXPECT_FALSE(a == b);
  b = a;
  b.mutable_info().negate = true;
  EXPECT_FALSE(a == b);
}

}  // namespace
}  // namespace navfeat::common::map
