// RayCaster's fast traversal: the same cells as the Amanatides–Woo DDA, visited a whole
// column at a time. Along the major axis u (the one the ray advances on faster, |du| >=
// |dw|) the ray crosses one u boundary per column and at most one w boundary inside a
// column, so each column holds one or two of its cells: the one it enters through the
// u boundary and the one it leaves through the next (the same cell if it crosses no w
// boundary). The walk keeps w at the u boundaries in fixed point, so its carried state
// is integer adds, and tests both cells' codes with one predictable branch (the DDA's
// "x or y next?" branch mispredicts on every diagonal ray).
//
// Far from walls it jumps: from a boundary point lying in a cell of clearance c it may
// skip floor(c * |du|) columns (their length along the ray is at most c), staying in
// the column walk: no floating-point restart. Hit distances come from the DDA's own
// integer-boundary formula, so both return the same bits; a ray walking exactly
// through a lattice point (the closed-square rule needs both side cells there) is
// handed back to the DDA (-1).
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/world/raycast.h"

namespace navfeat::sim::world {
namespace {

// Jump when the clearance is worth a few columns (a jump costs about two columns).
constexpr uint8_t kMinJumpColumns = 6;
static_assert(kMinJumpColumns >= 2, "a jump must advance: floor(c * |du|) >= 1");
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
  const int extent_u = x_major ? width_ : height_;
  const int64_t u_stride = x_major ? 1 : stride_, w_stride = x_major ? stride_ : 1;
  const int64_t col_step = su * u_stride, w_step = sw * w_stride;
  const double abs_du = std::abs(du);
  const double inv_du = 1.0 / du;              // du != 0: the larger component of a unit vector
  const double slope = dw * std::abs(inv_du);  // w change per column, |slope| <= 1
  // Columns per cell of clearance, 16.16 fixed point, rounded down (jumps stay short).
  const int64_t jump_fx = static_cast<int64_t>(abs_du * 65536.0);
  const uint8_t* code = code_.data();
  // Entry distance into column iu through its u boundary / into row iw through a w
  // boundary: the DDA's expressions exactly.
  auto t_major = [&](int64_t iu) { return (int(iu) + 1 - off_u - gu) * inv_du; };
  // (1 / dw only here: one division per ray saved; dw != 0 when the ray changes row.)
  auto t_minor = [&](int iw) { return (iw + 1 - off_w - gw) * (1.0 / dw); };
  auto done = [&](double t) { return t < max_range ? t : max_range; };

  // The origin lies strictly inside free cell (iu, iw) (the caller checked).
  const int iu = int(gu), iw = int(gw);
  const uint8_t c0 = code[x_major ? Index(iu, iw) : Index(iw, iu)];
  const double tb = t_major(iu + su);  // boundary 0: where the ray leaves that column
  int64_t j = 0;                       // the boundary the walk stands on
  if (c0 >= kMinJumpColumns && c0 <= kMaxSkip && tb <= c0) {
    j = static_cast<int64_t>((c0 - tb) * abs_du);  // boundaries within the clearance
  } else {
    // The start column's other cell, if the ray changes row before boundary 0.
    const double wp0 = gw + tb * dw + 1.0;  // padded w at boundary 0
    const int row0 = int(wp0);
    if (wp0 == double(row0)) return -1.0;
    if (row0 != iw + 1) {
      const uint8_t cb = code[x_major ? Index(iu, row0 - 1) : Index(row0 - 1, iu)];
      if (cb == kHitCode) return done(t_minor(row0 - 1));
      if (cb == kExitCode) return max_range;
    }
  }
  const double rem = max_range - tb;
  if (rem <= 0.0) return max_range;
  // Boundaries before max range (one too many is harmless: it resolves to max range);
  // the padding ring stops every ray before the grid ends anyway.
  const int64_t n = static_cast<int64_t>(std::min(rem * abs_du, double(extent_u + 2))) + 1;
  if (j >= n) return max_range;

  // Walk state at boundary j: w (padded, fixed point), the column entered there, its row
  // and the cell a the ray enters the column by.
  const double wp = gw + t_major(iu + su * (j + 1)) * dw + 1.0;
  int64_t wf = static_cast<int64_t>(wp * kFixedOne);
  const int64_t sf = static_cast<int64_t>(slope * kFixedOne);
  int64_t col = int64_t(iu + su * (j + 1) + 1) * u_stride;
  int row = int(wf >> kFracBits);
  int64_t a = col + int64_t(row) * w_stride;
  for (;;) {
    const int64_t wf_next = wf + sf;
    if ((wf_next & kFracMask) == 0) [[unlikely]]
      return -1.0;
    const int next_row = int(wf_next >> kFracBits);
    const int64_t b = next_row != row ? a + w_step : a;
    const uint8_t ca = code[a], cb = code[b];
    if (std::max(ca, cb) >= kMinJumpColumns) [[unlikely]] {
      // The first of the two in ray order decides: a hit, an exit, or a jump from a
      // boundary point in that cell (a: boundary j, b: boundary j + 1).
      int64_t from = j;
      uint8_t c = ca;
      if (ca >= kMinJumpColumns) {
        if (ca == kHitCode) return done(t_major(iu + su * (j + 1)));
      } else {
        if (cb == kHitCode) return done(t_minor(next_row - 1));
        from = j + 1;
        c = cb;
      }
      if (c == kExitCode) return max_range;
      const int64_t to = from + ((c * jump_fx) >> 16);
      if (to >= n) return max_range;
      wf += (to - j) * sf;
      col += (to - j) * col_step;
      j = to;
      row = int(wf >> kFracBits);
      a = col + int64_t(row) * w_stride;
      continue;
    }
    if (++j >= n) return max_range;
    wf = wf_next;
    row = next_row;
    col += col_step;
    a = b + col_step;
  }
}

}  // namespace navfeat::sim::world
