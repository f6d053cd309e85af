#include "datasets/waymo/crc32c.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace trajbench::waymo {
namespace {

// Bit-at-a-time CRC-32C straight from the definition, to check the table-driven code against.
uint32_t BitwiseCrc32c(const std::string& data) {
  uint32_t crc = 0xFFFFFFFFu;
  for (const char c : data) {
    crc ^= static_cast<unsigned char>(c);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0x82F63B78u & (0u - (crc & 1u)));
  }
  return ~crc;
}

TEST(Crc32cTest, CheckValueOfTheDigitString) { EXPECT_EQ(Crc32c("123456789"), 0xE3069283u); }

TEST(Crc32cTest, EmptyInputIsZero) { EXPECT_EQ(Crc32c(""), 0u); }

// RFC 3720 (iSCSI) appendix B.4.
TEST(Crc32cTest, Rfc3720Vectors) {
  EXPECT_EQ(Crc32c(std::string(32, '\0')), 0x8A9136AAu);
  EXPECT_EQ(Crc32c(std::string(32, '\xFF')), 0x62A8AB43u);
  std::string ascending;
  std::string descending;
  for (int i = 0; i < 32; ++i) {
    ascending.push_back(static_cast<char>(i));
    descending.push_back(static_cast<char>(31 - i));
  }
  EXPECT_EQ(Crc32c(ascending), 0x46DD794Eu);
  EXPECT_EQ(Crc32c(descending), 0x113FDB5Cu);
}

// Every length 0..80 and every start alignment 0..7 exercises the 8-byte loop and the tail.
TEST(Crc32cTest, MatchesBitwiseDefinitionForAllLengthsAndAlignments) {
  std::string buffer;
  for (int i = 0; i < 96; ++i) buffer.push_back(static_cast<char>((i * 37 + 11) & 0xFF));
  for (size_t start = 0; start < 8; ++start) {
    for (size_t length = 0; length <= 80; ++length) {
      const std::string piece = buffer.substr(start, length);
      EXPECT_EQ(Crc32c(piece), BitwiseCrc32c(piece)) << "start " << start << " length " << length;
    }
  }
}

// Rotate right by 15, then add 0xa282ead8 mod 2^32; values worked out by hand.
TEST(MaskTfRecordCrcTest, RotatesAndAddsTheDelta) {
  EXPECT_EQ(MaskTfRecordCrc(0u), 0xa282ead8u);
  EXPECT_EQ(MaskTfRecordCrc(1u), 0xa284ead8u);           // 1 -> 0x00020000
  EXPECT_EQ(MaskTfRecordCrc(0x00008000u), 0xa282ead9u);  // bit 15 -> bit 0
  EXPECT_EQ(MaskTfRecordCrc(0xFFFFFFFFu), 0xa282ead7u);  // wraps around 2^32
  EXPECT_EQ(MaskTfRecordCrc(0xE3069283u), 0xC78AB0E5u);  // 0x2507C60D + delta
}

}  // namespace
}  // namespace trajbench::waymo
