#include "sim/gen/preview.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::sim::gen {

cv::Mat RenderPreview(const common::map::OccupancyGrid& grid, const common::map::MapLabels& labels,
                      int scale) {
  scale = std::max(1, scale);
  cv::Mat img(grid.height() * scale, grid.width() * scale, CV_8UC3);
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < grid.width(); ++ix) {
      const int8_t v = grid.at(ix, iy);
      const uint8_t g = v < 0 ? 205 : static_cast<uint8_t>(255 - v * 255 / 100);
      cv::rectangle(img, cv::Rect(ix * scale, (grid.height() - 1 - iy) * scale, scale, scale),
                    cv::Scalar(g, g, g), cv::FILLED);
    }
  }
  auto px = [&](const Eigen::Vector2d& w) {
    const Eigen::Vector2d q = grid.WorldToGrid(w);
    return cv::Point(static_cast<int>(q.x() * scale),
                     static_cast<int>((grid.height() - q.y()) * scale));
  };
  const int r = std::max(3, 4 * scale);
  for (const common::map::Feature& f : labels.features) {
    cv::Scalar color = f.cls == common::map::FeatureClass::kClosedRoom ? cv::Scalar(0, 170, 0)
                       : f.cls == common::map::FeatureClass::kOpenRoom ? cv::Scalar(230, 90, 0)
                                                                       : cv::Scalar(200, 0, 160);
    if (f.door)
      cv::line(img, px(f.door->jamb_a_m), px(f.door->jamb_b_m), color, std::max(1, scale / 2));
    if (f.cls == common::map::FeatureClass::kCorridor) {
      const cv::Point c = px(f.position_m);
      cv::rectangle(img, c - cv::Point(r, r), c + cv::Point(r, r), color, std::max(1, scale / 2));
    } else {
      cv::circle(img, px(f.position_m), r, color, std::max(1, scale / 2));
    }
  }
  for (const common::map::SplitRegion& reg : labels.regions) {
    std::vector<cv::Point> pts;
    for (const auto& p : reg.polygon_m) pts.push_back(px(p));
    const cv::Scalar c =
        reg.split == common::map::Split::kTest ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 160, 255);
    cv::polylines(img, pts, true, c, std::max(1, scale));
  }
  return img;
}

void WritePreview(const common::map::OccupancyGrid& grid, const common::map::MapLabels& labels,
                  int scale, const std::string& png_path, const std::vector<double>& window_m) {
  cv::Mat img = RenderPreview(grid, labels, scale);
  if (window_m.size() == 4) {
    const Eigen::Vector2d a = grid.WorldToGrid({window_m[0], window_m[1]});
    const Eigen::Vector2d b = grid.WorldToGrid({window_m[2], window_m[3]});
    const int s = std::max(1, scale);
    cv::Rect r(static_cast<int>(std::min(a.x(), b.x()) * s),
               static_cast<int>((grid.height() - std::max(a.y(), b.y())) * s),
               static_cast<int>(std::abs(b.x() - a.x()) * s),
               static_cast<int>(std::abs(b.y() - a.y()) * s));
    r &= cv::Rect(0, 0, img.cols, img.rows);
    if (r.area() > 0) img = img(r).clone();
  }
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) {
    throw common::FileError(png_path, "", "cannot encode the preview PNG");
  }
  common::WriteFileAtomically(
      png_path, std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
}

}  // namespace navfeat::sim::gen
