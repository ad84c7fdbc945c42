// The batch-1 schedule of InferenceEngine on exactly 2 threads (nn/inference.h): one
// parallel region per inference; each thread runs one branch of a two-branch model, then
// its part of every convolution (conv::ForwardPart) with its own scratch, a barrier after
// each convolution.
#include <omp.h>

#include <exception>

#include "nn/inference.h"

namespace navfeat::nn {
namespace {

// Each thread's part of a batch-1 convolution: halves of the output rows where the plane
// is tall enough (thread t's rows read mostly rows it computed the layer before), else
// halves of the output channels; thread 0 alone for what does not split. Winograd row
// parts cut on whole 2 x 2 tiles, and only on planes of 16+ rows: a 10-row plane's 5 tile
// rows split 2 / 3 (measured slower than its channel halves).
void ChooseParts(conv::ForwardKernel k, const conv::ConvGeom& g, conv::Part part[2]) {
  const int ho = g.ho(), cout = g.cout;
  part[0] = {0, ho, 0, cout};
  part[1] = {0, 0, 0, 0};
  const int min_rows = k == conv::ForwardKernel::kRows       ? 2
                       : k == conv::ForwardKernel::kWinograd ? 16
                                                             : 8;
  if (ho >= min_rows) {
    int cut = ho / 2;
    if (k == conv::ForwardKernel::kWinograd) cut &= ~1;
    part[0].row1 = cut;
    part[1] = {cut, ho, 0, cout};
  } else if (k != conv::ForwardKernel::kRows && cout >= 32) {
    const int cut = cout / 2 / 16 * 16;
    part[0].c1 = cut;
    part[1] = {0, ho, cut, cout};
  }
}

}  // namespace

void InferenceEngine::AddStep(FoldedConv& c, const float* x, const conv::Epilogue& e, float* y) {
  Step st;
  st.conv = &c;
  st.x = x;
  st.e = e;
  st.y = y;
  ChooseParts(c.kernel, c.geom, st.part);
  for (const conv::Part& p : st.part) conv::CheckPart(c.kernel, c.geom, p);
  steps_.push_back(st);
}

void InferenceEngine::AddSteps(Block& b, const float* x, float* out) {
  const size_t first = steps_.size();
  const conv::Epilogue e1{b.conv1.bias.data(), nullptr, true};
  const conv::Epilogue es{b.shortcut.bias.data(), nullptr, false};
  AddStep(b.conv1, x, e1, b.h.data());
  if (b.fused) {
    steps_.back().with_shortcut = true;
    steps_.back().sc = conv::Shortcut{b.shortcut.packed.data(), es, b.s.data()};
  } else if (b.projection) {
    AddStep(b.shortcut, x, es, b.s.data());
  }
  const conv::Epilogue e2{b.conv2.bias.data(), b.projection ? b.s.data() : x, true};
  AddStep(b.conv2, b.h.data(), e2, out);
  if (x == nullptr) {  // the model's input, known at Run()
    for (size_t i = first; i < steps_.size(); ++i) steps_[i].x_is_input = steps_[i].x == nullptr;
    steps_.back().residual_is_input = !b.projection;
  }
}

void InferenceEngine::MakeSteps() {
  // Every pointer is final: the buffers were sized for max_batch_ and never move.
  if (config_.branches == 1) {
    auto& blocks = branches_[0];
    const float* x = nullptr;
    for (size_t i = 0; i < blocks.size(); ++i) {
      float* out = i + 1 == blocks.size() ? concat_.data() : blocks[i].out.data();
      AddSteps(blocks[i], x, out);
      x = out;
    }
  }
  const float* x = concat_.data();
  for (Block& b : trunk_) {
    AddSteps(b, x, b.out.data());
    x = b.out.data();
  }
  AddStep(head_, x, conv::Epilogue{head_.bias.data(), nullptr, false}, output_.data());
}

void InferenceEngine::RunPart(Step& st, int part) {
  const conv::Part& p = st.part[part];
  if (p.row1 > p.row0 && p.c1 > p.c0) {
    conv::ForwardPart(st.conv->kernel, st.conv->geom, st.x, st.conv->packed.data(), st.e, st.y,
                      st.with_shortcut ? &st.sc : nullptr, p, step_scratch_[part]);
  }
}

void InferenceEngine::RunTwoThreads(const std::vector<const Tensor*>& inputs) {
  for (Step& st : steps_) {
    if (st.x_is_input) st.x = inputs[0]->data();
    if (st.residual_is_input) st.e.residual = inputs[0]->data();
  }
  // An exception must not leave the region, and a thread that failed still meets every
  // barrier: it skips its work and the error is rethrown after the region.
  std::exception_ptr error[2];
#pragma omp parallel num_threads(2)
  {
    omp_set_num_threads(1);  // nothing inside forks again
    // A team of one (inside another parallel region, or under a thread limit) runs both
    // halves of everything itself.
    const int team = omp_get_num_threads(), t = omp_get_thread_num();
    if (config_.branches == 2) {
      RunOwnBranches(inputs, error);
#pragma omp barrier
    }
    for (Step& st : steps_) {
      for (int part = t; part < 2 && !error[t]; part += team) {
        try {
          RunPart(st, part);
        } catch (...) {
          error[t] = std::current_exception();
        }
      }
#pragma omp barrier
    }
  }
  for (const std::exception_ptr& e : error)
    if (e) std::rethrow_exception(e);
}

}  // namespace navfeat::nn
