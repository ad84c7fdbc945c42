#include "infer/eval/threshold_views.h"

#include <gtest/gtest.h>

namespace navfeat::infer::eval {
namespace {

using common::map::FeatureClass;

// Returns the same three detections (one per class, P 0.2 / 0.5 / 0.8) and counts calls.
class Fixed : public FeatureDetector {
 public:
  explicit Fixed(int* calls) : calls_(calls) {}
  std::vector<Detection> Detect(const DetectorInput&) override {
    ++*calls_;
    std::vector<Detection> d(3);
    for (int k = 0; k < 3; ++k) {
      d[k].cls = static_cast<FeatureClass>(k);
      d[k].probability = 0.2f + 0.3f * static_cast<float>(k);
    }
    return d;
  }
  std::string Name() const override { return "fixed"; }

 private:
  int* calls_;
};

TEST(ThresholdViews, OneBaseCallPerInputAndPerClassThresholds) {
  int calls = 0;
  auto shared = std::make_shared<SharedDetections>(std::make_unique<Fixed>(&calls));
  ThresholdView low(shared, {0.0f, 0.0f, 0.0f}), mid(shared, {0.5f, 0.5f, 0.5f}),
      mixed(shared, {0.2f, 0.9f, 0.81f});
  DetectorInput a;
  a.time_s = 1.0;
  EXPECT_EQ(low.Detect(a).size(), 3u);
  EXPECT_EQ(mid.Detect(a).size(), 2u);  // 0.5 is kept at 0.5
  const std::vector<Detection> m = mixed.Detect(a);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].cls, FeatureClass::kClosedRoom);
  EXPECT_EQ(calls, 1);
  // Another time, or the same time with another map (the explored pass): a new base call.
  DetectorInput b = a;
  b.time_s = 2.0;
  mid.Detect(b);
  low.Detect(b);
  EXPECT_EQ(calls, 2);
  DetectorInput c = b;
  c.gmap.cells = {1};
  c.gmap.width_px = c.gmap.height_px = 1;
  low.Detect(c);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(shared->base_calls(), 3);
  EXPECT_EQ(mixed.Name(), "fixed@0.20,0.90,0.81");
}

}  // namespace
}  // namespace navfeat::infer::eval
