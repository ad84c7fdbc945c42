// Adadelta (Zeiler 2012) with exactly the update of torch.optim.Adadelta (torch 1.13):
//   g = grad + weight_decay * p
//   v = rho v + (1 - rho) g^2
//   delta = sqrt(u + eps) / sqrt(v + eps) * g
//   u = rho u + (1 - rho) delta^2
//   p = p - lr * delta
// with v, u starting at zero. Element-wise, so the result does not depend on threads.
#ifndef NAVFEAT_NN_ADADELTA_H_
#define NAVFEAT_NN_ADADELTA_H_

#include <vector>

#include "nn/tape.h"

namespace navfeat::nn {

struct AdadeltaOptions {
  float lr = 1.0f;
  float rho = 0.9f;
  float eps = 1e-6f;
  float weight_decay = 0.0f;
};

class Adadelta {
 public:
  Adadelta(std::vector<Parameter*> params, AdadeltaOptions options = {});
  void Step();
  void ZeroGrad();
  // The optimizer state, per parameter: square_avg (v) and acc_delta (u); mutable for
  // restoring a checkpoint.
  int size() const { return static_cast<int>(params_.size()); }
  const Tensor& square_avg(int i) const { return v_[i]; }
  const Tensor& acc_delta(int i) const { return u_[i]; }
  Tensor& square_avg(int i) { return v_[i]; }
  Tensor& acc_delta(int i) { return u_[i]; }
  const Parameter& parameter(int i) const { return *params_[i]; }

 private:
  std::vector<Parameter*> params_;
  AdadeltaOptions opt_;
  std::vector<Tensor> v_, u_;
};

}  // namespace navfeat::nn

#endif  // NAVFEAT_NN_ADADELTA_H_
