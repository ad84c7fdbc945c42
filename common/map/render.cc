#include "common/map/render.h"

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <vector>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::common::map {
namespace {

const cv::Scalar kTrainColor(0, 140, 255);
const cv::Scalar kValColor(170, 170, 0);
const cv::Scalar kTestColor(0, 0, 220);
const cv::Scalar kText(30, 30, 30);

cv::Scalar SplitColor(Split s) {
  return s == Split::kTrain ? kTrainColor : s == Split::kVal ? kValColor : kTestColor;
}

cv::Scalar ClassColor(FeatureClass c) {
  return c == FeatureClass::kClosedRoom ? kClosedRoomColor
         : c == FeatureClass::kOpenRoom ? kOpenRoomColor
                                        : kCorridorColor;
}

// Maps world points into the image of the cell window [x0, x1) x [y0, y1).
struct View {
  const OccupancyGrid& g;
  int x0, y0, x1, y1, scale;
  cv::Point2d ToImage(const Eigen::Vector2d& world_m) const {
    const Eigen::Vector2d q = g.WorldToGrid(world_m);
    return {(q.x() - x0) * scale, (y1 - q.y()) * scale};
  }
  cv::Point ToPixel(const Eigen::Vector2d& world_m) const {
    const cv::Point2d p = ToImage(world_m);
    return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
  }
};

void DrawMarker(cv::Mat& img, FeatureClass c, cv::Point p, int r) {
  const cv::Scalar col = ClassColor(c);
  if (c == FeatureClass::kClosedRoom) {
    cv::circle(img, p, r, col, cv::FILLED, cv::LINE_AA);
    cv::circle(img, p, r, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  } else if (c == FeatureClass::kOpenRoom) {
    std::vector<cv::Point> d = {
        {p.x, p.y - r - 1}, {p.x + r + 1, p.y}, {p.x, p.y + r + 1}, {p.x - r - 1, p.y}};
    cv::fillConvexPoly(img, d, col, cv::LINE_AA);
    cv::polylines(img, d, true, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  } else {
    cv::rectangle(img, {p.x - r, p.y - r}, {p.x + r, p.y + r}, col, cv::FILLED);
    cv::rectangle(img, {p.x - r, p.y - r}, {p.x + r, p.y + r}, cv::Scalar(255, 255, 255), 1);
  }
}

std::string MetresText(double m) {
  std::ostringstream o;
  o << m << " m";
  return o.str();
}

void DrawFooter(cv::Mat& img, int top, double px_per_m) {
  const int y = top + kFooterPx / 2;
  int x = 8;
  auto text = [&](const std::string& s) {
    cv::putText(img, s, {x, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kText, 1, cv::LINE_AA);
    x += cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, nullptr).width + 14;
  };
  for (FeatureClass c :
       {FeatureClass::kClosedRoom, FeatureClass::kOpenRoom, FeatureClass::kCorridor}) {
    DrawMarker(img, c, {x + 6, y}, 6);
    x += 18;
    text(c == FeatureClass::kClosedRoom ? "closed room"
         : c == FeatureClass::kOpenRoom ? "open room"
                                        : "corridor");
  }
  for (Split s : {Split::kTrain, Split::kVal, Split::kTest}) {
    cv::line(img, {x, y}, {x + 16, y}, SplitColor(s), 2);
    x += 22;
    text(ToString(s));
  }
  // Scale bar: the largest 1-2-5 length that fits in 160 px.
  double len_m = 0.1;
  for (double base = 0.1; base < 1e4; base *= 10) {
    for (double f : {1.0, 2.0, 5.0}) {
      if (base * f * px_per_m <= 160) len_m = base * f;
    }
  }
  const int bar = static_cast<int>(std::lround(len_m * px_per_m));
  const int bx = std::max(x + 10, img.cols - bar - 70);
  cv::rectangle(img, {bx, y - 3}, {bx + bar, y + 3}, kText, cv::FILLED);
  cv::line(img, {bx, y - 7}, {bx, y + 7}, kText, 1);
  cv::line(img, {bx + bar, y - 7}, {bx + bar, y + 7}, kText, 1);
  cv::putText(img, MetresText(len_m), {bx + bar + 6, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kText,
              1, cv::LINE_AA);
}

}  // namespace

cv::Mat RenderMap(const OccupancyGrid& g, const MapLabels* labels, const RenderOptions& opt) {
  if (opt.scale < 1 || opt.scale > 32) {
    throw common::Error("map render: scale " + std::to_string(opt.scale) + " is outside 1..32");
  }
  int x0 = 0, y0 = 0, x1 = g.width(), y1 = g.height();
  if (opt.crop_m) {
    // Bounding box, in cells, of the crop's corners (the map may be rotated).
    const Eigen::Vector4d& c = *opt.crop_m;
    double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(c[0], c[1]), Eigen::Vector2d(c[2], c[1]),
                                     Eigen::Vector2d(c[0], c[3]), Eigen::Vector2d(c[2], c[3])}) {
      const Eigen::Vector2d q = g.WorldToGrid(p);
      lo_x = std::min(lo_x, q.x()), lo_y = std::min(lo_y, q.y());
      hi_x = std::max(hi_x, q.x()), hi_y = std::max(hi_y, q.y());
    }
    x0 = std::max(0, static_cast<int>(std::floor(lo_x)));
    y0 = std::max(0, static_cast<int>(std::floor(lo_y)));
    x1 = std::min(g.width(), static_cast<int>(std::ceil(hi_x)));
    y1 = std::min(g.height(), static_cast<int>(std::ceil(hi_y)));
    if (x1 <= x0 || y1 <= y0) throw common::Error("map render: the crop does not overlap the map");
  }
  const int s = opt.scale;
  const int map_w = (x1 - x0) * s, map_h = (y1 - y0) * s;
  cv::Mat img(map_h + kFooterPx, std::max(map_w, kMinCanvasWidthPx), CV_8UC3,
              cv::Scalar(235, 235, 235));
  for (int iy = y0; iy < y1; ++iy) {
    for (int ix = x0; ix < x1; ++ix) {
      const int8_t v = g.at(ix, iy);
      uint8_t shade;
      if (v < 0) {
        shade = 180;
      } else if (g.IsOccupied(ix, iy)) {
        shade = 0;
      } else if (g.IsFree(ix, iy)) {
        shade = 255;
      } else {
        shade = static_cast<uint8_t>(std::lround(255 - 2.55 * std::min<int>(v, 100)));
      }
      const cv::Rect r((ix - x0) * s, (y1 - 1 - iy) * s, s, s);
      img(r).setTo(cv::Scalar(shade, shade, shade));
    }
  }
  const View view{g, x0, y0, x1, y1, s};
  cv::Mat map_area = img(cv::Rect(0, 0, map_w, map_h));
  if (opt.grid_step_m > 0) {
    // World grid lines, clipped to the map area; labelled every line.
    const Eigen::Vector2d a = g.GridToWorld({x0, y0}), b = g.GridToWorld({x1, y1});
    const double wx0 = std::min(a.x(), b.x()), wx1 = std::max(a.x(), b.x());
    const double wy0 = std::min(a.y(), b.y()), wy1 = std::max(a.y(), b.y());
    const cv::Scalar col(80, 200, 230);
    for (double x = std::ceil(wx0 / opt.grid_step_m) * opt.grid_step_m; x <= wx1;
         x += opt.grid_step_m) {
      cv::line(map_area, view.ToPixel({x, wy0}), view.ToPixel({x, wy1}), col, 1);
      std::ostringstream t;
      t << x;
      cv::putText(map_area, t.str(), view.ToPixel({x, wy1}) + cv::Point(2, 12),
                  cv::FONT_HERSHEY_PLAIN, 0.8, cv::Scalar(0, 120, 200), 1);
    }
    for (double y = std::ceil(wy0 / opt.grid_step_m) * opt.grid_step_m; y <= wy1;
         y += opt.grid_step_m) {
      cv::line(map_area, view.ToPixel({wx0, y}), view.ToPixel({wx1, y}), col, 1);
      std::ostringstream t;
      t << y;
      cv::putText(map_area, t.str(), view.ToPixel({wx0, y}) + cv::Point(2, -2),
                  cv::FONT_HERSHEY_PLAIN, 0.8, cv::Scalar(0, 120, 200), 1);
    }
  }
  if (labels) {
    for (const SplitRegion& r : labels->regions) {
      if (r.polygon_m.empty()) continue;
      std::vector<cv::Point> pts;
      Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
      for (const Eigen::Vector2d& p : r.polygon_m) {
        pts.push_back(view.ToPixel(p));
        centroid += p / r.polygon_m.size();
      }
      cv::polylines(map_area, pts, true, SplitColor(r.split), std::max(2, s / 2), cv::LINE_AA);
      cv::putText(map_area, ToString(r.split), view.ToPixel(centroid), cv::FONT_HERSHEY_SIMPLEX,
                  0.8, SplitColor(r.split), 2, cv::LINE_AA);
    }
    const int radius = std::max(3, static_cast<int>(std::lround(0.22 / g.resolution_m() * s)));
    for (const Feature& f : labels->features) {
      if (f.door) {
        const cv::Point a = view.ToPixel(f.door->jamb_a_m), b = view.ToPixel(f.door->jamb_b_m);
        cv::line(map_area, a, b, ClassColor(f.cls), std::max(2, s / 2), cv::LINE_AA);
        cv::circle(map_area, a, std::max(2, radius / 2), ClassColor(f.cls), 1, cv::LINE_AA);
        cv::circle(map_area, b, std::max(2, radius / 2), ClassColor(f.cls), 1, cv::LINE_AA);
      }
    }
    for (const Feature& f : labels->features) {
      const cv::Point p = view.ToPixel(f.position_m);
      DrawMarker(map_area, f.cls, p, radius);
      if (opt.show_ids) {
        cv::putText(map_area, f.id, p + cv::Point(radius + 2, -radius - 2),
                    cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 160), 1, cv::LINE_AA);
      }
    }
  }
  DrawFooter(img, map_h, s / g.resolution_m());
  return img;
}

void WritePng(const cv::Mat& image, const std::string& path) {
  std::vector<uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes)) {
    throw common::FileError(path, "", "cannot encode PNG");
  }
  common::WriteFileAtomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace navfeat::common::map
