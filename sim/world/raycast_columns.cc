// RayCaster's fast traversal: the same cells as the Amanatides–Woo DDA, visited a whole
// column at a time. Along the major axis u (the one the ray advances on faster, |du| >=
// |dw|) the ray crosses one u boundary per column and at most one w boundary inside a
// column, so each column holds one or two of its cells: the one it enters through the
// u boundary and the one it leaves through the next (the same cell if it crosses no w
// boundary). The loop adds the slope to w, truncates, and tests both cells' codes with
// one predictable branch, where the DDA's "x or y next?" branch mispredicts on every
// diagonal ray. Far from walls it jumps by the clearance as the DDA does. Hit distances
// come from the same integer-boundary formula as the DDA's, so both return the same
// bits; a ray through a lattice point (the closed-square rule needs both side cells)
// is handed back to the DDA (-1).
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/world/raycast.h"

namespace navfeat::sim::world {
namespace {

// A jump costs a restart (two products, two truncations, an index); a column costs a
// few cycles: jump only when the clearance is worth several columns.
constexpr uint8_t kMinJumpColumns = 8;
constexpr int kFracBits = 40;  // 2^-40 cells: the drift over 1000 columns stays < 1e-9
constexpr double kFixedOne = double(int64_t{1} << kFracBits);
constexpr int64_t kFracMask = (int64_t{1} << kFracBits) - 1;

}  // namespace

double RayCaster::CastColumns(double gx, double gy, double dx, double dy, double max_range) const {
  const bool x_major = std::abs(dx) >= std::abs(dy);
  const double gu = x_major ? gx : gy, gw = x_major ? gy : gx;
  const double du = x_major ? dx : dy, dw = x_major ? dy : dx;
  const int su = du > 0 ? 1 : -1, sw = dw > 0 ? 1 : -1;
  const int off_u = su > 0 ? 1 : 0, off_w = sw > 0 ? 1 : 0;
  const int extent_u = x_major ? width_ : height_, extent_w = x_major ? height_ : width_;
  const int64_t u_stride = x_major ? 1 : stride_, w_stride = x_major ? stride_ : 1;
  const int64_t col_step = su * u_stride;
  const double inv_du = 1.0 / du;  // du != 0: the larger component of a unit vector
  const double inv_dw = dw != 0.0 ? 1.0 / dw : std::numeric_limits<double>::infinity();
  const double tdu = std::abs(inv_du);
  const double slope = dw * tdu;  // w change per column, |slope| <= 1
  const uint8_t* code = code_.data();
  // Entry distance into column iu through its u boundary / into row iw through a w
  // boundary: the DDA's expressions exactly.
  auto t_major = [&](int iu) { return (iu + 1 - off_u - gu) * inv_du; };
  auto t_minor = [&](int iw) { return (iw + 1 - off_w - gw) * inv_dw; };

  double t = 0.0;
  for (;;) {
    // The point is inside the padded grid (>= -1 on both axes): truncating the padded
    // coordinate is floor().
    const int iu = std::min(int(gu + 1.0 + t * du), extent_u + 1) - 1;
    const int iw = std::min(int(gw + 1.0 + t * dw), extent_w + 1) - 1;
    int64_t col = int64_t(iu + 1) * u_stride;  // cell (iu, padded w = 0)
    const uint8_t c0 = code[col + int64_t(iw + 1) * w_stride];
    if (c0 >= kMinJumpColumns && c0 <= kMaxSkip) {
      t += c0;
      if (t >= max_range) return max_range;
      continue;
    }
    // The event: the first cell on the ray that is a hit, an exit or far enough from
    // walls to jump; (ev_u, ev_w) unpadded, entered through a u boundary or not.
    int ev_u = iu, ev_w = 0;
    bool via_u = false;
    const double tb = t_major(iu + su);  // where the ray leaves the start column
    double wp = gw + tb * dw + 1.0;      // padded w there (>= 0 inside the padded grid)
    int w_in = int(wp);
    if (wp == double(w_in)) return -1.0;
    if (w_in != iw + 1 && code[col + int64_t(w_in) * w_stride] >= kMinJumpColumns) {
      ev_w = w_in - 1;
    } else {
      const double rem = max_range - tb;
      if (rem <= 0.0) return max_range;
      // Columns entered before max range; the padding ring stops every ray anyway.
      // (One column too many is harmless: its entry is past max range, so whatever it
      // holds resolves to max range below.)
      const int n = static_cast<int>(std::min(rem * std::abs(du), double(extent_u + 2))) + 1;
      // w in fixed point (kFracBits fraction bits): the loop's carried state is then
      // integer adds, and a lattice crossing is an all-zero fraction.
      int64_t wf = static_cast<int64_t>(wp * kFixedOne);
      const int64_t sf = static_cast<int64_t>(slope * kFixedOne);
      const int64_t w_step = sw * w_stride;
      int64_t a = col + int64_t(w_in) * w_stride;  // the cell the ray leaves column 0 by
      int k = 0;
      for (; k < n; ++k) {
        a += col_step;  // enters the next column in the same row
        wf += sf;
        const bool crossed = (wf >> kFracBits) != w_in;
        if ((wf & kFracMask) == 0) [[unlikely]]
          return -1.0;
        const int64_t b = crossed ? a + w_step : a;
        const uint8_t ca = code[a], cb = code[b];
        if (std::max(ca, cb) >= kMinJumpColumns) [[unlikely]] {
          ev_u = iu + su * (k + 1);
          via_u = ca >= kMinJumpColumns;
          ev_w = (via_u ? w_in : w_in + (crossed ? sw : 0)) - 1;
          break;
        }
        a = b;
        w_in += crossed ? sw : 0;
      }
      if (k == n) return max_range;
    }
    const int ev_x = x_major ? ev_u : ev_w, ev_y = x_major ? ev_w : ev_u;
    const uint8_t c = code[Index(ev_x, ev_y)];
    const double te = via_u ? t_major(ev_u) : t_minor(ev_w);
    if (c == kHitCode) return te < max_range ? te : max_range;
    if (c == kExitCode) return max_range;
    t = te + c;  // far from walls again: jump from where the ray entered that cell
    if (t >= max_range) return max_range;
  }
}

}  // namespace navfeat::sim::world
