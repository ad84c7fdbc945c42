#include "dataset/observability.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "dataset/augment.h"
#include "dataset/frame.h"

namespace navfeat::dataset {

const char* ObservedInName(ObservedIn which) {
  switch (which) {
    case ObservedIn::kAll:
      return "all";
    case ObservedIn::kLaser:
      return "laser";
    case ObservedIn::kGmap:
      return "gmap";
    case ObservedIn::kLaserOrGmap:
      return "laser-or-gmap";
  }
  return "all";
}

std::optional<ObservedIn> ParseObservedIn(const std::string& text) {
  for (ObservedIn w :
       {ObservedIn::kAll, ObservedIn::kLaser, ObservedIn::kGmap, ObservedIn::kLaserOrGmap}) {
    if (text == ObservedInName(w)) return w;
  }
  return std::nullopt;
}

double KnownFraction(const float* image, int size_px, double res_m, const Eigen::Vector2d& p_m,
                     const ObservabilityOptions& o) {
  const Eigen::Vector2d uv = RobotToImage(p_m, size_px, size_px, res_m);
  const double r_px = o.radius_m / res_m;
  // Pixel (row, col) has its centre at (col + 0.5, row + 0.5) in image coordinates.
  const int c0 = std::max(0, static_cast<int>(std::floor(uv.x() - r_px - 0.5)));
  const int c1 = std::min(size_px - 1, static_cast<int>(std::ceil(uv.x() + r_px - 0.5)));
  const int r0 = std::max(0, static_cast<int>(std::floor(uv.y() - r_px - 0.5)));
  const int r1 = std::min(size_px - 1, static_cast<int>(std::ceil(uv.y() + r_px - 0.5)));
  int inside = 0, known = 0;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const double du = c + 0.5 - uv.x(), dv = r + 0.5 - uv.y();
      if (du * du + dv * dv > r_px * r_px) continue;
      ++inside;
      const float v = image[static_cast<size_t>(r) * size_px + c];
      if (std::abs(v - kUnknownValue) > o.unknown_tolerance) ++known;
    }
  }
  return inside == 0 ? 0.0 : static_cast<double>(known) / inside;
}

bool ObservableIn(const float* image, int size_px, double res_m, const Eigen::Vector2d& p_m,
                  const ObservabilityOptions& o) {
  return KnownFraction(image, size_px, res_m, p_m, o) >= o.min_known_fraction;
}

bool LabelObservable(ObservedIn which, const float* laser, const float* gmap, int size_px,
                     double res_m, const Eigen::Vector2d& p_m, const ObservabilityOptions& o) {
  auto in = [&](const float* image, const char* name) {
    if (!image) throw common::Error(std::string("LabelObservable: no ") + name + " image");
    return ObservableIn(image, size_px, res_m, p_m, o);
  };
  switch (which) {
    case ObservedIn::kAll:
      return true;
    case ObservedIn::kLaser:
      return in(laser, "laser");
    case ObservedIn::kGmap:
      return in(gmap, "GMap");
    case ObservedIn::kLaserOrGmap:
      return in(laser, "laser") || in(gmap, "GMap");
  }
  return true;
}

}  // namespace navfeat::dataset
