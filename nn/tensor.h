// A float32 tensor in NCHW layout (batch, channels, rows, columns; columns fastest),
// the one layout of the engine: docs/nn.md explains why NCHW was chosen over NHWC.
// Storage is 64-byte aligned and keeps its capacity when resized, so a buffer that is
// reused step after step is allocated (and its pages first touched) only once. A slack
// of kSlackFloats zeroed floats follows the data so vector kernels may over-read.
#ifndef NAVFEAT_NN_TENSOR_H_
#define NAVFEAT_NN_TENSOR_H_

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace navfeat::nn {

struct Shape {
  int n = 1, c = 1, h = 1, w = 1;
  int64_t size() const { return int64_t{n} * c * h * w; }
  int64_t plane() const { return int64_t{h} * w; }
  bool operator==(const Shape&) const = default;
  std::string ToString() const;  // "[n,c,h,w]"
};

class Tensor {
 public:
  static constexpr int64_t kSlackFloats = 64;

  Tensor() = default;
  explicit Tensor(Shape shape) { Resize(shape); }
  Tensor(int n, int c, int h, int w) { Resize({n, c, h, w}); }
  Tensor(const Tensor& other);
  Tensor& operator=(const Tensor& other);
  Tensor(Tensor&&) noexcept = default;
  Tensor& operator=(Tensor&&) noexcept = default;

  // Changes the shape; grows the storage only when the new size exceeds the capacity.
  // Contents are unspecified after a growing resize (new storage is zero-filled).
  void Resize(Shape shape);
  void SetZero();
  void Fill(float v);

  const Shape& shape() const { return shape_; }
  int64_t size() const { return shape_.size(); }
  float* data() { return data_.get(); }
  const float* data() const { return data_.get(); }
  float& operator[](int64_t i) { return data_.get()[i]; }
  float operator[](int64_t i) const { return data_.get()[i]; }
  float& at(int n, int c, int h, int w) {
    return data_.get()[((int64_t{n} * shape_.c + c) * shape_.h + h) * shape_.w + w];
  }
  float at(int n, int c, int h, int w) const {
    return data_.get()[((int64_t{n} * shape_.c + c) * shape_.h + h) * shape_.w + w];
  }
  // The whole tensor as a flat Eigen array, for element-wise code.
  Eigen::Map<Eigen::ArrayXf> flat() { return {data(), static_cast<Eigen::Index>(size())}; }
  Eigen::Map<const Eigen::ArrayXf> flat() const {
    return {data(), static_cast<Eigen::Index>(size())};
  }

 private:
  struct Free {
    void operator()(float* p) const;
  };
  Shape shape_{0, 0, 0, 0};
  int64_t capacity_ = 0;
  std::unique_ptr<float[], Free> data_;
};

}  // namespace navfeat::nn

#endif  // NAVFEAT_NN_TENSOR_H_
