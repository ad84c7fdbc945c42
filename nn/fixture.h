// Reader of the reference fixtures written by scripts/write-nn-fixtures (PyTorch):
// "NVFX", u32 version (1), u32 count, then per tensor u32 name length, name, u32 rank (4),
// 4 x i32 NCHW shape, float32 data; little-endian. And the value-by-value comparison the
// tests report (maximum absolute and relative error).
#ifndef NAVFEAT_NN_FIXTURE_H_
#define NAVFEAT_NN_FIXTURE_H_

#include <map>
#include <string>

#include "nn/tensor.h"

namespace navfeat::nn {

class Fixture {
 public:
  static constexpr uint32_t kVersion = 1;
  // Throws a FileError naming the file, the tensor index / header and what was expected.
  static Fixture Load(const std::string& path);
  // Throws an Error naming the fixture and the missing tensor.
  const Tensor& at(const std::string& name) const;
  bool contains(const std::string& name) const { return tensors_.count(name) > 0; }
  const std::map<std::string, Tensor>& tensors() const { return tensors_; }

 private:
  std::string path_;
  std::map<std::string, Tensor> tensors_;
};

struct Diff {
  double max_abs = 0.0;
  double max_rel = 0.0;  // |got - want| / max(|want|, 1e-3)
  bool shape_ok = true;
  // True when every element has |got - want| <= atol + rtol |want|.
  bool within = true;
};

// Compares value by value and prints "<label>: max abs .. rel .." to stdout.
Diff Compare(const std::string& label, const Tensor& got, const Tensor& want, double atol,
             double rtol);

}  // namespace navfeat::nn

#endif  // NAVFEAT_NN_FIXTURE_H_
