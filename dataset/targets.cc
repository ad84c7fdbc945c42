#include "dataset/targets.h"

#include <algorithm>
#include <cmath>

namespace navfeat::dataset {

bool LocateInGrid(const Eigen::Vector2d& p_m, const GridOptions& grid, int& row, int& col,
                  double& x, double& y) {
  // Normalised image coordinates of the crop (frame.h: u = W/2 - y/res, v = H/2 - x/res).
  const double u = (0.5 - p_m.y() / grid.crop_m) * grid.cells;
  const double v = (0.5 - p_m.x() / grid.crop_m) * grid.cells;
  if (!(u >= 0 && v >= 0 && u < grid.cells && v < grid.cells)) return false;
  col = std::min(static_cast<int>(std::floor(u)), grid.cells - 1);
  row = std::min(static_cast<int>(std::floor(v)), grid.cells - 1);
  x = u - col;
  y = v - row;
  return true;
}

Eigen::Vector2d GridToRobot(int row, int col, double x, double y, const GridOptions& grid) {
  const double u = (col + x) / grid.cells, v = (row + y) / grid.cells;
  return {(0.5 - v) * grid.crop_m, (0.5 - u) * grid.crop_m};
}

EncodeStats EncodeTargets(const std::vector<FrameFeature>& features, const GridOptions& grid,
                          float* out) {
  EncodeStats stats;
  std::fill(out, out + grid.size(), 0.0f);
  // The kept feature per cell: distance to the centre and class, for the tie rule.
  std::vector<double> best_d2(static_cast<size_t>(grid.cells) * grid.cells, -1.0);
  std::vector<int> best_cls(best_d2.size(), 0);
  for (const FrameFeature& f : features) {
    int row, col;
    double x, y;
    if (!LocateInGrid(f.position_m, grid, row, col, x, y)) {
      ++stats.outside;
      continue;
    }
    const size_t cell = static_cast<size_t>(row) * grid.cells + col;
    const double d2 = (x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5);
    const int cls = static_cast<int>(f.cls);
    if (best_d2[cell] >= 0.0) {
      ++stats.collisions;
      if (d2 > best_d2[cell] || (d2 == best_d2[cell] && cls >= best_cls[cell])) continue;
    } else {
      ++stats.encoded;
    }
    best_d2[cell] = d2;
    best_cls[cell] = cls;
    float* v = out + cell * kTargetChannels;
    v[0] = 1.0f;
    v[1] = static_cast<float>(x);
    v[2] = static_cast<float>(y);
    v[3] = v[4] = v[5] = 0.0f;
    v[3 + cls] = 1.0f;
  }
  return stats;
}

std::vector<Detection> DecodeTargets(const float* values, const GridOptions& grid,
                                     float threshold) {
  std::vector<Detection> out;
  for (int row = 0; row < grid.cells; ++row) {
    for (int col = 0; col < grid.cells; ++col) {
      const float* v = values + (static_cast<size_t>(row) * grid.cells + col) * kTargetChannels;
      Detection d;
      int best = 0;
      for (int k = 0; k < 3; ++k) {
        d.class_probability[k] = v[3 + k] * v[0];
        if (d.class_probability[k] > d.class_probability[best]) best = k;
      }
      if (d.class_probability[best] < threshold) continue;
      d.cls = static_cast<FeatureClass>(best);
      d.probability = d.class_probability[best];
      d.row = row;
      d.col = col;
      d.position_m =
          GridToRobot(row, col, std::clamp(v[1], 0.0f, 1.0f), std::clamp(v[2], 0.0f, 1.0f), grid);
      out.push_back(d);
    }
  }
  return out;
}

}  // namespace navfeat::dataset
