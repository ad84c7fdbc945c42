// Test helper: seeded uniform [-1, 1) floats with the tensor slack the kernels may read.
#ifndef NAVFEAT_NN_TEST_RANDOM_H_
#define NAVFEAT_NN_TEST_RANDOM_H_

#include <cstdint>
#include <vector>

#include "common/random.h"
#include "nn/tensor.h"

namespace navfeat::nn {

inline std::vector<float> RandomFloats(int64_t n, uint64_t seed) {
  common::Rng rng(seed);
  std::vector<float> v(n + Tensor::kSlackFloats, 0.0f);
  for (int64_t i = 0; i < n; ++i) v[i] = static_cast<float>(rng.Uniform(-1.0, 1.0));
  return v;
}

}  // namespace navfeat::nn

#endif  // NAVFEAT_NN_TEST_RANDOM_H_
