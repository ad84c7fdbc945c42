#include "nn/tensor.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>

namespace navfeat::nn {

std::string Shape::ToString() const {
  return "[" + std::to_string(n) + "," + std::to_string(c) + "," + std::to_string(h) + "," +
         std::to_string(w) + "]";
}

void Tensor::Free::operator()(float* p) const { std::free(p); }

Tensor::Tensor(const Tensor& other) { *this = other; }

Tensor& Tensor::operator=(const Tensor& other) {
  if (this == &other) return *this;
  Resize(other.shape_);
  if (size() > 0) std::memcpy(data(), other.data(), sizeof(float) * size());
  return *this;
}

void Tensor::Resize(Shape shape) {
  shape_ = shape;
  const int64_t need = shape.size();
  if (need <= capacity_ && data_) return;
  const int64_t floats = need + kSlackFloats;
  const size_t bytes = (sizeof(float) * floats + 63) / 64 * 64;
  void* p = std::aligned_alloc(64, bytes);
  if (p == nullptr) throw std::bad_alloc();
  std::memset(p, 0, bytes);
  data_.reset(static_cast<float*>(p));
  capacity_ = need;
}

void Tensor::SetZero() {
  if (size() > 0) std::memset(data(), 0, sizeof(float) * size());
}

void Tensor::Fill(float v) { std::fill(data(), data() + size(), v); }

}  // namespace navfeat::nn
