#include "train/row_bands.h"

#include <algorithm>
#include <tuple>

namespace navfeat::train::row_bands {
namespace {

int FloorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int CeilDiv(int a, int b) { return -FloorDiv(-a, b); }

}  // namespace

Band After(const Conv& c, int full_rows, const Band& in) {
  Band out;
  out.first = in.first / c.stride;
  out.rows = c.OutputRows(in.rows);
  // A band edge that is the image's edge reads the image's own padding: still exact.
  out.lo = in.lo == 0 ? 0 : CeilDiv(in.lo + c.pad, c.stride);
  out.hi =
      in.hi == full_rows ? c.OutputRows(full_rows) : FloorDiv(in.hi + c.pad - c.k, c.stride) + 1;
  out.lo = std::max(out.lo, out.first);
  out.hi = std::max(out.lo, std::min(out.hi, out.first + out.rows));
  return out;
}

Band After(const Block& b, int full_rows, const Band& in, int* out_full_rows) {
  Band main = in, shortcut = in;
  int rows = full_rows;
  for (const Conv& c : b.main) {
    main = After(c, rows, main);
    rows = c.OutputRows(rows);
  }
  int short_rows = full_rows;
  for (const Conv& c : b.shortcut) {
    shortcut = After(c, short_rows, shortcut);
    short_rows = c.OutputRows(short_rows);
  }
  main.lo = std::max(main.lo, shortcut.lo);
  main.hi = std::max(main.lo, std::min(main.hi, shortcut.hi));
  *out_full_rows = rows;
  return main;
}

Band Through(const std::vector<Block>& blocks, int full_rows, int first, int rows) {
  Band band{first, rows, first, first + rows};
  for (const Block& b : blocks) band = After(b, full_rows, band, &full_rows);
  return band;
}

std::optional<Split> ChooseSplit(const std::vector<Block>& blocks, int full_rows, int align) {
  const Band whole = Through(blocks, full_rows, 0, full_rows);
  const int end = whole.hi;
  std::optional<Split> best;
  auto cost = [full_rows](const Split& s) {
    const int bottom = full_rows - s.bottom_first;
    return std::make_tuple(std::max(s.top_rows, bottom), s.top_rows + bottom);
  };
  for (int first = align; first < full_rows; first += align) {
    const Band bottom = Through(blocks, full_rows, first, full_rows - first);
    if (bottom.hi != end || bottom.lo <= 0 || bottom.lo >= end) continue;
    Split s{0, first, bottom.lo};
    for (int top = 1; top < full_rows && s.top_rows == 0; ++top) {
      const Band t = Through(blocks, full_rows, 0, top);
      if (t.lo == 0 && t.hi >= s.cut) s.top_rows = top;
    }
    if (s.top_rows == 0) continue;
    if (!best || cost(s) < cost(*best)) best = s;
  }
  return best;
}

}  // namespace navfeat::train::row_bands
