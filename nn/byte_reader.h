// Little-endian byte strings for the binary files of the engine and the trainer (weights
// .nvw, nn/weights_file.h; checkpoints .nvck, train/checkpoint.h): appending fixed-size
// values and named tensors, and sequential reads that name the file and the place being
// read when the bytes run out.
#ifndef NAVFEAT_NN_BYTE_READER_H_
#define NAVFEAT_NN_BYTE_READER_H_

#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

#include "common/error.h"
#include "nn/tensor.h"

namespace navfeat::nn {

inline void PutU32(std::string& s, uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }

struct ByteReader {
  const std::string& path;
  const std::string& bytes;
  size_t pos = 0;

  void Take(void* dst, size_t n, const std::string& where) {
    if (bytes.size() - pos < n) {
      throw common::FileError(path, where,
                              "file truncated (" + std::to_string(bytes.size()) + " bytes)");
    }
    std::memcpy(dst, bytes.data() + pos, n);
    pos += n;
  }
  uint32_t U32(const std::string& where) {
    uint32_t v;
    Take(&v, 4, where);
    return v;
  }
  // A u32 length, then that many bytes.
  std::string Str(const std::string& where) {
    const uint32_t n = U32(where);
    if (n > bytes.size() - pos) {
      throw common::FileError(path, where,
                              "file truncated or corrupt (length " + std::to_string(n) + ")");
    }
    std::string s(n, '\0');
    Take(s.data(), n, where);
    return s;
  }
};

// A named tensor record, as both files store them: the name (u32 length, bytes), the shape
// as four int32 (n, c, h, w), then the float32 values.
inline void PutNamedTensor(std::string& s, const std::string& name, const Tensor& t) {
  PutU32(s, static_cast<uint32_t>(name.size()));
  s += name;
  const Shape sh = t.shape();
  const int32_t d[4] = {sh.n, sh.c, sh.h, sh.w};
  s.append(reinterpret_cast<const char*>(d), sizeof d);
  s.append(reinterpret_cast<const char*>(t.data()), 4 * t.size());
}

// Reads record `index` of a file's tensors; errors name it ("tensor 3 (name)"): a shape
// side outside [0, 2^24] is corrupt, missing bytes are a truncated file.
inline std::pair<std::string, Tensor> ReadNamedTensor(ByteReader& r, uint32_t index) {
  const std::string where = "tensor " + std::to_string(index);
  std::string name = r.Str(where);
  int32_t d[4];
  r.Take(d, sizeof d, where + " (" + name + ")");
  for (int32_t v : d)
    if (v < 0 || v > (1 << 24))
      throw common::FileError(r.path, where + " (" + name + ")", "corrupt shape");
  Tensor t(Shape{d[0], d[1], d[2], d[3]});
  r.Take(t.data(), 4 * t.size(), where + " (" + name + ")");
  return {std::move(name), std::move(t)};
}

}  // namespace navfeat::nn

#endif  // NAVFEAT_NN_BYTE_READER_H_
