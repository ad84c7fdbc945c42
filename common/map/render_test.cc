#include "common/map/render.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "common/error.h"

namespace navfeat::common::map {
namespace {

cv::Vec3b Bgr(const cv::Scalar& s) {
  return cv::Vec3b(static_cast<uint8_t>(s[0]), static_cast<uint8_t>(s[1]),
                   static_cast<uint8_t>(s[2]));
}

// 6 x 4 cells of 1 m: row iy = 3 (top) occupied, cell (5, 0) unknown, the rest free.
OccupancyGrid Map() {
  MapInfo info;
  info.resolution_m = 1.0;
  OccupancyGrid g(6, 4, info, kFree);
  for (int ix = 0; ix < 6; ++ix) g.at(ix, 3) = kOccupied;
  g.at(5, 0) = kUnknown;
  return g;
}

TEST(RenderTest, CellsNorthUpWithFooter) {
  RenderOptions opt;
  opt.scale = 10;
  const cv::Mat img = RenderMap(Map(), nullptr, opt);
  EXPECT_EQ(img.rows, 40 + kFooterPx);
  EXPECT_EQ(img.cols, kMinCanvasWidthPx);                           // padded so the legend fits
  EXPECT_EQ(img.at<cv::Vec3b>(5, 5), cv::Vec3b(0, 0, 0));           // iy = 3 is image top
  EXPECT_EQ(img.at<cv::Vec3b>(15, 5), cv::Vec3b(255, 255, 255));    // free
  EXPECT_EQ(img.at<cv::Vec3b>(35, 55), cv::Vec3b(180, 180, 180));   // unknown (5, 0)
  EXPECT_EQ(img.at<cv::Vec3b>(20, 100), cv::Vec3b(235, 235, 235));  // padding
}

TEST(RenderTest, LabelsMarkersJambsAndRegions) {
  MapLabels l;
  Feature c;
  c.id = "c1";
  c.cls = FeatureClass::kCorridor;
  c.position_m = {1.5, 1.5};  // cell (1, 1): image centre (15, 25)
  l.features.push_back(c);
  Feature d;
  d.id = "d1";
  d.cls = FeatureClass::kClosedRoom;
  d.door = Doorway{};
  d.door->jamb_a_m = {3.0, 2.5};
  d.door->jamb_b_m = {5.0, 2.5};
  d.position_m = {4.0, 2.5};
  l.features.push_back(d);
  l.regions.push_back({Split::kTest, {{0.2, 0.2}, {2.8, 0.2}, {2.8, 2.8}, {0.2, 2.8}}});
  RenderOptions opt;
  opt.scale = 10;
  const cv::Mat img = RenderMap(Map(), &l, opt);
  EXPECT_EQ(img.at<cv::Vec3b>(25, 15), Bgr(kCorridorColor));
  EXPECT_EQ(img.at<cv::Vec3b>(15, 40), Bgr(kClosedRoomColor));  // marker at (4.0, 2.5)
  EXPECT_EQ(img.at<cv::Vec3b>(15, 47), Bgr(kClosedRoomColor));  // the jamb line, past it
  EXPECT_EQ(img.at<cv::Vec3b>(32, 5), cv::Vec3b(0, 0, 220));    // test outline at y = 0.2 m
}

TEST(RenderTest, CropAndBadScale) {
  RenderOptions opt;
  opt.scale = 2;
  opt.crop_m = Eigen::Vector4d(1.0, 0.0, 3.0, 2.0);  // cells x 1..2, y 0..1
  const cv::Mat img = RenderMap(Map(), nullptr, opt);
  EXPECT_EQ(img.rows, 4 + kFooterPx);
  opt.crop_m = Eigen::Vector4d(10, 10, 12, 12);
  EXPECT_THROW(RenderMap(Map(), nullptr, opt), common::Error);
  opt.crop_m.reset();
  opt.scale = 0;
  EXPECT_THROW(RenderMap(Map(), nullptr, opt), common::Error);
}

TEST(RenderTest, WritePngRoundTrips) {
  const std::string path =
      ::testing::TempDir() + "render_test_" + std::to_string(::getpid()) + ".png";
  const cv::Mat img = RenderMap(Map(), nullptr, RenderOptions{});
  WritePng(img, path);
  const cv::Mat back = cv::imread(path, cv::IMREAD_COLOR);
  std::filesystem::remove(path);
  ASSERT_EQ(back.size(), img.size());
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace navfeat::common::map
