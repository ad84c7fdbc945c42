#include "slam/local_map.h"

#include <cmath>

#include "common/error.h"

namespace navfeat::slam {

namespace {
uint8_t Grey(int8_t v) {
  if (v < 0) return 205;
  if (v >= 65) return 0;
  if (v <= 20) return 254;
  return static_cast<uint8_t>(254 - v * 254 / 100);
}
}  // namespace

cv::Mat LocalMap(const common::map::OccupancyGrid& map, const Pose2& robot,
                 const LocalMapOptions& options) {
  if (!(options.size_m > 0) || !(options.resolution_m > 0)) {
    throw common::Error("LocalMap: size and resolution must be > 0");
  }
  const int n = static_cast<int>(std::lround(options.size_m / options.resolution_m));
  cv::Mat out(n, n, CV_8SC1, cv::Scalar(common::map::kUnknown));
  const double half = 0.5 * n, res = options.resolution_m;
  // Trigonometry once, not per pixel (it was most of a frame's cost); the same cells.
  const PoseApplier to_map = robot.Applier();
  const common::map::GridLocator locate(map);
  for (int j = 0; j < n; ++j) {
    auto* row = out.ptr<int8_t>(j);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d local((half - j - 0.5) * res, (half - i - 0.5) * res);
      const Eigen::Vector2i c = locate.Cell(to_map(local));
      row[i] = map.ValueOr(c.x(), c.y());
    }
  }
  return out;
}

cv::Mat RenderValues(const cv::Mat& values) {
  cv::Mat out(values.rows, values.cols, CV_8UC1);
  for (int j = 0; j < values.rows; ++j) {
    for (int i = 0; i < values.cols; ++i) out.at<uint8_t>(j, i) = Grey(values.at<int8_t>(j, i));
  }
  return out;
}

cv::Mat RenderMap(const common::map::OccupancyGrid& map) {
  cv::Mat out(map.height(), map.width(), CV_8UC1);
  for (int iy = 0; iy < map.height(); ++iy) {
    for (int ix = 0; ix < map.width(); ++ix) {
      out.at<uint8_t>(map.height() - 1 - iy, ix) = Grey(map.at(ix, iy));
    }
  }
  return out;
}

}  // namespace navfeat::slam
