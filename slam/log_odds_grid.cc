#include "slam/log_odds_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace navfeat::slam {

namespace {

// Calls visit(ix, iy) for every cell the segment a -> b (grid units) crosses, in order,
// the cell of b last (Amanatides & Woo 1987).
template <typename Visit>
void Traverse(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Visit&& visit) {
  int ix = static_cast<int>(std::floor(a.x())), iy = static_cast<int>(std::floor(a.y()));
  const int ex = static_cast<int>(std::floor(b.x())), ey = static_cast<int>(std::floor(b.y()));
  const Eigen::Vector2d d = b - a;
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dtx = d.x() != 0 ? std::abs(1.0 / d.x()) : inf;
  const double dty = d.y() != 0 ? std::abs(1.0 / d.y()) : inf;
  double tx = d.x() != 0 ? (sx > 0 ? (ix + 1 - a.x()) : (a.x() - ix)) * dtx : inf;
  double ty = d.y() != 0 ? (sy > 0 ? (iy + 1 - a.y()) : (a.y() - iy)) * dty : inf;
  // The exact count of cells crossed bounds the loop even when rounding misleads it.
  int steps = std::abs(ex - ix) + std::abs(ey - iy);
  visit(ix, iy);
  for (; steps > 0; --steps) {
    if (tx < ty) {
      ix += sx;
      tx += dtx;
    } else {
      iy += sy;
      ty += dty;
    }
    visit(ix, iy);
  }
}

}  // namespace

LogOddsGrid::LogOddsGrid(const LogOddsOptions& options) : options_(options) {
  if (!(options.resolution_m > 0)) throw common::Error("LogOddsGrid: resolution must be > 0");
  if (options.with_field) {
    kernel_radius_ = std::max(1, static_cast<int>(std::ceil(2.0 * options.field_sigma_cells)));
    // Weights normalised by the 1D sum, so a straight one-cell wall peaks near 1.
    double line_sum = 0.0;
    for (int i = -kernel_radius_; i <= kernel_radius_; ++i) {
      line_sum += std::exp(-0.5 * i * i / (options.field_sigma_cells * options.field_sigma_cells));
    }
    for (int j = -kernel_radius_; j <= kernel_radius_; ++j) {
      for (int i = -kernel_radius_; i <= kernel_radius_; ++i) {
        const double r2 = i * i + j * j;
        kernel_.push_back(static_cast<float>(
            std::exp(-0.5 * r2 / (options.field_sigma_cells * options.field_sigma_cells)) /
            line_sum));
      }
    }
    levels_.resize(std::max(1, options.pyramid_levels + 1));
  }
}

float LogOddsGrid::Occupied(float l) { return l > 0 ? 1.0f / (1.0f + std::exp(-l)) : 0.0f; }

float LogOddsGrid::LogOdds(int ix, int iy) const {
  if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_ || log_odds_.empty()) return 0.0f;
  return log_odds_[static_cast<size_t>(iy) * width_ + ix];
}

bool LogOddsGrid::Observed(int ix, int iy) const {
  if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_ || stamp_.empty()) return false;
  return stamp_[static_cast<size_t>(iy) * width_ + ix] != 0;
}

void LogOddsGrid::EnsureCovers(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m) {
  const double res = options_.resolution_m;
  if (width_ == 0) {
    // First scan: anchor the lattice at a whole multiple of the resolution.
    origin_m_ = Eigen::Vector2d(std::floor(lo_m.x() / res), std::floor(lo_m.y() / res)) * res;
  }
  const int lo_x = static_cast<int>(std::floor((lo_m.x() - origin_m_.x()) / res));
  const int lo_y = static_cast<int>(std::floor((lo_m.y() - origin_m_.y()) / res));
  const int hi_x = static_cast<int>(std::floor((hi_m.x() - origin_m_.x()) / res));
  const int hi_y = static_cast<int>(std::floor((hi_m.y() - origin_m_.y()) / res));
  if (width_ > 0 && lo_x >= 0 && lo_y >= 0 && hi_x < width_ && hi_y < height_) return;
  if (frozen_) throw common::Error("LogOddsGrid: insertion into a frozen grid");
  // Grow with a margin (a quarter of the size, at least 64 cells) to amortise copies.
  const int margin_x = std::max(64, width_ / 4), margin_y = std::max(64, height_ / 4);
  const int new_lo_x = lo_x < 0 ? lo_x - margin_x : 0;
  const int new_lo_y = lo_y < 0 ? lo_y - margin_y : 0;
  const int new_hi_x = hi_x >= width_ ? hi_x + margin_x : width_ - 1;
  const int new_hi_y = hi_y >= height_ ? hi_y + margin_y : height_ - 1;
  const int64_t new_w = new_hi_x - new_lo_x + 1, new_h = new_hi_y - new_lo_y + 1;
  if (new_w > 40000 || new_h > 40000) {
    throw common::Error("LogOddsGrid: map would exceed 40000 cells per side (" +
                        std::to_string(new_w) + " x " + std::to_string(new_h) + ")");
  }
  std::vector<float> lo(new_w * new_h, 0.0f);
  std::vector<uint32_t> st(new_w * new_h, 0);
  for (int y = 0; y < height_; ++y) {
    const size_t src = static_cast<size_t>(y) * width_;
    const size_t dst = static_cast<size_t>(y - new_lo_y) * new_w - new_lo_x;
    std::copy_n(log_odds_.begin() + src, width_, lo.begin() + dst);
    std::copy_n(stamp_.begin() + src, width_, st.begin() + dst);
  }
  log_odds_.swap(lo);
  stamp_.swap(st);
  origin_m_ += Eigen::Vector2d(new_lo_x, new_lo_y) * res;
  width_ = static_cast<int>(new_w);
  height_ = static_cast<int>(new_h);
  if (options_.with_field) RebuildField();
}

void LogOddsGrid::Update(size_t index, float delta, uint32_t stamp) {
  if (stamp_[index] == stamp) return;
  stamp_[index] = stamp;
  const float old_l = log_odds_[index];
  const float new_l = std::clamp(old_l + delta, options_.min, options_.max);
  log_odds_[index] = new_l;
  if (options_.with_field) {
    const float change = Occupied(new_l) - Occupied(old_l);
    if (change != 0.0f) {
      AddKernel(static_cast<int>(index % width_), static_cast<int>(index / width_), change);
    }
  }
}

void LogOddsGrid::InsertScan(const Eigen::Vector2d& sensor_m, const std::vector<Beam>& beams) {
  if (!sensor_m.allFinite()) throw common::Error("LogOddsGrid: sensor position not finite");
  Eigen::Vector2d lo = sensor_m, hi = sensor_m;
  for (const Beam& b : beams) {
    if (!b.end_m.allFinite()) continue;
    lo = lo.cwiseMin(b.end_m);
    hi = hi.cwiseMax(b.end_m);
  }
  EnsureCovers(lo, hi);
  ++scan_count_;
  const uint32_t stamp = scan_count_;
  const double res = options_.resolution_m;
  const Eigen::Vector2d a = (sensor_m - origin_m_) / res;
  // Hits first: a cell holding an obstacle is not cleared by a neighbouring beam that
  // grazes it in the same scan.
  for (const Beam& b : beams) {
    if (!b.hit || !b.end_m.allFinite()) continue;
    const Eigen::Vector2d g = (b.end_m - origin_m_) / res;
    Update(static_cast<size_t>(std::floor(g.y())) * width_ + static_cast<size_t>(std::floor(g.x())),
           options_.hit, stamp);
  }
  for (const Beam& b : beams) {
    if (!b.end_m.allFinite()) continue;
    const Eigen::Vector2d g = (b.end_m - origin_m_) / res;
    Traverse(a, g, [&](int ix, int iy) {
      Update(static_cast<size_t>(iy) * width_ + ix, options_.miss, stamp);
    });
  }
  if (options_.with_field) RefreshPyramid();
}

void LogOddsGrid::AddKernel(int ix, int iy, float amount) {
  Level& f = levels_[0];
  const int r = kernel_radius_, k = 2 * r + 1;
  for (int j = -r; j <= r; ++j) {
    const int y = iy + j;
    if (y < 0 || y >= f.height) continue;
    for (int i = -r; i <= r; ++i) {
      const int x = ix + i;
      if (x < 0 || x >= f.width) continue;
      const size_t idx = static_cast<size_t>(y) * f.width + x;
      f.cells[idx] += amount * kernel_[(j + r) * k + (i + r)];
      changed_.push_back(static_cast<int>(idx));
    }
  }
}

void LogOddsGrid::RebuildField() {
  for (size_t k = 0; k < levels_.size(); ++k) {
    Level& l = levels_[k];
    l.width = (width_ + (1 << k) - 1) >> k;
    l.height = (height_ + (1 << k) - 1) >> k;
    l.cells.assign(static_cast<size_t>(l.width) * l.height, 0.0f);
  }
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      const float o = Occupied(log_odds_[static_cast<size_t>(iy) * width_ + ix]);
      if (o != 0.0f) AddKernel(ix, iy, o);
    }
  }
  changed_.clear();
  for (size_t k = 1; k < levels_.size(); ++k) {
    const Level& c = levels_[k - 1];
    Level& p = levels_[k];
    for (int y = 0; y < c.height; ++y) {
      for (int x = 0; x < c.width; ++x) {
        float& dst = p.cells[static_cast<size_t>(y >> 1) * p.width + (x >> 1)];
        dst = std::max(dst, c.cells[static_cast<size_t>(y) * c.width + x]);
      }
    }
  }
}

void LogOddsGrid::RefreshPyramid() {
  std::vector<int> current;
  current.swap(changed_);
  for (size_t k = 1; k < levels_.size(); ++k) {
    const Level& c = levels_[k - 1];
    Level& p = levels_[k];
    std::vector<int> parents;
    parents.reserve(current.size());
    for (int idx : current) {
      parents.push_back(((idx / c.width) >> 1) * p.width + ((idx % c.width) >> 1));
    }
    std::sort(parents.begin(), parents.end());
    parents.erase(std::unique(parents.begin(), parents.end()), parents.end());
    for (int pi : parents) {
      const int px = pi % p.width, py = pi / p.width;
      float m = 0.0f;
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
          const int x = 2 * px + dx, y = 2 * py + dy;
          if (x < c.width && y < c.height)
            m = std::max(m, c.cells[static_cast<size_t>(y) * c.width + x]);
        }
      }
      p.cells[pi] = m;
    }
    current.swap(parents);
  }
}

float LogOddsGrid::FieldAt(const Eigen::Vector2d& g, Eigen::Vector2f* gradient) const {
  const Level& f = levels_[0];
  // Field samples sit at cell centres.
  const double gx = g.x() - 0.5, gy = g.y() - 0.5;
  const int x0 = static_cast<int>(std::floor(gx)), y0 = static_cast<int>(std::floor(gy));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= f.width || y0 + 1 >= f.height) {
    if (gradient) gradient->setZero();
    return 0.0f;
  }
  const float fx = static_cast<float>(gx - x0), fy = static_cast<float>(gy - y0);
  const float* row0 = &f.cells[static_cast<size_t>(y0) * f.width + x0];
  const float* row1 = row0 + f.width;
  const float v00 = row0[0], v10 = row0[1], v01 = row1[0], v11 = row1[1];
  if (gradient) {
    (*gradient)[0] = (1 - fy) * (v10 - v00) + fy * (v11 - v01);
    (*gradient)[1] = (1 - fx) * (v01 - v00) + fx * (v11 - v10);
  }
  return (1 - fy) * ((1 - fx) * v00 + fx * v10) + fy * ((1 - fx) * v01 + fx * v11);
}

void LogOddsGrid::FreezeField() {
  frozen_ = true;
  std::vector<float>().swap(log_odds_);
  std::vector<uint32_t>().swap(stamp_);
  std::vector<int>().swap(changed_);
  if (levels_.empty() || levels_[0].cells.empty()) return;
  // Crop every level to the box where the field is non-zero: the growth margins and the
  // free space the beams crossed beyond the last wall are zeros that only cost memory.
  // The box is aligned to the coarsest pooling block, so every pooled cell (and hence
  // every score) is the same as before the crop.
  const Level& f = levels_[0];
  int x0 = f.width, y0 = f.height, x1 = -1, y1 = -1;
  for (int y = 0; y < f.height; ++y) {
    const float* row = &f.cells[static_cast<size_t>(y) * f.width];
    for (int x = 0; x < f.width; ++x) {
      if (row[x] == 0.0f) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return;
  const int block = 1 << (levels_.size() - 1);
  // One cell of zeros around the box keeps bilinear lookups at its edge as they were.
  x0 = std::max(0, x0 - 1) / block * block;
  y0 = std::max(0, y0 - 1) / block * block;
  const int w = std::min(width_, (x1 + 2 + block - 1) / block * block) - x0;
  const int h = std::min(height_, (y1 + 2 + block - 1) / block * block) - y0;
  for (size_t k = 0; k < levels_.size(); ++k) {
    Level& l = levels_[k];
    Level c;
    c.width = (w + (1 << k) - 1) >> k;
    c.height = (h + (1 << k) - 1) >> k;
    c.cells.resize(static_cast<size_t>(c.width) * c.height);
    const int ox = x0 >> k, oy = y0 >> k;
    for (int y = 0; y < c.height; ++y) {
      std::copy_n(&l.cells[static_cast<size_t>(y + oy) * l.width + ox], c.width,
                  &c.cells[static_cast<size_t>(y) * c.width]);
    }
    l = std::move(c);
  }
  origin_m_ += Eigen::Vector2d(x0, y0) * options_.resolution_m;
  width_ = w;
  height_ = h;
}

size_t LogOddsGrid::MemoryBytes() const {
  size_t bytes = log_odds_.capacity() * sizeof(float) + stamp_.capacity() * sizeof(uint32_t);
  for (const Level& l : levels_) bytes += l.cells.capacity() * sizeof(float);
  return bytes;
}

common::map::OccupancyGrid LogOddsGrid::ToOccupancyGrid(double occupied_prob,
                                                        double free_prob) const {
  common::map::MapInfo info;
  info.resolution_m = options_.resolution_m;
  info.origin = Eigen::Vector3d(origin_m_.x(), origin_m_.y(), 0.0);
  common::map::OccupancyGrid grid(width_, height_, info, common::map::kUnknown);
  if (stamp_.empty()) return grid;
  const float occ_l = static_cast<float>(std::log(occupied_prob / (1 - occupied_prob)));
  const float free_l = static_cast<float>(std::log(free_prob / (1 - free_prob)));
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      const size_t i = static_cast<size_t>(iy) * width_ + ix;
      if (stamp_[i] == 0) continue;
      if (log_odds_[i] >= occ_l) {
        grid.at(ix, iy) = common::map::kOccupied;
      } else if (log_odds_[i] <= free_l) {
        grid.at(ix, iy) = common::map::kFree;
      }
    }
  }
  return grid;
}

}  // namespace navfeat::slam
