#include "nn/init.h"

#include <cmath>

namespace navfeat::nn {

void KaimingNormal(Tensor& w, common::Rng& rng) {
  const int64_t fan_in = int64_t{w.shape().c} * w.shape().h * w.shape().w;
  const double stddev = std::sqrt(2.0 / static_cast<double>(fan_in));
  for (int64_t i = 0; i < w.size(); ++i) w[i] = static_cast<float>(rng.Normal(0.0, stddev));
}

}  // namespace navfeat::nn
