#include "sim/world/render.h"

#include <opencv2/imgproc.hpp>

#include "common/error.h"

namespace navfeat::sim::world {
namespace {

const cv::Scalar kOpenPanel(0, 0, 255), kClosedPanel(0, 0, 140);
const cv::Scalar kBeam(255, 220, 170), kReturn(200, 80, 0), kSensor(0, 170, 0);

}  // namespace

cv::Point2d ToPixel(const common::map::OccupancyGrid& grid, const Eigen::Vector2d& p_m, int scale) {
  const Eigen::Vector2d q = grid.WorldToGrid(p_m);
  return {q.x() * scale, (grid.height() - q.y()) * scale};
}

cv::Mat RenderGrid(const common::map::OccupancyGrid& grid, int scale) {
  if (scale < 1) throw common::Error("render: scale must be >= 1");
  cv::Mat img(grid.height() * scale, grid.width() * scale, CV_8UC3);
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < grid.width(); ++ix) {
      const int8_t v = grid.at(ix, iy);
      // Occupancy percent to grey: 0 -> white, 100 -> black; unknown mid grey.
      const uint8_t g = v < 0 ? 180 : static_cast<uint8_t>(255 - (v * 255) / 100);
      const cv::Rect r(ix * scale, (grid.height() - 1 - iy) * scale, scale, scale);
      img(r).setTo(cv::Scalar(g, g, g));
    }
  }
  return img;
}

cv::Mat RenderWorld(const World& world, const std::vector<Scan>& scans, int scale) {
  const common::map::OccupancyGrid& grid = world.grid();
  cv::Mat img = RenderGrid(grid, scale);
  constexpr int kShift = 4;  // sub-pixel drawing
  auto px = [&](const Eigen::Vector2d& p) {
    const cv::Point2d q = ToPixel(grid, p, scale);
    return cv::Point(cvRound(q.x * (1 << kShift)), cvRound(q.y * (1 << kShift)));
  };
  for (const Scan& s : scans) {
    const Eigen::Vector2d o = s.sensor_pose.head<2>();
    for (int i = 0; i < int(s.ranges_m.size()); ++i) {
      cv::line(img, px(o), px(s.Endpoint(i)), kBeam, 1, cv::LINE_AA, kShift);
    }
    for (int i = 0; i < int(s.ranges_m.size()); ++i) {
      if (s.ranges_m[i] >= s.max_range_m) continue;
      cv::circle(img, px(s.Endpoint(i)), std::max(1, scale / 2) << kShift, kReturn, cv::FILLED,
                 cv::LINE_AA, kShift);
    }
    const Eigen::Vector2d head =
        o + 0.5 * Eigen::Vector2d(std::cos(s.sensor_pose.z()), std::sin(s.sensor_pose.z()));
    cv::line(img, px(o), px(head), kSensor, std::max(1, scale / 2), cv::LINE_AA, kShift);
    cv::circle(img, px(o), std::max(2, scale) << kShift, kSensor, cv::FILLED, cv::LINE_AA, kShift);
  }
  for (const DoorState& d : world.doors()) {
    std::vector<cv::Point> poly;
    for (const Eigen::Vector2d& c : d.panel.Corners()) poly.push_back(px(c));
    cv::fillConvexPoly(img, poly, d.open ? kOpenPanel : kClosedPanel, cv::LINE_AA, kShift);
  }
  return img;
}

}  // namespace navfeat::sim::world
