// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, init and final xor 0xFFFFFFFF) —
// the checksum of zlib.crc32 and of PNG, so Python can verify shards with the standard
// library. Slicing-by-8 tables: ~1 byte/cycle, far below the cost of augmenting a frame.
#ifndef NAVFEAT_COMMON_CRC32_H_
#define NAVFEAT_COMMON_CRC32_H_

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace navfeat::common {

// Continues a CRC: Crc32(b, Crc32(a)) == Crc32(a + b). Start with crc = 0.
uint32_t Crc32(const void* data, size_t size, uint32_t crc = 0);
inline uint32_t Crc32(std::string_view bytes, uint32_t crc = 0) {
  return Crc32(bytes.data(), bytes.size(), crc);
}

}  // namespace navfeat::common

#endif  // NAVFEAT_COMMON_CRC32_H_
