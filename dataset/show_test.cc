#include "dataset/show.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "dataset/test_frames.h"

namespace navfeat::dataset {
namespace {

TEST(ShowTest, PanelsAndLabelColours) {
  Frame f = testing::TinyFrame();
  f.features.resize(1);
  f.features[0].cls = FeatureClass::kCorridor;
  f.features[0].door.reset();
  f.features[0].position_m = {2.0, 0.0};
  const cv::Mat img = RenderFrame(f, Similarity{}, InputOptions{}, GridOptions{}, "caption");
  EXPECT_EQ(img.rows, 488 + 28);
  EXPECT_EQ(img.cols, 4 * 488 + 18);
  // 2 m ahead in the 8 m laser panel: column 244, row 244 - 2 / 8 * 488 = 122; the ring of
  // radius 7 passes through (122, 251), in the corridor colour.
  const cv::Vec3b ring = img.at<cv::Vec3b>(28 + 122, 244 + 7);
  EXPECT_EQ(ring, cv::Vec3b(170, 40, 160));
  // Same place in the GMap panel.
  EXPECT_EQ(img.at<cv::Vec3b>(28 + 122, 494 + 244 + 7), cv::Vec3b(170, 40, 160));
  // The targets panel: the label's cell (1, 2) is tinted, the robot's cell (2, 2) is not.
  const int x0 = 3 * 494;
  EXPECT_NE(img.at<cv::Vec3b>(28 + 100, x0 + 200), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(img.at<cv::Vec3b>(28 + 250, x0 + 200), cv::Vec3b(255, 255, 255));
}

TEST(ShowTest, WritesAReadablePng) {
  testing::TempDir dir;
  const cv::Mat img =
      RenderFrame(testing::TinyFrame(), Similarity{}, InputOptions{}, GridOptions{}, "x");
  WriteFramePng(dir.File("f.png"), img);
  const cv::Mat back = cv::imread(dir.File("f.png"));
  ASSERT_EQ(back.size(), img.size());
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace navfeat::dataset
