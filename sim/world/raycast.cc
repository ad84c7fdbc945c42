#include "sim/world/raycast.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace navfeat::sim::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Jump by the clearance only when it is at least this many cells: a jump (floor, two
// boundary distances) costs about as much as four DDA steps.
constexpr uint8_t kMinJump = 4;

// Felzenszwalb–Huttenlocher 1D squared distance transform of f (n values) into d.
// "Far" is a large finite value, not infinity, so the parabola intersections stay
// finite (infinity - infinity would be NaN).
constexpr double kFar = 1e30;
void Edt1d(const double* f, int n, double* d, int* v, double* z) {
  auto meet = [&](int q, int p) {
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
  };
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    double s = meet(q, v[k]);
    while (s <= z[k]) s = meet(q, v[--k]);  // z[0] = -inf ends the loop
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

RayCaster::RayCaster(const common::map::OccupancyGrid& grid, UnknownPolicy unknown)
    : width_(grid.width()),
      height_(grid.height()),
      resolution_m_(grid.resolution_m()),
      origin_(grid.info().origin),
      outside_hit_(unknown == UnknownPolicy::kHit),
      stride_(grid.width() + 2) {
  if (width_ <= 0 || height_ <= 0) throw common::Error("RayCaster: empty grid");
  inv_resolution_ = 1.0 / resolution_m_;
  cos_o_ = std::cos(origin_.z());
  sin_o_ = std::sin(origin_.z());
  const int pw = width_ + 2, ph = height_ + 2;
  const size_t n = size_t(pw) * ph;
  code_.assign(n, outside_hit_ ? kHitCode : kExitCode);
  // Stop set for the clearance: hit cells and the padding ring (also under kFree, so a
  // jump never leaves the padded grid).
  std::vector<uint8_t> stop(n, 1);
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      const int8_t v = grid.at(ix, iy);
      const bool hit = grid.IsOccupied(ix, iy) || (v == common::map::kUnknown && outside_hit_);
      const size_t i = size_t(iy + 1) * pw + ix + 1;
      code_[i] = hit ? kHitCode : 0;
      stop[i] = hit;
    }
  }
  // Clearance = centre distance to the stop set dilated by one cell (3x3), which equals
  // the distance between the cell's square and the nearest stop square. The dilation is
  // separable: a 3-wide OR along rows, then along columns (outside the array = stop).
  std::vector<uint8_t> row_or(n);
  for (int y = 0; y < ph; ++y) {
    const uint8_t* src = &stop[size_t(y) * pw];
    uint8_t* dst = &row_or[size_t(y) * pw];
    for (int x = 0; x < pw; ++x) {
      dst[x] = (x == 0 || x == pw - 1) ? 1 : (src[x - 1] | src[x] | src[x + 1]);
    }
  }
  // Squared distances in float: exact integers below 2^24, i.e. sides up to 4096 cells
  // stay exact; beyond that the clearance is still rounded down by the byte code.
  std::vector<float> f(n);
  for (int y = 0; y < ph; ++y) {
    for (int x = 0; x < pw; ++x) {
      const size_t i = size_t(y) * pw + x;
      const bool near = y == 0 || y == ph - 1 || row_or[i - pw] || row_or[i] || row_or[i + pw];
      f[i] = near ? 0.0f : float(kFar);
    }
  }
  const int m = std::max(pw, ph);
  std::vector<double> line(m), out(m), z(m + 2);
  std::vector<int> v(m);
  for (int y = 0; y < ph; ++y) {  // rows first: contiguous
    float* r = &f[size_t(y) * pw];
    for (int x = 0; x < pw; ++x) line[x] = r[x];
    Edt1d(line.data(), pw, out.data(), v.data(), z.data());
    for (int x = 0; x < pw; ++x) r[x] = float(out[x]);
  }
  clearance_.assign(n, 0.0f);
  // Columns in blocks of kBlock, gathered row by row, so the strided pass touches each
  // cache line once instead of once per column.
  constexpr int kBlock = 16;
  std::vector<double> block(size_t(kBlock) * ph), block_out(size_t(kBlock) * ph);
  for (int x0 = 0; x0 < pw; x0 += kBlock) {
    const int nb = std::min(kBlock, pw - x0);
    for (int y = 0; y < ph; ++y) {
      for (int b = 0; b < nb; ++b) block[size_t(b) * ph + y] = f[size_t(y) * pw + x0 + b];
    }
    for (int b = 0; b < nb; ++b) {
      Edt1d(&block[size_t(b) * ph], ph, &block_out[size_t(b) * ph], v.data(), z.data());
    }
    for (int y = 0; y < ph; ++y) {
      for (int b = 0; b < nb; ++b) {
        const size_t i = size_t(y) * pw + x0 + b;
        const double c = std::sqrt(block_out[size_t(b) * ph + y]);
        clearance_[i] = static_cast<float>(c);
        if (code_[i] == 0 && c >= 1.0) {
          // ceil(c) - 1: strictly below the clearance, so a jump never lands on a stop
          // square.
          const int k = static_cast<int>(c);
          code_[i] = static_cast<uint8_t>(std::min(k - (k == c ? 1 : 0), int(kMaxSkip)));
        }
      }
    }
  }
}

bool RayCaster::IsHitCell(int ix, int iy) const {
  if (ix < -1 || iy < -1 || ix > width_ || iy > height_) return outside_hit_;
  return code_[Index(ix, iy)] == kHitCode;
}

float RayCaster::Clearance(int ix, int iy) const {
  if (ix < -1 || iy < -1 || ix > width_ || iy > height_) return 0.0f;
  return clearance_[Index(ix, iy)];
}

// Does the closed square of any hit cell contain grid point (x, y)? (Up to four cells.)
bool RayCaster::PointTouchesHit(double x, double y) const {
  const int ix = FloorToInt(x), iy = FloorToInt(y);
  if (x != ix && y != iy && ix >= -1 && iy >= -1 && ix <= width_ && iy <= height_) {
    return code_[Index(ix, iy)] == kHitCode;  // strictly inside one cell: the usual case
  }
  const int ix0 = (x == ix) ? ix - 1 : ix, iy0 = (y == iy) ? iy - 1 : iy;
  for (int cy = iy0; cy <= iy; ++cy) {
    for (int cx = ix0; cx <= ix; ++cx) {
      if (IsHitCell(cx, cy)) return true;
    }
  }
  return false;
}

// Moves an origin outside the grid onto the grid's boundary (kFree only). Returns the
// distance travelled, or +inf if the ray misses the grid.
double RayCaster::ClipToGrid(double& gx, double& gy, double dx, double dy) const {
  double t0 = 0.0, t1 = kInf;
  const double lo[2] = {0.0, 0.0}, hi[2] = {double(width_), double(height_)};
  const double o[2] = {gx, gy}, d[2] = {dx, dy};
  for (int a = 0; a < 2; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < lo[a] || o[a] > hi[a]) return kInf;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return kInf;
  gx += t0 * dx;
  gy += t0 * dy;
  // Land strictly inside for the floor() below (the boundary is free under kFree anyway).
  gx = std::clamp(gx, 0.0, std::nextafter(double(width_), 0.0));
  gy = std::clamp(gy, 0.0, std::nextafter(double(height_), 0.0));
  return t0;
}

// A ray lying exactly on a grid line touches the cells on both sides of it.
double RayCaster::CastOnGridLine(double gx, double gy, double dx, double dy,
                                 double max_range_cells) const {
  const bool vertical = dx == 0.0;
  const double along0 = vertical ? gy : gx;
  const double dir = vertical ? dy : dx;
  const int line = static_cast<int>(vertical ? gx : gy);
  const int s = dir > 0 ? 1 : -1;
  int k = static_cast<int>(std::floor(along0));
  if (s < 0 && k == along0) --k;  // moving down from an integer: the next cell is below
  auto touches = [&](int kk) {
    return vertical ? (IsHitCell(line - 1, kk) || IsHitCell(line, kk))
                    : (IsHitCell(kk, line - 1) || IsHitCell(kk, line));
  };
  auto outside = [&](int kk) {
    return vertical ? (kk < 0 || kk >= height_) : (kk < 0 || kk >= width_);
  };
  for (;;) {
    const double enter = s > 0 ? double(k) : double(k + 1);
    const double t = std::max(0.0, (enter - along0) * s);
    if (t >= max_range_cells) return max_range_cells;
    if (touches(k)) return t;
    if (!outside_hit_ && outside(k)) return max_range_cells;
    k += s;
  }
}

double RayCaster::CastGridPlain(double gx, double gy, double dx, double dy,
                                double max_range_cells) const {
  return CastGridImpl(gx, gy, dx, dy, max_range_cells, /*skip=*/false, /*columns=*/false);
}

double RayCaster::CastGrid(double gx, double gy, double dx, double dy,
                           double max_range_cells) const {
  return CastGridImpl(gx, gy, dx, dy, max_range_cells, /*skip=*/true, /*columns=*/true);
}

double RayCaster::CastGridImpl(double gx, double gy, double dx, double dy, double max_range,
                               bool skip, bool columns) const {
  if (max_range <= 0.0) return max_range;
  double t_offset = 0.0;
  if (gx < 0 || gy < 0 || gx >= width_ || gy >= height_) {
    if (outside_hit_) return 0.0;
    t_offset = ClipToGrid(gx, gy, dx, dy);
    if (t_offset >= max_range) return max_range;
    max_range -= t_offset;
  }
  if (PointTouchesHit(gx, gy)) return t_offset;
  if ((dx == 0.0 && gx == std::floor(gx)) || (dy == 0.0 && gy == std::floor(gy))) {
    return t_offset + CastOnGridLine(gx, gy, dx, dy, max_range);
  }
  if (columns) {
    const double r = CastColumns(gx, gy, dx, dy, max_range);
    if (r >= 0.0) return t_offset + r;
    // The ray runs exactly through a lattice point: the scalar DDA handles the corner.
  }
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double inv_dx = dx != 0.0 ? 1.0 / dx : kInf, inv_dy = dy != 0.0 ? 1.0 / dy : kInf;
  const double tdx = std::abs(inv_dx), tdy = std::abs(inv_dy);
  const int64_t step_x = sx, step_y = sy * int64_t(stride_);
  // Where the next x / y boundary lies relative to the cell index.
  const int off_x = sx > 0 ? 1 : 0, off_y = sy > 0 ? 1 : 0;
  const uint8_t min_jump = skip ? kMinJump : kHitCode - 1;  // plain: never jump
  const uint8_t* code = code_.data();
  double t = 0.0;
  int64_t cell;
  bool x_step = true;
  for (;;) {
    // (Re)start at distance t: the cell holding the ray point, and the distances to its
    // next x and y boundaries computed from the origin (no accumulated error).
    int ix = FloorToInt(gx + t * dx), iy = FloorToInt(gy + t * dy);
    ix = std::clamp(ix, -1, width_);
    iy = std::clamp(iy, -1, height_);
    cell = Index(ix, iy);
    uint8_t c = code[cell];
    if (c >= min_jump && c <= kMaxSkip) {
      t += c;
      if (t >= max_range) return t_offset + max_range;
      continue;
    }
    // A boundary the rounded ray point still sits on may lie behind t (a ray a few ulps
    // off a grid line it starts on): it is crossed now, never earlier, or t would go back
    // and the walk repeat itself for ever.
    double tmx = dx != 0.0 ? std::max(t, (ix + off_x - gx) * inv_dx) : kInf;
    double tmy = dy != 0.0 ? std::max(t, (iy + off_y - gy) * inv_dy) : kInf;
    // The DDA: branch-free steps (selects, not jumps) and one exit test per cell, so
    // the loop costs a few cycles per cell whatever the ray's direction.
    for (;;) {
      if (tmx == tmy) [[unlikely]] {
        // Through a lattice point: the two side cells are touched too.
        t = tmx;
        if (t >= max_range) return t_offset + max_range;
        x_step = true;  // the diagonal cell's entry distance is also tmx
        if (code[cell + step_x] == kHitCode || code[cell + step_y] == kHitCode) {
          cell += step_x;
          c = kHitCode;
          break;
        }
        tmx += tdx;
        tmy += tdy;
        cell += step_x + step_y;
        c = code[cell];
        if (c >= min_jump) break;
        continue;
      }
      x_step = tmx < tmy;
      t = x_step ? tmx : tmy;
      const double nx = tmx + tdx, ny = tmy + tdy;
      tmx = x_step ? nx : tmx;
      tmy = x_step ? tmy : ny;
      cell += x_step ? step_x : step_y;
      c = code[cell];
      if (c >= min_jump || t >= max_range) [[unlikely]]
        break;
    }
    if (t >= max_range) return t_offset + max_range;
    if (c == kHitCode) {
      // The entry distance from integers, so both paths give the same bits.
      const int64_t row = cell / stride_, col = cell - row * stride_;
      const int hx = int(col) - 1, hy = int(row) - 1;
      return t_offset + (x_step ? (hx + 1 - off_x - gx) * inv_dx : (hy + 1 - off_y - gy) * inv_dy);
    }
    if (c == kExitCode) return t_offset + max_range;
    t += c;  // far from walls again: jump from where the ray entered this cell
    if (t >= max_range) return t_offset + max_range;
  }
}

Eigen::Vector2d RayCaster::ToGrid(const Eigen::Vector2d& p_m) const {
  const double x = p_m.x() - origin_.x(), y = p_m.y() - origin_.y();
  return Eigen::Vector2d(cos_o_ * x + sin_o_ * y, -sin_o_ * x + cos_o_ * y) / resolution_m_;
}

double RayCaster::CastCulled(const Eigen::Vector2d& origin_m, const Eigen::Vector2d& g,
                             const Eigen::Vector2d& dir, double max_range_m,
                             const std::vector<const Panel*>& panels, bool clear_origin) const {
  double best = max_range_m;
  for (const Panel* p : panels) best = std::min(best, IntersectPanel(*p, origin_m, dir));
  // The direction in grid axes: rotated by minus the grid origin's yaw.
  const double gdx = cos_o_ * dir.x() + sin_o_ * dir.y();
  const double gdy = -sin_o_ * dir.x() + cos_o_ * dir.y();
  const double max_cells = best * inv_resolution_;
  double cells = -1.0;
  // An origin strictly inside a free cell of the grid needs none of CastGrid's special
  // cases unless the ray runs along an axis (it might lie on a grid line).
  if (clear_origin && gdx != 0.0 && gdy != 0.0)
    cells = CastColumns(g.x(), g.y(), gdx, gdy, max_cells);
  if (cells < 0.0) cells = CastGrid(g.x(), g.y(), gdx, gdy, max_cells);
  return std::min(best, cells * resolution_m_);
}

bool RayCaster::ClearOrigin(const Eigen::Vector2d& g) const {
  if (!(g.x() >= 0 && g.y() >= 0 && g.x() < width_ && g.y() < height_)) return false;
  const int ix = int(g.x()), iy = int(g.y());
  return g.x() != ix && g.y() != iy && code_[Index(ix, iy)] != kHitCode;
}

double RayCaster::Cast(const Eigen::Vector2d& origin_m, double yaw_rad, double max_range_m) const {
  std::vector<const Panel*> all;
  all.reserve(panels_.size());
  for (const Panel& p : panels_) all.push_back(&p);
  const Eigen::Vector2d dir(std::cos(yaw_rad), std::sin(yaw_rad));
  const Eigen::Vector2d g = ToGrid(origin_m);
  return CastCulled(origin_m, g, dir, max_range_m, all, ClearOrigin(g));
}

void RayCaster::CastFan(const Eigen::Vector2d& origin_m, double yaw0_rad, double increment_rad,
                        int n, double max_range_m, double* out) const {
  // Only panels that can be within reach matter for this origin.
  std::vector<const Panel*> near;
  for (const Panel& p : panels_) {
    const double reach = 0.5 * p.length_m + p.thickness_m;
    if ((p.center_m() - origin_m).norm() - reach <= max_range_m) near.push_back(&p);
  }
  const Eigen::Vector2d g = ToGrid(origin_m);
  const bool clear = ClearOrigin(g);
  // Beam directions by rotation from an exactly computed anchor every kAnchor beams: the
  // drift stays within a few ulps while sin/cos cost 1/kAnchor of a ray.
  constexpr int kAnchor = 32;
  const double ci = std::cos(increment_rad), si = std::sin(increment_rad);
  Eigen::Vector2d dir;
  for (int i = 0; i < n; ++i) {
    if (i % kAnchor == 0) {
      const double a = yaw0_rad + i * increment_rad;
      dir = {std::cos(a), std::sin(a)};
    } else {
      dir = Eigen::Vector2d(ci * dir.x() - si * dir.y(), si * dir.x() + ci * dir.y());
    }
    out[i] = CastCulled(origin_m, g, dir, max_range_m, near, clear);
  }
}

}  // namespace navfeat::sim::world
