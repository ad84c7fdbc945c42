#include "dataset/augment.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

namespace navfeat::dataset {
namespace {

enum : uint8_t { kUnknownCell = 0, kFreeCell = 1, kHitCell = 2 };

// Liang–Barsky: the parameter interval [t0, t1] of p0 + t (p1 - p0), t in [0, 1], inside
// [0, size] x [0, size]; false if the segment misses the box.
bool ClipToBox(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, double size, double& t0,
               double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Eigen::Vector2d d = p1 - p0;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {p0.x(), size - p0.x(), p0.y(), size - p0.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
    } else {
      const double r = q[k] / p[k];
      if (p[k] < 0.0) {
        t0 = std::max(t0, r);
      } else {
        t1 = std::min(t1, r);
      }
    }
  }
  return t0 <= t1;
}

// Marks free every pixel the segment a -> b (image coordinates) crosses: Amanatides & Woo's
// exact grid traversal of the part of the segment inside the image.
void MarkFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int size, uint8_t* cells) {
  double t0, t1;
  if (!ClipToBox(a, b, size, t0, t1)) return;
  const Eigen::Vector2d p0 = a + t0 * (b - a), p1 = a + t1 * (b - a);
  const Eigen::Vector2d d = p1 - p0;
  int ix = std::clamp(static_cast<int>(std::floor(p0.x())), 0, size - 1);
  int iy = std::clamp(static_cast<int>(std::floor(p0.y())), 0, size - 1);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  // Parameter t runs from 0 at p0 to 1 at p1.
  double tmx = d.x() > 0 ? (ix + 1 - p0.x()) / d.x() : d.x() < 0 ? (ix - p0.x()) / d.x() : kInf;
  double tmy = d.y() > 0 ? (iy + 1 - p0.y()) / d.y() : d.y() < 0 ? (iy - p0.y()) / d.y() : kInf;
  const double dtx = d.x() != 0 ? 1.0 / std::abs(d.x()) : kInf;
  const double dty = d.y() != 0 ? 1.0 / std::abs(d.y()) : kInf;
  while (true) {
    uint8_t& c = cells[static_cast<size_t>(iy) * size + ix];
    if (c == kUnknownCell) c = kFreeCell;
    if (std::min(tmx, tmy) >= 1.0) break;
    if (tmx < tmy) {
      ix += sx;
      tmx += dtx;
    } else {
      iy += sy;
      tmy += dty;
    }
    if (ix < 0 || iy < 0 || ix >= size || iy >= size) break;
  }
}

}  // namespace

Similarity SampleAugmentation(const AugmentOptions& o, common::Rng& rng) {
  Similarity t;
  t.rotation_rad = rng.Uniform(-o.max_rotation_rad, o.max_rotation_rad);
  t.translation_m.x() = rng.Uniform(-o.max_translation_m, o.max_translation_m);
  t.translation_m.y() = rng.Uniform(-o.max_translation_m, o.max_translation_m);
  t.scale = rng.Uniform(o.min_scale, o.max_scale);
  return t;
}

void RasterizeScan(const LaserScan& scan, const Similarity& t, const InputOptions& input,
                   float* out) {
  const int n = input.size_px;
  const double res = input.resolution_m();
  std::vector<uint8_t> cells(static_cast<size_t>(n) * n, kUnknownCell);
  std::vector<Eigen::Vector2d> hits;
  hits.reserve(scan.ranges_m.size());
  const Eigen::Vector2d origin_r = scan.sensor_pose.head<2>();
  const Eigen::Vector2d origin = RobotToImage(t.Apply(origin_r), n, n, res);
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const float r = scan.ranges_m[i];
    const bool finite = std::isfinite(r);
    if (finite && r < scan.range_min_m) continue;  // invalid reading
    const bool hit = finite && r < scan.range_max_m;
    const double len = hit ? r : scan.range_max_m;
    const double th = scan.sensor_pose.z() + scan.angles_rad[i];
    const Eigen::Vector2d end_r = origin_r + len * Eigen::Vector2d(std::cos(th), std::sin(th));
    const Eigen::Vector2d end = RobotToImage(t.Apply(end_r), n, n, res);
    MarkFree(origin, end, n, cells.data());
    if (hit) hits.push_back(end);
  }
  // Hits last, so a later beam's free space never erases an earlier beam's hit.
  for (const Eigen::Vector2d& h : hits) {
    const double fx = std::floor(h.x()), fy = std::floor(h.y());
    if (fx >= 0 && fy >= 0 && fx < n && fy < n) {
      cells[static_cast<size_t>(fy) * n + static_cast<size_t>(fx)] = kHitCell;
    }
  }
  constexpr float kValue[3] = {kUnknownValue, kFreeValue, kOccupiedValue};
  for (size_t k = 0; k < cells.size(); ++k) out[k] = kValue[cells[k]];
}

void ResampleLocalMap(const LocalMap& map, const Similarity& t, const InputOptions& input,
                      float* out) {
  const int n = input.size_px;
  const double res = input.resolution_m();
  const int h = map.height_px, w = map.width_px;
  std::array<float, 256> lut;
  for (int v = 0; v < 256; ++v) lut[v] = EncodeOccupancy(static_cast<int8_t>(v));
  const int8_t* src = map.cells.data();
  // Output pixel (c, r) -> source sample point (x, y) in pixel-index units (pixel centres at
  // integers) is affine: evaluate it at three pixels.
  auto source = [&](double c, double r) {
    const Eigen::Vector2d q = ImageToRobot({c + 0.5, r + 0.5}, n, n, res);
    return Eigen::Vector2d(RobotToImage(t.Invert(q), h, w, map.resolution_m) -
                           Eigen::Vector2d(0.5, 0.5));
  };
  const Eigen::Vector2d s00 = source(0, 0), dc = source(1, 0) - s00, dr = source(0, 1) - s00;
  auto tap = [&](int x, int y) {
    return (x >= 0 && y >= 0 && x < w && y < h)
               ? lut[static_cast<uint8_t>(src[static_cast<size_t>(y) * w + x])]
               : kUnknownValue;
  };
  // floor() of a double is a library call on baseline x86-64; truncating after an offset
  // that makes every reachable coordinate positive is the same and several times faster.
  constexpr double kOffset = 1 << 20;
  for (int r = 0; r < n; ++r) {
    const double x_row = s00.x() + r * dr.x() + kOffset, y_row = s00.y() + r * dr.y() + kOffset;
    float* row_out = out + static_cast<size_t>(r) * n;
    for (int c = 0; c < n; ++c) {
      const double sx = x_row + c * dc.x(), sy = y_row + c * dc.y();
      const auto ix = static_cast<int64_t>(sx), iy = static_cast<int64_t>(sy);
      const float ax = static_cast<float>(sx - ix), ay = static_cast<float>(sy - iy);
      const int x0 = static_cast<int>(ix - (1 << 20)), y0 = static_cast<int>(iy - (1 << 20));
      float v00, v01, v10, v11;
      if (x0 >= 0 && y0 >= 0 && x0 + 1 < w && y0 + 1 < h) {
        const int8_t* p = src + static_cast<size_t>(y0) * w + x0;
        v00 = lut[static_cast<uint8_t>(p[0])];
        v01 = lut[static_cast<uint8_t>(p[1])];
        v10 = lut[static_cast<uint8_t>(p[w])];
        v11 = lut[static_cast<uint8_t>(p[w + 1])];
      } else {
        v00 = tap(x0, y0);
        v01 = tap(x0 + 1, y0);
        v10 = tap(x0, y0 + 1);
        v11 = tap(x0 + 1, y0 + 1);
      }
      const float top = v00 + ax * (v01 - v00), bottom = v10 + ax * (v11 - v10);
      row_out[c] = top + ay * (bottom - top);
    }
  }
}

std::vector<FrameFeature> TransformFeatures(const std::vector<FrameFeature>& features,
                                            const Similarity& t) {
  std::vector<FrameFeature> out = features;
  for (FrameFeature& f : out) {
    f.position_m = t.Apply(f.position_m);
    if (f.door) {
      f.door->jamb_a_m = t.Apply(f.door->jamb_a_m);
      f.door->jamb_b_m = t.Apply(f.door->jamb_b_m);
    }
  }
  return out;
}

Sample MakeSample(const Frame& frame, const Similarity& t, const InputOptions& input) {
  Sample s;
  const size_t px = static_cast<size_t>(input.size_px) * input.size_px;
  s.laser.resize(px);
  s.gmap.resize(px);
  RasterizeScan(frame.scan, t, input, s.laser.data());
  ResampleLocalMap(frame.gmap, t, input, s.gmap.data());
  s.features = TransformFeatures(frame.features, t);
  s.transform = t;
  return s;
}

}  // namespace navfeat::dataset
