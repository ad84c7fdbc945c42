// Row bands of a stack of residual blocks: a batch-1 image cut into a top and a bottom
// band of input rows, each band run through the blocks on its own as if it were the whole
// image (zero padding at its cut edge). Rows near a cut are wrong; the others are exact,
// and the two bands together give every row of the last block's output. Each thread runs
// one band with no synchronisation between layers, at the price of recomputing the rows
// near the cut (the "halo").
//
// Exactness. Output row i of a convolution (kernel k, stride s, padding p) reads input
// rows s*i - p .. s*i - p + k - 1. It is exact when every row it reads is an exact row of
// the band or lies outside the full image (there the band's zero padding is the image's).
// For the values to be the same bytes as the unsplit image's, a band must start on a row
// where every stride phase and every Winograd 2 x 2 tile lines up with the full image's:
// ChooseSplit only cuts on multiples of `align` (product of the strides times 2).
//
// Coordinates: rows of the full image at each level, 0 at the top; intervals [lo, hi).
#ifndef NAVFEAT_TRAIN_ROW_BANDS_H_
#define NAVFEAT_TRAIN_ROW_BANDS_H_

#include <optional>
#include <vector>

namespace navfeat::train::row_bands {

struct Conv {
  int k = 3, stride = 1, pad = 1;
  int OutputRows(int rows) const { return (rows + 2 * pad - k) / stride + 1; }
};

// A residual block: its main chain of convolutions and its shortcut (empty: identity).
struct Block {
  std::vector<Conv> main, shortcut;
};

// A band at one level: its first row and row count, and its exact rows, in full-image
// coordinates of a level with `full_rows` rows.
struct Band {
  int first = 0, rows = 0;
  int lo = 0, hi = 0;
};

// The band after convolution c of a level with full_rows rows. first must be a multiple
// of c.stride.
Band After(const Conv& c, int full_rows, const Band& in);
// The band after a block (exact where both paths are), and the full rows after it.
Band After(const Block& b, int full_rows, const Band& in, int* out_full_rows);
// The band after every block, starting from input rows [first, first + rows) of an image
// of full_rows rows.
Band Through(const std::vector<Block>& blocks, int full_rows, int first, int rows);

// The two bands: input rows [0, top_rows) and [bottom_first, full_rows). At the output of
// the last block the top band contributes rows [0, cut) and the bottom band [cut, end).
struct Split {
  int top_rows = 0, bottom_first = 0, cut = 0;
};
// The split that minimises the larger band (then the two bands' sum), with bottom_first a
// positive multiple of align; none when no such split gives each band a row of its own.
std::optional<Split> ChooseSplit(const std::vector<Block>& blocks, int full_rows, int align);

}  // namespace navfeat::train::row_bands

#endif  // NAVFEAT_TRAIN_ROW_BANDS_H_
