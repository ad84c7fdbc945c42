#include "nn/byte_reader.h"

#include <gtest/gtest.h>

namespace navfeat::nn {
namespace {

TEST(ByteReader, ReadsWhatWasPut) {
  std::string s;
  PutU32(s, 3);
  s += "abc";
  PutU32(s, 0x01020304u);
  ByteReader r{"f.bin", s};
  EXPECT_EQ(r.Str("name"), "abc");
  EXPECT_EQ(r.U32("value"), 0x01020304u);
  EXPECT_EQ(r.pos, s.size());
}

TEST(ByteReader, TruncationNamesFileAndPlace) {
  std::string s;
  PutU32(s, 10);  // a length beyond the end
  s += "ab";
  ByteReader r{"f.bin", s};
  try {
    r.Str("tensor 2 name");
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()), "f.bin: tensor 2 name: file truncated or corrupt (length 10)");
  }
  ByteReader short_read{"f.bin", std::string("xy")};
  EXPECT_THROW(short_read.U32("magic"), common::Error);
}

}  // namespace
}  // namespace navfeat::nn
