#include "nn/adadelta.h"

#include <cmath>

namespace navfeat::nn {

Adadelta::Adadelta(std::vector<Parameter*> params, AdadeltaOptions options)
    : params_(std::move(params)), opt_(options) {
  for (Parameter* p : params_) {
    v_.emplace_back(p->value.shape());
    u_.emplace_back(p->value.shape());
    v_.back().SetZero();
    u_.back().SetZero();
    if (!(p->grad.shape() == p->value.shape())) {
      p->grad.Resize(p->value.shape());
      p->grad.SetZero();
    }
  }
}

void Adadelta::Step() {
  const float rho = opt_.rho, eps = opt_.eps, lr = opt_.lr, wd = opt_.weight_decay;
  for (size_t k = 0; k < params_.size(); ++k) {
    float* p = params_[k]->value.data();
    const float* gr = params_[k]->grad.data();
    float* v = v_[k].data();
    float* u = u_[k].data();
    const int64_t n = params_[k]->value.size();
#pragma omp parallel for schedule(static) if (n > 65536)
    for (int64_t i = 0; i < n; ++i) {
      const float g = wd != 0.0f ? gr[i] + wd * p[i] : gr[i];
      v[i] = v[i] * rho + (1.0f - rho) * g * g;
      const float delta = std::sqrt(u[i] + eps) / std::sqrt(v[i] + eps) * g;
      u[i] = u[i] * rho + (1.0f - rho) * delta * delta;
      p[i] -= lr * delta;
    }
  }
}

void Adadelta::ZeroGrad() {
  for (Parameter* p : params_) p->grad.SetZero();
}

}  // namespace navfeat::nn
