// The data layout helpers of the tap convolution (nn/conv.h): the zero-padded,
// stride-phase-split copy Q of an input, Q[n][ci][py][px][u][v] = Xpad[n][ci][u*s+py][v*s+px]
// (every kernel tap of an output row is then one contiguous run), and the split of an
// output plane into kernel blocks of up to three vectors of pixels. Row 0 is the first
// row of the NCHW tensor; columns are contiguous.
#ifndef NAVFEAT_NN_CONV_LAYOUT_H_
#define NAVFEAT_NN_CONV_LAYOUT_H_

#include <cstdint>
#include <vector>

#include "nn/conv_kernels.h"
#include "nn/conv_types.h"

namespace navfeat::nn::conv {

// Where Q lives and how it is strided (plane: one phase; cstride: one channel;
// sstride: one sample).
struct Layout {
  int s, np, qh, qw;
  int64_t plane, cstride, sstride;
  bool direct;  // stride 1 and no padding: Q is the input itself
};

Layout MakeLayout(const ConvGeom& g);
// Offset in Q of kernel tap (ky, kx) relative to an output pixel's position.
int TapOffset(const Layout& l, int ky, int kx);
// Fills s.q with Q (every element, margins and plane padding included) and returns it,
// or returns x itself when l.direct.
const float* PrepareInput(const ConvGeom& g, const Layout& l, int batch, const float* x,
                          Scratch& s);
// As PrepareInput at batch 1 for phase rows [u0, u1) only, on the calling thread (the
// other rows are left as they were, stride padding included unless u0 == 0).
const float* PrepareInputRows(const ConvGeom& g, const Layout& l, const float* x, int u0, int u1,
                              Scratch& s);
// Splits a rows x cols output plane into kernel blocks: up to three vectors of pixels
// along a row when rows are wider than a vector, else up to three whole rows, one per
// vector. Offsets use the given row strides of the output and of the source.
void BuildBlocks(int rows, int cols, int64_t out_rstride, int64_t src_rstride,
                 std::vector<Block>& blocks);
// Pieces each sample's blocks are cut into so the threads get >= 8 items each.
int Ranges(int batch, int nblocks);
void SetBlock(const Block& b, conv_kernels::BlockArgs& a);

}  // namespace navfeat::nn::conv

#endif  // NAVFEAT_NN_CONV_LAYOUT_H_
