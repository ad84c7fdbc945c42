#include "nn/inference.h"

#include <omp.h>

#include <cmath>
#include <cstring>
#include <exception>

#include "common/error.h"

namespace navfeat::nn {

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

InferenceEngine::Block InferenceEngine::MakeBlock(const ResidualBlock& b, int size) {
  Block k;
  k.projection = b.projection;
  k.conv1 = Fold(b.conv1, &b.bn1, nullptr, b.stride, 1, size, size);
  const int o = k.conv1.geom.ho();
  k.conv2 = Fold(b.conv2, &b.bn2, nullptr, 1, 1, o, o);
  if (b.projection) {
    // Packed for conv1's kernel when the two run as one pass (conv::FusesShortcut).
    const conv::ConvGeom gs{b.cin, b.cout, 1, b.stride, 0, size, size};
    k.fused = conv::FusesShortcut(k.conv1.kernel, k.conv1.geom, gs);
    k.shortcut = Fold(b.shortcut_conv, &b.shortcut_bn, nullptr, b.stride, 0, size, size,
                      k.fused ? &k.conv1 : nullptr);
    k.s.Resize({max_batch_, b.cout, o, o});
  }
  k.h.Resize({max_batch_, b.cout, o, o});
  k.out.Resize({max_batch_, b.cout, o, o});
  return k;
}

InferenceEngine::InferenceEngine(Network& net, int max_batch, bool winograd, bool parts)
    : config_(net.config()), max_batch_(max_batch), winograd_(winograd) {
  int size = 0;
  branch_scratch_.resize(net.branch_blocks().size());
  for (auto& br : net.branch_blocks()) {
    branches_.emplace_back();
    size = config_.input_size;
    for (auto& b : br) {
      branches_.back().push_back(MakeBlock(*b, size));
      size = branches_.back().back().out.shape().h;
    }
  }
  const int c = config_.branch_widths[2] * config_.branches;
  concat_.Resize({max_batch, c, size, size});
  for (auto& b : net.trunk_blocks()) {
    trunk_.push_back(MakeBlock(*b, size));
    size = trunk_.back().out.shape().h;
  }
  head_ = Fold(net.head_weight(), nullptr, &net.head_bias(), 1, 0, size, size);
  output_.Resize({max_batch, config_.outputs, head_.geom.ho(), head_.geom.wo()});
  if (parts && config_.branches <= 2) MakeSteps();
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

void InferenceEngine::RunBranch(int br, int n, const float* x, conv::Scratch& s) {
  const int nb = config_.branches;
  const int64_t per = concat_.shape().c / nb * concat_.shape().plane();  // one branch, one sample
  auto& blocks = branches_[br];
  for (size_t i = 0; i < blocks.size(); ++i) {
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

void InferenceEngine::RunOwnBranches(const std::vector<const Tensor*>& inputs,
                                     std::exception_ptr* error) {
  const int t = omp_get_thread_num();
  for (int br = t; br < 2 && !error[t]; br += omp_get_num_threads()) {
    try {
      RunBranch(br, 1, inputs[br]->data(), branch_scratch_[br]);
    } catch (...) {
      error[t] = std::current_exception();
    }
  }
}

const Tensor& InferenceEngine::Run(const std::vector<const Tensor*>& inputs) {
  if (static_cast<int>(inputs.size()) != config_.branches) {
    throw common::Error("InferenceEngine::Run: " + std::to_string(inputs.size()) + " inputs for " +
                        std::to_string(config_.branches) + " branches");
  }
  const int n = inputs[0]->shape().n;
  const Shape want{n, 1, config_.input_size, config_.input_size};
  for (const Tensor* t : inputs) {
    if (!(t->shape() == want) || n > max_batch_) {
      throw common::Error("InferenceEngine::Run: input " + t->shape().ToString() + ", expected " +
                          want.ToString() + " with n <= " + std::to_string(max_batch_));
    }
  }
  const int nb = config_.branches;
  if (n == 1 && omp_get_max_threads() == 2 && !steps_.empty()) {
    RunTwoThreads(inputs);
    output_.Resize({n, config_.outputs, head_.geom.ho(), head_.geom.wo()});
    return output_;
  }
  if (nb == 2 && n == 1 && omp_get_max_threads() >= 2) {
    std::exception_ptr error[2];  // rethrown after the region, which it must not leave
#pragma omp parallel num_threads(2)
    {
      omp_set_num_threads(1);  // this thread's convolutions: one thread each
      RunOwnBranches(inputs, error);
    }
    for (const std::exception_ptr& e : error)
      if (e) std::rethrow_exception(e);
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

}  // namespace navfeat::nn
