// Kaiming (He et al. 2015) normal initialisation for ReLU networks, fan-in mode:
// w ~ N(0, 2 / fan_in), fan_in = in_channels * k * k (torch.nn.init.kaiming_normal_
// with mode='fan_in', nonlinearity='relu'), drawn through common/random.h so the
// same seed gives the same bytes on every platform.
#ifndef NAVFEAT_NN_INIT_H_
#define NAVFEAT_NN_INIT_H_

#include "common/random.h"
#include "nn/tensor.h"

namespace navfeat::nn {

// w is [cout, cin, k, k].
void KaimingNormal(Tensor& w, common::Rng& rng);

}  // namespace navfeat::nn

#endif  // NAVFEAT_NN_INIT_H_
