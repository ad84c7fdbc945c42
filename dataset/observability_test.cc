#include "dataset/observability.h"

#include <gtest/gtest.h>

#include <vector>

#include "common/error.h"
#include "dataset/augment.h"

namespace navfeat::dataset {
namespace {

// A 10 x 10 image at 0.1 m/px: the robot at its centre, robot forward = up. Pixel (r, c)
// has its centre at x = (5 - r - 0.5) * 0.1, y = (5 - c - 0.5) * 0.1.
constexpr int kSize = 10;
constexpr double kRes = 0.1;

std::vector<float> Unknown() { return std::vector<float>(kSize * kSize, kUnknownValue); }

TEST(KnownFraction, CountsKnownPixelCentresInTheDisc) {
  std::vector<float> img = Unknown();
  // Radius 0.1 m around the centre point (0, 0): the four centre pixels (4..5, 4..5), whose
  // centres are 0.0707 m away; their neighbours' centres are 0.158 m away.
  ObservabilityOptions o;
  o.radius_m = 0.1;
  EXPECT_EQ(KnownFraction(img.data(), kSize, kRes, {0, 0}, o), 0.0);
  img[4 * kSize + 4] = kFreeValue;
  EXPECT_DOUBLE_EQ(KnownFraction(img.data(), kSize, kRes, {0, 0}, o), 0.25);
  img[5 * kSize + 5] = kOccupiedValue;
  EXPECT_DOUBLE_EQ(KnownFraction(img.data(), kSize, kRes, {0, 0}, o), 0.5);
  // Within the tolerance of 0.5 is still unknown (bilinear GMap values near unknown).
  img[4 * kSize + 5] = 0.52f;
  EXPECT_DOUBLE_EQ(KnownFraction(img.data(), kSize, kRes, {0, 0}, o), 0.5);
  img[4 * kSize + 5] = 0.6f;
  EXPECT_DOUBLE_EQ(KnownFraction(img.data(), kSize, kRes, {0, 0}, o), 0.75);
}

TEST(KnownFraction, PixelsOutsideTheImageDoNotCount) {
  std::vector<float> img = Unknown();
  // The corner pixel (0, 0) has its centre at (0.45, 0.45); a disc of 0.1 m around the
  // image corner (0.5, 0.5) holds only that pixel centre inside the image.
  img[0] = kFreeValue;
  ObservabilityOptions o;
  o.radius_m = 0.1;
  EXPECT_DOUBLE_EQ(KnownFraction(img.data(), kSize, kRes, {0.5, 0.5}, o), 1.0);
  // Far outside: no pixel at all, not observable.
  EXPECT_EQ(KnownFraction(img.data(), kSize, kRes, {5.0, 5.0}, o), 0.0);
  EXPECT_FALSE(ObservableIn(img.data(), kSize, kRes, {5.0, 5.0}, o));
}

TEST(LabelObservable, TheModelsInputsDecide) {
  std::vector<float> laser = Unknown(), gmap = Unknown();
  // The top-left quarter known in the GMap only: a label at (0.3, 0.3) (pixel (2, 2)).
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) gmap[r * kSize + c] = kFreeValue;
  const Eigen::Vector2d p(0.25, 0.25);
  ObservabilityOptions o;
  o.radius_m = 0.2;
  EXPECT_TRUE(LabelObservable(ObservedIn::kAll, nullptr, nullptr, kSize, kRes, p, o));
  EXPECT_FALSE(LabelObservable(ObservedIn::kLaser, laser.data(), gmap.data(), kSize, kRes, p, o));
  EXPECT_TRUE(LabelObservable(ObservedIn::kGmap, laser.data(), gmap.data(), kSize, kRes, p, o));
  EXPECT_TRUE(
      LabelObservable(ObservedIn::kLaserOrGmap, laser.data(), gmap.data(), kSize, kRes, p, o));
  // Below the fraction: a single known pixel of the disc's 13 is not enough at 0.2.
  std::vector<float> one = Unknown();
  one[2 * kSize + 2] = kFreeValue;
  EXPECT_FALSE(ObservableIn(one.data(), kSize, kRes, p, o));
  EXPECT_THROW(LabelObservable(ObservedIn::kLaser, nullptr, gmap.data(), kSize, kRes, p, o),
               common::Error);
}

TEST(ObservedIn, NamesRoundTrip) {
  for (ObservedIn w :
       {ObservedIn::kAll, ObservedIn::kLaser, ObservedIn::kGmap, ObservedIn::kLaserOrGmap}) {
    EXPECT_EQ(ParseObservedIn(ObservedInName(w)), w);
  }
  EXPECT_EQ(ParseObservedIn("both"), std::nullopt);
}

}  // namespace
}  // namespace navfeat::dataset
