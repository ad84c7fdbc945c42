#include "common/crc32.h"

#include <gtest/gtest.h>

#include <string>

namespace navfeat::common {
namespace {

TEST(Crc32Test, MatchesTheStandardCheckValue) {
  // The CRC-32 catalogue's check value, also zlib.crc32(b"123456789").
  EXPECT_EQ(Crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(Crc32(""), 0u);
  EXPECT_EQ(Crc32("a"), 0xE8B7BE43u);
}

TEST(Crc32Test, ContinuesAcrossChunksAndLongInputs) {
  std::string s;
  for (int i = 0; i < 1000; ++i) s.push_back(static_cast<char>(i * 7 + 3));
  const uint32_t whole = Crc32(s);
  for (size_t cut : {0, 1, 7, 8, 9, 500, 999, 1000}) {
    EXPECT_EQ(Crc32(std::string_view(s).substr(cut), Crc32(std::string_view(s).substr(0, cut))),
              whole)
        << cut;
  }
  // Byte-wise reference (the slicing tables must agree with the plain algorithm).
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : s) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  EXPECT_EQ(whole, ~c);
}

}  // namespace
}  // namespace navfeat::common
