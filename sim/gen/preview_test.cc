#include "sim/gen/preview.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace navfeat::sim::gen {
namespace {

TEST(PreviewTest, DrawsCellsTopDownAndLabelsInTheirColours) {
  common::map::OccupancyGrid g(40, 20, common::map::MapInfo{}, common::map::kFree);
  g.at(0, 0) = common::map::kOccupied;   // bottom-left cell -> last image row
  g.at(39, 19) = common::map::kUnknown;  // top-right -> first row
  common::map::MapLabels labels;
  common::map::Feature f;
  f.cls = common::map::FeatureClass::kCorridor;
  f.position_m = Eigen::Vector2d(1.0, 0.5);  // cell (20, 10)
  labels.features.push_back(f);
  const cv::Mat img = RenderPreview(g, labels, 2);
  ASSERT_EQ(img.cols, 80);
  ASSERT_EQ(img.rows, 40);
  EXPECT_EQ(img.at<cv::Vec3b>(39, 0), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(img.at<cv::Vec3b>(0, 79), cv::Vec3b(205, 205, 205));
  EXPECT_EQ(img.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 255, 255));
  // The corridor square's outline, 8 px (4 * scale) left of the label.
  EXPECT_EQ(img.at<cv::Vec3b>(20, 32), cv::Vec3b(200, 0, 160));
  const std::string png = ::testing::TempDir() + "/preview_test.png";
  WritePreview(g, labels, 1, png, {0.0, 0.0, 1.0, 0.5});
  EXPECT_GT(std::filesystem::file_size(png), 0u);
}

}  // namespace
}  // namespace navfeat::sim::gen
