#include "nn/ops.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "nn/conv.h"

namespace navfeat::nn::ops {
namespace {

using common::Error;

constexpr int64_t kParallelMin = 1 << 15;  // smaller element-wise loops stay serial

void Require(bool ok, const char* op, const std::string& what) {
  if (!ok) throw Error(std::string(op) + ": " + what);
}

// Sum of f(i), i < n, over 16 float lanes (vectorizable without -ffast-math) folded
// into a double: fixed order, so the same on every run and thread count.
template <class F>
double LaneSum(int64_t n, F f) {
  float lane[16] = {};
  int64_t i = 0;
  for (; i + 16 <= n; i += 16)
    for (int j = 0; j < 16; ++j) lane[j] += f(i + j);
  double s = 0.0;
  for (; i < n; ++i) s += f(i);
  for (float v : lane) s += v;
  return s;
}

// out[i] = v(i), or out[i] += v(i) when accumulating.
template <class F>
void Write(float* out, int64_t n, bool accumulate, F v) {
  if (accumulate) {
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (int64_t i = 0; i < n; ++i) out[i] += v(i);
  } else {
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (int64_t i = 0; i < n; ++i) out[i] = v(i);
  }
}

conv::ConvGeom Geom(const Shape& x, const Shape& w, int stride, int pad) {
  return conv::ConvGeom{x.c, w.n, w.h, stride, pad, x.h, x.w};
}

Var Unary(Tape& t, Op op, Var x) {
  Var out;
  Node& n = t.NewNode(op, &out, {x});
  n.value.Resize(t.value(x).shape());
  return out;
}

Var Scalar(Tape& t, Op op, Var x) {
  Var out;
  Node& n = t.NewNode(op, &out, {x});
  n.value.Resize({1, 1, 1, 1});
  return out;
}

}  // namespace

Var Conv2d(Tape& t, Var x, Var w, Var b, int stride, int pad) {
  const Shape xs = t.value(x).shape(), ws = t.value(w).shape();
  Require(ws.c == xs.c && ws.h == ws.w, "Conv2d",
          "weights " + ws.ToString() + " do not fit input " + xs.ToString());
  Require(!b.valid() || t.value(b).size() == ws.n, "Conv2d", "bias size != output channels");
  const conv::ConvGeom g = Geom(xs, ws, stride, pad);
  Require(g.ho() > 0 && g.wo() > 0, "Conv2d", "input " + xs.ToString() + " too small");
  Var out;
  Node& n = t.NewNode(Op::kConv2d, &out, {x, w, b});
  n.i0 = stride;
  n.i1 = pad;
  n.value.Resize({xs.n, ws.n, g.ho(), g.wo()});
  conv::Epilogue e;
  e.bias = b.valid() ? t.value(b).data() : nullptr;
  conv::Forward(g, xs.n, t.value(x).data(), t.value(w).data(), e, n.value.data(), t.scratch());
  return out;
}

Var BatchNorm2d(Tape& t, Var x, Var gamma, Var beta, BatchNormState& st, bool training) {
  const Shape s = t.value(x).shape();
  const int C = s.c;
  Require(t.value(gamma).size() == C && t.value(beta).size() == C && st.running_mean.size() == C &&
              st.running_var.size() == C,
          "BatchNorm2d", "parameters do not have " + std::to_string(C) + " channels");
  const int64_t P = s.plane(), M = int64_t{s.n} * P;
  Require(!training || M > 1, "BatchNorm2d", "training needs more than one value per channel");
  Var out;
  Node& n = t.NewNode(Op::kBatchNorm2d, &out, {x, gamma, beta});
  n.bn = &st;
  n.training = training;
  n.value.Resize(s);
  n.saved.Resize({1, 2, 1, C});  // mean, inverse std
  const float* xd = t.value(x).data();
  const float* gd = t.value(gamma).data();
  const float* bd = t.value(beta).data();
  float* y = n.value.data();
  float* saved = n.saved.data();
#pragma omp parallel for schedule(dynamic, 1)
  for (int c = 0; c < C; ++c) {
    double mean, var;
    if (training) {
      double sum = 0.0;
      for (int i = 0; i < s.n; ++i) {
        const float* p = xd + (int64_t{i} * C + c) * P;
        sum += LaneSum(P, [p](int64_t j) { return p[j]; });
      }
      mean = sum / M;
      const float mf = static_cast<float>(mean);
      double sq = 0.0;
      for (int i = 0; i < s.n; ++i) {
        const float* p = xd + (int64_t{i} * C + c) * P;
        sq += LaneSum(P, [p, mf](int64_t j) { return (p[j] - mf) * (p[j] - mf); });
      }
      var = sq / M;
      const float m = st.momentum;
      st.running_mean[c] = (1.0f - m) * st.running_mean[c] + m * static_cast<float>(mean);
      st.running_var[c] =
          (1.0f - m) * st.running_var[c] + m * static_cast<float>(var * M / (M - 1));
    } else {
      mean = st.running_mean[c];
      var = st.running_var[c];
    }
    const float inv = static_cast<float>(1.0 / std::sqrt(var + st.eps));
    saved[c] = static_cast<float>(mean);
    saved[C + c] = inv;
    const float a = inv * gd[c], bb = bd[c] - static_cast<float>(mean) * a;
    for (int i = 0; i < s.n; ++i) {
      const float* p = xd + (int64_t{i} * C + c) * P;
      float* q = y + (int64_t{i} * C + c) * P;
      for (int64_t j = 0; j < P; ++j) q[j] = p[j] * a + bb;
    }
  }
  return out;
}

Var Relu(Tape& t, Var x) {
  Var out = Unary(t, Op::kRelu, x);
  const float* a = t.value(x).data();
  Write(t.node(out.id).value.data(), t.value(x).size(), false,
        [a](int64_t i) { return a[i] > 0.0f ? a[i] : 0.0f; });
  return out;
}

Var Add(Tape& t, Var a, Var b) {
  Require(t.value(a).shape() == t.value(b).shape(), "Add",
          t.value(a).shape().ToString() + " != " + t.value(b).shape().ToString());
  Var out;
  Node& n = t.NewNode(Op::kAdd, &out, {a, b});
  n.value.Resize(t.value(a).shape());
  const float* pa = t.value(a).data();
  const float* pb = t.value(b).data();
  Write(n.value.data(), n.value.size(), false, [pa, pb](int64_t i) { return pa[i] + pb[i]; });
  return out;
}

Var Concat(Tape& t, Var a, Var b) {
  const Shape sa = t.value(a).shape(), sb = t.value(b).shape();
  Require(sa.n == sb.n && sa.h == sb.h && sa.w == sb.w, "Concat",
          sa.ToString() + " and " + sb.ToString() + " differ outside the channels");
  Var out;
  Node& n = t.NewNode(Op::kConcat, &out, {a, b});
  n.value.Resize({sa.n, sa.c + sb.c, sa.h, sa.w});
  const int64_t la = sa.c * sa.plane(), lb = sb.c * sb.plane();
  for (int i = 0; i < sa.n; ++i) {
    std::copy_n(t.value(a).data() + i * la, la, n.value.data() + i * (la + lb));
    std::copy_n(t.value(b).data() + i * lb, lb, n.value.data() + i * (la + lb) + la);
  }
  return out;
}

Var Sigmoid(Tape& t, Var x) {
  Var out = Unary(t, Op::kSigmoid, x);
  const float* a = t.value(x).data();
  Write(t.node(out.id).value.data(), t.value(x).size(), false,
        [a](int64_t i) { return 1.0f / (1.0f + std::exp(-a[i])); });
  return out;
}

namespace {
// Softmax or log-softmax over the channels of every pixel.
void ChannelSoftmax(const Tensor& x, Tensor& y, bool log) {
  const Shape s = x.shape();
  const int64_t P = s.plane();
  for (int i = 0; i < s.n; ++i)
    for (int64_t p = 0; p < P; ++p) {
      const float* xi = x.data() + int64_t{i} * s.c * P + p;
      float* yi = y.data() + int64_t{i} * s.c * P + p;
      float mx = xi[0];
      for (int c = 1; c < s.c; ++c) mx = std::max(mx, xi[c * P]);
      double sum = 0.0;
      for (int c = 0; c < s.c; ++c) sum += std::exp(double{xi[c * P]} - mx);
      const double lse = mx + std::log(sum);
      for (int c = 0; c < s.c; ++c) {
        const double lp = xi[c * P] - lse;
        yi[c * P] = static_cast<float>(log ? lp : std::exp(lp));
      }
    }
}
}  // namespace

Var Softmax(Tape& t, Var x) {
  Var out = Unary(t, Op::kSoftmax, x);
  ChannelSoftmax(t.value(x), t.node(out.id).value, false);
  return out;
}

Var LogSoftmax(Tape& t, Var x) {
  Var out = Unary(t, Op::kLogSoftmax, x);
  ChannelSoftmax(t.value(x), t.node(out.id).value, true);
  return out;
}

Var SliceChannels(Tape& t, Var x, int c0, int c1) {
  const Shape s = t.value(x).shape();
  Require(0 <= c0 && c0 < c1 && c1 <= s.c, "SliceChannels",
          "bad range [" + std::to_string(c0) + "," + std::to_string(c1) + ") of " + s.ToString());
  Var out;
  Node& n = t.NewNode(Op::kSliceChannels, &out, {x});
  n.i0 = c0;
  n.i1 = c1;
  n.value.Resize({s.n, c1 - c0, s.h, s.w});
  const int64_t P = s.plane(), len = (c1 - c0) * P;
  for (int i = 0; i < s.n; ++i)
    std::copy_n(t.value(x).data() + (int64_t{i} * s.c + c0) * P, len, n.value.data() + i * len);
  return out;
}

Var MaskedNll(Tape& t, Var logp, const Tensor& classes, const Tensor& mask) {
  const Shape s = t.value(logp).shape();
  const Shape cell{s.n, 1, s.h, s.w};
  Require(classes.shape() == cell && mask.shape() == cell, "MaskedNll",
          "class / mask must be " + cell.ToString());
  Var out = Scalar(t, Op::kMaskedNll, logp);
  Node& n = t.node(out.id);
  n.t0 = &classes;
  n.t1 = &mask;
  const int64_t P = s.plane();
  double sum = 0.0, count = 0.0;
  for (int i = 0; i < s.n; ++i)
    for (int64_t p = 0; p < P; ++p) {
      const float m = mask[int64_t{i} * P + p];
      if (m == 0.0f) continue;
      const int k = static_cast<int>(classes[int64_t{i} * P + p]);
      Require(0 <= k && k < s.c, "MaskedNll", "class index " + std::to_string(k) + " out of range");
      sum -= double{m} * t.value(logp)[(int64_t{i} * s.c + k) * P + p];
      count += m;
    }
  n.count = count;
  n.value[0] = count > 0 ? static_cast<float>(sum / count) : 0.0f;
  return out;
}

Var Mse(Tape& t, Var pred, const Tensor& target, const Tensor* mask) {
  const Shape s = t.value(pred).shape();
  Require(target.shape() == s, "Mse",
          "target " + target.shape().ToString() + " != prediction " + s.ToString());
  Require(!mask || mask->shape() == Shape{s.n, 1, s.h, s.w}, "Mse", "mask must be [N,1,H,W]");
  Var out = Scalar(t, Op::kMse, pred);
  Node& n = t.node(out.id);
  n.t0 = &target;
  n.t1 = mask;
  const int64_t P = s.plane();
  const float* x = t.value(pred).data();
  double sum = 0.0, count = 0.0;
  for (int i = 0; i < s.n; ++i)
    for (int64_t p = 0; p < P; ++p) {
      const double m = mask ? (*mask)[int64_t{i} * P + p] : 1.0;
      if (m == 0.0) continue;
      for (int c = 0; c < s.c; ++c) {
        const int64_t k = (int64_t{i} * s.c + c) * P + p;
        const double d = double{x[k]} - target[k];
        sum += m * d * d;
      }
      count += m * s.c;
    }
  n.count = count;
  n.value[0] = count > 0 ? static_cast<float>(sum / count) : 0.0f;
  return out;
}

Var Sum(Tape& t, Var x) {
  Var out = Scalar(t, Op::kSum, x);
  const float* a = t.value(x).data();
  t.node(out.id).value[0] =
      static_cast<float>(LaneSum(t.value(x).size(), [a](int64_t i) { return a[i]; }));
  return out;
}

Var Mean(Tape& t, Var x) {
  Var out = Scalar(t, Op::kMean, x);
  const float* a = t.value(x).data();
  const int64_t n = t.value(x).size();
  t.node(out.id).value[0] = static_cast<float>(LaneSum(n, [a](int64_t i) { return a[i]; }) / n);
  return out;
}

Var Scale(Tape& t, Var x, float f) {
  Var out = Unary(t, Op::kScale, x);
  Node& n = t.node(out.id);
  n.f0 = f;
  const float* a = t.value(x).data();
  Write(n.value.data(), n.value.size(), false, [a, f](int64_t i) { return f * a[i]; });
  return out;
}

// ---------------------------------------------------------------------------------------
// Backward rules: node.grad holds dL/d(output); each rule adds dL/d(input) for every
// input that needs it.

namespace {

void BackwardConv(Tape& t, Node& n) {
  const Tensor& x = t.value(Var{n.in[0]});
  const Tensor& w = t.value(Var{n.in[1]});
  const conv::ConvGeom g = Geom(x.shape(), w.shape(), n.i0, n.i1);
  const int N = x.shape().n;
  const float* dy = n.grad.data();
  bool acc;
  if (t.NeedsGrad(n.in[0])) {
    float* dx = t.GradBuffer(n.in[0], &acc);
    conv::BackwardData(g, N, dy, w.data(), dx, acc, t.scratch());
  }
  float* db = nullptr;
  if (t.NeedsGrad(n.in[2])) {
    db = t.GradBuffer(n.in[2], &acc);
    if (!acc) std::fill_n(db, g.cout, 0.0f);
  }
  if (t.NeedsGrad(n.in[1])) {
    float* dw = t.GradBuffer(n.in[1], &acc);
    if (!acc) std::fill_n(dw, w.size(), 0.0f);
    conv::BackwardWeights(g, N, x.data(), dy, dw, db, t.scratch());
  } else if (db != nullptr) {
    const int64_t P = int64_t{g.ho()} * g.wo();
    for (int co = 0; co < g.cout; ++co) {
      double s = 0.0;
      for (int i = 0; i < N; ++i)
        for (int64_t p = 0; p < P; ++p) s += dy[(int64_t{i} * g.cout + co) * P + p];
      db[co] += static_cast<float>(s);
    }
  }
}

void BackwardBatchNorm(Tape& t, Node& n) {
  const Tensor& x = t.value(Var{n.in[0]});
  const Shape s = x.shape();
  const int C = s.c;
  const int64_t P = s.plane(), M = int64_t{s.n} * P;
  const float* gam = t.value(Var{n.in[1]}).data();
  const float* dy = n.grad.data();
  const float* xd = x.data();
  bool acc_x = false, acc_g = false, acc_b = false;
  float* dx = t.NeedsGrad(n.in[0]) ? t.GradBuffer(n.in[0], &acc_x) : nullptr;
  float* dg = t.NeedsGrad(n.in[1]) ? t.GradBuffer(n.in[1], &acc_g) : nullptr;
  float* dbeta = t.NeedsGrad(n.in[2]) ? t.GradBuffer(n.in[2], &acc_b) : nullptr;
  const bool training = n.training;
  const float* saved = n.saved.data();
#pragma omp parallel for schedule(dynamic, 1)
  for (int c = 0; c < C; ++c) {
    const float mean = saved[c], inv = saved[C + c];
    double sdy = 0.0, sdyx = 0.0;
    for (int i = 0; i < s.n; ++i) {
      const float* g = dy + (int64_t{i} * C + c) * P;
      const float* p = xd + (int64_t{i} * C + c) * P;
      sdy += LaneSum(P, [g](int64_t j) { return g[j]; });
      sdyx += LaneSum(P, [g, p, mean](int64_t j) { return g[j] * (p[j] - mean); });
    }
    sdyx *= inv;  // sum of dy * xhat
    if (dg) dg[c] = (acc_g ? dg[c] : 0.0f) + static_cast<float>(sdyx);
    if (dbeta) dbeta[c] = (acc_b ? dbeta[c] : 0.0f) + static_cast<float>(sdy);
    if (!dx) continue;
    // dx = gamma inv (dy - mean(dy) - xhat mean(dy xhat)) in training; gamma inv dy in eval.
    const float k1 = gam[c] * inv;
    const float k2 = training ? static_cast<float>(-k1 * inv * sdyx / M) : 0.0f;
    const float k3 = training ? static_cast<float>(-k1 * sdy / M) - k2 * mean : 0.0f;
    for (int i = 0; i < s.n; ++i) {
      const float* g = dy + (int64_t{i} * C + c) * P;
      const float* p = xd + (int64_t{i} * C + c) * P;
      float* o = dx + (int64_t{i} * C + c) * P;
      if (acc_x) {
        for (int64_t j = 0; j < P; ++j) o[j] += k1 * g[j] + k2 * p[j] + k3;
      } else {
        for (int64_t j = 0; j < P; ++j) o[j] = k1 * g[j] + k2 * p[j] + k3;
      }
    }
  }
}

void BackwardSoftmax(Tape& t, Node& n, bool log) {
  const Shape s = n.value.shape();
  const int64_t P = s.plane();
  bool acc;
  float* dx = t.GradBuffer(n.in[0], &acc);
  for (int i = 0; i < s.n; ++i)
    for (int64_t p = 0; p < P; ++p) {
      const int64_t base = int64_t{i} * s.c * P + p;
      const float* y = n.value.data() + base;
      const float* g = n.grad.data() + base;
      double dot = 0.0;
      for (int c = 0; c < s.c; ++c) dot += log ? double{g[c * P]} : double{g[c * P]} * y[c * P];
      for (int c = 0; c < s.c; ++c) {
        const double v =
            log ? g[c * P] - std::exp(double{y[c * P]}) * dot : y[c * P] * (g[c * P] - dot);
        float& o = dx[base + c * P];
        o = static_cast<float>(acc ? o + v : v);
      }
    }
}

// The backward rule of node `id`: adds its input gradients (+=) from its own.
void BackwardNode(Tape& t, int id) {
  Node& n = t.node(id);
  const float* g = n.grad.data();
  bool acc;
  switch (n.op) {
    case Op::kLeaf:
      return;
    case Op::kConv2d:
      return BackwardConv(t, n);
    case Op::kBatchNorm2d:
      return BackwardBatchNorm(t, n);
    case Op::kRelu: {
      const float* y = n.value.data();
      float* dx = t.GradBuffer(n.in[0], &acc);
      return Write(dx, n.value.size(), acc, [g, y](int64_t i) {
        // Both loads unconditional: a select the compiler vectorises (a
        // conditional load of g is a data-dependent branch, ~12 % of a step).
        const float gi = g[i];
        return y[i] > 0.0f ? gi : 0.0f;
      });
    }
    case Op::kAdd:
      for (int k = 0; k < 2; ++k) {
        if (!t.NeedsGrad(n.in[k])) continue;
        float* d = t.GradBuffer(n.in[k], &acc);
        Write(d, n.value.size(), acc, [g](int64_t i) { return g[i]; });
      }
      return;
    case Op::kConcat: {
      const Shape sa = t.value(Var{n.in[0]}).shape(), sb = t.value(Var{n.in[1]}).shape();
      const int64_t la = sa.c * sa.plane(), lb = sb.c * sb.plane();
      for (int k = 0; k < 2; ++k) {
        if (!t.NeedsGrad(n.in[k])) continue;
        float* d = t.GradBuffer(n.in[k], &acc);
        const int64_t len = k == 0 ? la : lb, off = k == 0 ? 0 : la;
        for (int i = 0; i < sa.n; ++i) {
          const float* src = g + i * (la + lb) + off;
          Write(d + i * len, len, acc, [src](int64_t j) { return src[j]; });
        }
      }
      return;
    }
    case Op::kSigmoid: {
      const float* y = n.value.data();
      float* dx = t.GradBuffer(n.in[0], &acc);
      return Write(dx, n.value.size(), acc,
                   [g, y](int64_t i) { return g[i] * y[i] * (1.0f - y[i]); });
    }
    case Op::kSoftmax:
      return BackwardSoftmax(t, n, false);
    case Op::kLogSoftmax:
      return BackwardSoftmax(t, n, true);
    case Op::kSliceChannels: {
      const Shape s = t.value(Var{n.in[0]}).shape();
      float* dx = t.GradBuffer(n.in[0], &acc);
      if (!acc) std::fill_n(dx, s.size(), 0.0f);
      const int64_t P = s.plane(), len = (n.i1 - n.i0) * P;
      for (int i = 0; i < s.n; ++i) {
        float* d = dx + (int64_t{i} * s.c + n.i0) * P;
        for (int64_t j = 0; j < len; ++j) d[j] += g[i * len + j];
      }
      return;
    }
    case Op::kMaskedNll: {
      const Shape s = t.value(Var{n.in[0]}).shape();
      float* dx = t.GradBuffer(n.in[0], &acc);
      if (!acc) std::fill_n(dx, s.size(), 0.0f);
      if (n.count <= 0) return;
      const int64_t P = s.plane();
      for (int i = 0; i < s.n; ++i)
        for (int64_t p = 0; p < P; ++p) {
          const float m = (*n.t1)[int64_t{i} * P + p];
          if (m == 0.0f) continue;
          const int k = static_cast<int>((*n.t0)[int64_t{i} * P + p]);
          dx[(int64_t{i} * s.c + k) * P + p] -= static_cast<float>(g[0] * m / n.count);
        }
      return;
    }
    case Op::kMse: {
      const Tensor& x = t.value(Var{n.in[0]});
      const Shape s = x.shape();
      float* dx = t.GradBuffer(n.in[0], &acc);
      const int64_t P = s.plane();
      const double scale = n.count > 0 ? 2.0 * g[0] / n.count : 0.0;
      for (int i = 0; i < s.n; ++i)
        for (int c = 0; c < s.c; ++c)
          for (int64_t p = 0; p < P; ++p) {
            const int64_t k = (int64_t{i} * s.c + c) * P + p;
            const double m = n.t1 ? (*n.t1)[int64_t{i} * P + p] : 1.0;
            const float v = static_cast<float>(scale * m * (double{x[k]} - (*n.t0)[k]));
            dx[k] = acc ? dx[k] + v : v;
          }
      return;
    }
    case Op::kSum:
    case Op::kMean: {
      const int64_t size = t.value(Var{n.in[0]}).size();
      const float v = n.op == Op::kSum ? g[0] : static_cast<float>(double{g[0]} / size);
      float* dx = t.GradBuffer(n.in[0], &acc);
      return Write(dx, size, acc, [v](int64_t) { return v; });
    }
    case Op::kScale: {
      const float f = n.f0;
      float* dx = t.GradBuffer(n.in[0], &acc);
      return Write(dx, n.value.size(), acc, [g, f](int64_t i) { return f * g[i]; });
    }
  }
}

}  // namespace

void Backward(Tape& t, Var v) {
  if (t.value(v).size() != 1) {
    throw Error("ops::Backward: the output must be a scalar, got " + t.value(v).shape().ToString());
  }
  Tensor one(1, 1, 1, 1);
  one[0] = 1.0f;
  Backward(t, v, one);
}

void Backward(Tape& t, Var v, const Tensor& seed) {
  if (!(seed.shape() == t.value(v).shape())) {
    throw Error("ops::Backward: seed " + seed.shape().ToString() + " != output " +
                t.value(v).shape().ToString());
  }
  for (int i = 0; i < t.size(); ++i) t.node(i).has_grad = false;
  bool acc;
  float* g = t.GradBuffer(v.id, &acc);
  for (int64_t i = 0; i < seed.size(); ++i) g[i] = acc ? g[i] + seed[i] : seed[i];
  for (int i = v.id; i >= 0; --i) {
    Node& n = t.node(i);
    if (n.op == Op::kLeaf || !n.requires_grad || !n.has_grad) continue;
    BackwardNode(t, i);
  }
}

}  // namespace navfeat::nn::ops
