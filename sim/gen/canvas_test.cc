#include "sim/gen/canvas.h"

#include <gtest/gtest.h>

namespace navfeat::sim::gen {
namespace {

// A 10 x 10 canvas of 1 m cells covering [0, 10]^2, building frame = map frame.
Canvas Small() { return Canvas(10, 10, 1.0, Vec2(0, 0), Rigid2{}); }

int CountFree(const Canvas& c) {
  int n = 0;
  for (int8_t v : c.grid().cells()) n += v == common::map::kFree;
  return n;
}

TEST(CanvasTest, ClaimFreesTheCellsWhoseCentresAreInside) {
  Canvas c = Small();
  c.Claim(Shape::Box(Vec2(2, 2), 0, 1.0, 1.0), 7);  // [1, 3]^2: centres 1.5, 2.5
  EXPECT_EQ(CountFree(c), 4);
  EXPECT_EQ(c.owner(1, 1), 7);
  EXPECT_EQ(c.owner(2, 2), 7);
  EXPECT_EQ(c.owner(3, 3), 0);
  EXPECT_EQ(c.grid().at(0, 0), common::map::kUnknown);
  // A second claim keeps the first owner but frees its own cells.
  c.Claim(Shape::Box(Vec2(3, 2), 0, 1.0, 1.0), 8);
  EXPECT_EQ(c.owner(2, 2), 7);
  EXPECT_EQ(c.owner(3, 2), 8);
  EXPECT_EQ(CountFree(c), 6);
}

TEST(CanvasTest, IsClearRespectsTheGapAndAllowedOwners) {
  Canvas c(20, 10, 1.0, Vec2(0, 0), Rigid2{});
  c.Claim(Shape::Box(Vec2(2, 5), 0, 1.0, 1.0), 3);  // cells x 1..2
  // A box starting 2 m to the right: nearest owned centre (2.5) is 1.0 + 0.5 away.
  const Shape b = Shape::Box(Vec2(6, 5), 0, 1.0, 1.0);  // [5, 7]
  EXPECT_TRUE(c.IsClear(b, 2.5));
  EXPECT_FALSE(c.IsClear(b, 2.6));
  EXPECT_TRUE(c.IsClear(b, 2.6, {3}));
  EXPECT_FALSE(c.IsClear(Shape::Box(Vec2(2, 5), 0, 0.6, 0.6), 0.0));
  EXPECT_TRUE(c.IsClear(Shape::Box(Vec2(2, 5), 0, 0.4, 0.4), 0.0));  // holds no cell centre
  // Off the canvas is never clear.
  EXPECT_FALSE(c.IsClear(Shape::Box(Vec2(19.5, 5), 0, 1.0, 1.0), 0.0));
}

TEST(CanvasTest, RotatedBuildingFrame) {
  // Building frame rotated by 90 degrees about the origin, canvas over [-5, 5]^2.
  Canvas c(10, 10, 1.0, Vec2(-5, -5), Rigid2{M_PI / 2, Vec2(0, 0)});
  // Building [2, 4] x [-0.6, 0.6] -> map x in [-0.6, 0.6], y in [2, 4]: centres
  // x -0.5, 0.5 (cells 4, 5) and y 2.5, 3.5 (cells 7, 8).
  const Shape box = Shape::Box(Vec2(3, 0), 0, 1.0, 0.6);
  c.Claim(box, 1);
  int ix, iy;
  ASSERT_TRUE(c.CellOfBuilding(Vec2(3, 0.2), &ix, &iy));
  EXPECT_EQ(c.owner(ix, iy), 1);
  EXPECT_EQ(ix, 4);  // map x = -0.2 -> cell 4
  EXPECT_EQ(iy, 8);  // map y = 3 -> cell 8
  EXPECT_EQ(CountFree(c), 4);
  EXPECT_EQ(c.owner(5, 7), 1);
  c.Paint(box, common::map::kOccupied);
  EXPECT_EQ(CountFree(c), 0);
}

}  // namespace
}  // namespace navfeat::sim::gen
