// Little-endian byte strings for the binary files of train/ (weights .nvw, checkpoints
// .nvck): appending fixed-size values, and sequential reads that name the file and the
// place being read when the bytes run out.
#ifndef NAVFEAT_NN_BYTE_READER_H_
#define NAVFEAT_NN_BYTE_READER_H_

#include <cstdint>
#include <cstring>
#include <string>

#include "common/error.h"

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

}  // namespace navfeat::nn

#endif  // NAVFEAT_NN_BYTE_READER_H_
