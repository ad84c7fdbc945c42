#include "train/inference.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "sim/common/error.h"
#include "train/row_bands.h"

namespace navfeat::train {

InferenceEngine::FoldedConv InferenceEngine::Fold(const Parameter& w, const BatchNorm* bn,
                                                  const Parameter* bias, int stride, int pad, int h,
                                                  int win, const FoldedConv* like) {
  const Shape s = w.value.shape();
  FoldedConv f;
  f.geom = conv::ConvGeom{s.c, s.n, s.h, stride, pad, h, win};
  Tensor wf = w.value;
  f.bias.Resize({1, s.n, 1, 1});
  const int64_t per = int64_t{s.c} * s.h * s.w;
  for (int co = 0; co < s.n; ++co) {
    double scale = 1.0, shift = bias ? bias->value[co] : 0.0;
    if (bn) {
      scale = bn->weight.value[co] / std::sqrt(double{bn->state.running_var[co]} + bn->state.eps);
      shift = bn->bias.value[co] - bn->state.running_mean[co] * scale;
    }
    for (int64_t i = 0; i < per; ++i)
      wf[co * per + i] = static_cast<float>(wf[co * per + i] * scale);
    f.bias[co] = static_cast<float>(shift);
  }
  f.kernel = like ? like->kernel : conv::ChooseForwardKernel(f.geom, winograd_);
  conv::PackFor(f.kernel, f.geom, wf.data(), &f.packed, scratch_);
  return f;
}

void InferenceEngine::RunConv(FoldedConv& c, int n, const float* x, const conv::Epilogue& e,
                              float* y, conv::Scratch& s) {
  conv::ForwardWith(c.kernel, c.geom, n, x, c.packed.data(), e, y, s);
}

InferenceEngine::Block InferenceEngine::MakeBlock(const ResidualBlock& b, int batch, int h, int w,
                                                  const Block* like) {
  Block k;
  k.projection = b.projection;
  k.conv1 = Fold(b.conv1, &b.bn1, nullptr, b.stride, 1, h, w, like ? &like->conv1 : nullptr);
  const int oh = k.conv1.geom.ho(), ow = k.conv1.geom.wo();
  k.conv2 = Fold(b.conv2, &b.bn2, nullptr, 1, 1, oh, ow, like ? &like->conv2 : nullptr);
  if (b.projection) {
    // Packed for conv1's kernel when the two run as one pass (conv::FusesShortcut).
    const conv::ConvGeom gs{b.cin, b.cout, 1, b.stride, 0, h, w};
    k.fused = conv::FusesShortcut(k.conv1.kernel, k.conv1.geom, gs);
    k.shortcut = Fold(b.shortcut_conv, &b.shortcut_bn, nullptr, b.stride, 0, h, w,
                      k.fused ? &k.conv1
                      : like  ? &like->shortcut
                              : nullptr);
    k.s.Resize({batch, b.cout, oh, ow});
  }
  k.h.Resize({batch, b.cout, oh, ow});
  k.out.Resize({batch, b.cout, oh, ow});
  return k;
}

void InferenceEngine::MakeBands(const std::vector<std::unique_ptr<ResidualBlock>>& branch,
                                int band_blocks) {
  if (band_blocks < 0) {
    band_blocks = 0;
    while (band_blocks < static_cast<int>(branch.size()) &&
           branches_[0][band_blocks].out.shape().h >= kMinBandRows)
      ++band_blocks;
  }
  band_blocks = std::min(band_blocks, static_cast<int>(branch.size()));
  if (band_blocks == 0) return;
  std::vector<row_bands::Block> rows;
  int align = 2;  // Winograd's 2 x 2 tiles
  for (int i = 0; i < band_blocks; ++i) {
    const ResidualBlock& b = *branch[i];
    rows.push_back({{{3, b.stride, 1}, {3, 1, 1}}, {}});
    if (b.projection) rows.back().shortcut = {{1, b.stride, 0}};
    align *= b.stride;
  }
  const int size = config_.input_size;
  const std::optional<row_bands::Split> split = row_bands::ChooseSplit(rows, size, align);
  if (!split) return;
  const Block& last = branches_[0][band_blocks - 1];
  bands_.resize(2);
  bands_[0].first_row = 0;
  bands_[1].first_row = split->bottom_first;
  for (int t = 0; t < 2; ++t) {
    Band& band = bands_[t];
    const int in_rows = t == 0 ? split->top_rows : size - split->bottom_first;
    int h = in_rows, w = size;
    for (int i = 0; i < band_blocks; ++i) {
      band.blocks.push_back(MakeBlock(*branch[i], 1, h, w, &branches_[0][i]));
      h = band.blocks.back().out.shape().h;
      w = band.blocks.back().out.shape().w;
    }
    const int first_out = row_bands::Through(rows, size, band.first_row, in_rows).first;
    band.copy_to = t == 0 ? 0 : split->cut;
    band.copy_rows = t == 0 ? split->cut : last.out.shape().h - split->cut;
    band.copy_from = band.copy_to - first_out;
  }
}

InferenceEngine::InferenceEngine(Network& net, int max_batch, bool winograd, int band_blocks)
    : config_(net.config()), max_batch_(max_batch), winograd_(winograd) {
  int size = 0;
  branch_scratch_.resize(net.branch_blocks().size());
  for (auto& br : net.branch_blocks()) {
    branches_.emplace_back();
    size = config_.input_size;
    for (auto& b : br) {
      branches_.back().push_back(MakeBlock(*b, max_batch, size, size));
      size = branches_.back().back().out.shape().h;
    }
  }
  if (config_.branches == 1) MakeBands(net.branch_blocks()[0], band_blocks);
  const int c = config_.branch_widths[2] * config_.branches;
  concat_.Resize({max_batch, c, size, size});
  for (auto& b : net.trunk_blocks()) {
    trunk_.push_back(MakeBlock(*b, max_batch, size, size));
    size = trunk_.back().out.shape().h;
  }
  head_ = Fold(net.head_weight(), nullptr, &net.head_bias(), 1, 0, size, size);
  output_.Resize({max_batch, config_.outputs, head_.geom.ho(), head_.geom.wo()});
}

void InferenceEngine::RunBlock(Block& b, int n, const float* x, float* out, conv::Scratch& s) {
  const conv::Epilogue e1{b.conv1.bias.data(), nullptr, true};
  const conv::Epilogue es{b.shortcut.bias.data(), nullptr, false};
  if (b.fused) {
    const conv::Shortcut sc{b.shortcut.packed.data(), es, b.s.data()};
    conv::ForwardWithShortcut(b.conv1.kernel, b.conv1.geom, n, x, b.conv1.packed.data(), e1,
                              b.h.data(), sc, s);
  } else {
    RunConv(b.conv1, n, x, e1, b.h.data(), s);
    if (b.projection) RunConv(b.shortcut, n, x, es, b.s.data(), s);
  }
  const float* resid = b.projection ? b.s.data() : x;
  conv::Epilogue e2{b.conv2.bias.data(), resid, true};
  RunConv(b.conv2, n, b.h.data(), e2, out, s);
}

void InferenceEngine::RunBranch(int br, int n, const float* x, conv::Scratch& s, size_t first) {
  const int nb = config_.branches;
  const int64_t per = concat_.shape().c / nb * concat_.shape().plane();  // one branch, one sample
  auto& blocks = branches_[br];
  for (size_t i = first; i < blocks.size(); ++i) {
    // A single-branch or batch-1 model writes its last block straight into the trunk input.
    const bool direct = i + 1 == blocks.size() && (nb == 1 || n == 1);
    float* out = direct ? concat_.data() + br * per : blocks[i].out.data();
    RunBlock(blocks[i], n, x, out, s);
    x = out;
  }
  if (nb > 1 && n > 1) {
    for (int k = 0; k < n; ++k)
      std::memcpy(concat_.data() + (int64_t{k} * nb + br) * per, x + k * per, 4 * per);
  }
}

const float* InferenceEngine::RunBands(const float* x) {
  const size_t k = bands_[0].blocks.size();
  auto& blocks = branches_[0];
  // The last band block's output, or the trunk input when the bands cover the branch.
  float* dst = k == blocks.size() ? concat_.data() : blocks[k - 1].out.data();
  const Shape full = blocks[k - 1].out.shape();
#pragma omp parallel num_threads(2)
  {
    omp_set_num_threads(1);  // this thread's convolutions: one thread each
    Band& band = bands_[omp_get_thread_num()];
    const float* in = x + int64_t{band.first_row} * config_.input_size;  // 1 channel, batch 1
    for (Block& b : band.blocks) {
      RunBlock(b, 1, in, b.out.data(), band.scratch);
      in = b.out.data();
    }
    const Shape own = band.blocks.back().out.shape();
    for (int c = 0; c < full.c; ++c) {
      std::memcpy(dst + (int64_t{c} * full.h + band.copy_to) * full.w,
                  in + (int64_t{c} * own.h + band.copy_from) * own.w,
                  sizeof(float) * band.copy_rows * full.w);
    }
  }
  return dst;
}

const Tensor& InferenceEngine::Run(const std::vector<const Tensor*>& inputs) {
  if (static_cast<int>(inputs.size()) != config_.branches) {
    throw sim::common::Error("InferenceEngine::Run: " + std::to_string(inputs.size()) +
                             " inputs for " + std::to_string(config_.branches) + " branches");
  }
  const int n = inputs[0]->shape().n;
  const Shape want{n, 1, config_.input_size, config_.input_size};
  for (const Tensor* t : inputs) {
    if (!(t->shape() == want) || n > max_batch_) {
      throw sim::common::Error("InferenceEngine::Run: input " + t->shape().ToString() +
                               ", expected " + want.ToString() +
                               " with n <= " + std::to_string(max_batch_));
    }
  }
  const int nb = config_.branches;
  if (nb == 2 && n == 1 && omp_get_max_threads() >= 2) {
#pragma omp parallel num_threads(2)
    {
      omp_set_num_threads(1);  // this thread's convolutions: one thread each
      const int br = omp_get_thread_num();
      RunBranch(br, n, inputs[br]->data(), branch_scratch_[br]);
    }
  } else if (nb == 1 && n == 1 && !bands_.empty() && omp_get_max_threads() == 2) {
    RunBranch(0, n, RunBands(inputs[0]->data()), branch_scratch_[0], bands_[0].blocks.size());
  } else {
    for (int br = 0; br < nb; ++br) RunBranch(br, n, inputs[br]->data(), branch_scratch_[br]);
  }
  const float* x = concat_.data();
  for (auto& b : trunk_) {
    RunBlock(b, n, x, b.out.data(), scratch_);
    x = b.out.data();
  }
  conv::Epilogue eh{head_.bias.data(), nullptr, false};
  RunConv(head_, n, x, eh, output_.data(), scratch_);
  output_.Resize({n, config_.outputs, head_.geom.ho(), head_.geom.wo()});
  return output_;
}

}  // namespace navfeat::train
