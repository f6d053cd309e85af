#include "datasets/argoverse2/rle_hybrid.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace trajbench::argoverse2 {
namespace {

using ::testing::ElementsAre;
using ::testing::ElementsAreArray;
using ::testing::HasSubstr;

absl::StatusOr<std::vector<uint32_t>> DecodeAll(const std::vector<uint8_t>& data, int bit_width,
                                                size_t count) {
  RleHybridDecoder decoder(data, bit_width);
  std::vector<uint32_t> out(count);
  if (absl::Status status = decoder.Decode(out); !status.ok()) return status;
  return out;
}

// Parquet encoding spec: bit width 3, values 0..7 bit-packed LSB first are 0x88 0xC6 0xFA; the run
// header for one group of 8 is (1 << 1) | 1 = 0x03.
TEST(RleHybridDecoderTest, DecodesTheSpecBitPackedExample) {
  absl::StatusOr<std::vector<uint32_t>> values = DecodeAll({0x03, 0x88, 0xC6, 0xFA}, 3, 8);
  ASSERT_TRUE(values.ok()) << values.status();
  EXPECT_THAT(*values, ElementsAre(0, 1, 2, 3, 4, 5, 6, 7));
}

TEST(RleHybridDecoderTest, DecodesRleRun) {
  // Header 5 << 1 = 0x0A, value 4 in one byte.
  absl::StatusOr<std::vector<uint32_t>> values = DecodeAll({0x0A, 0x04}, 3, 5);
  ASSERT_TRUE(values.ok()) << values.status();
  EXPECT_THAT(*values, ElementsAre(4, 4, 4, 4, 4));
}

TEST(RleHybridDecoderTest, DecodesMixedRunsOfDefinitionLevels) {
  // Bit width 1: bit-packed 1,0,1,1,0,0,0,1 = 0b10001101 = 0x8D; then RLE 300 ones (0xD8 0x04).
  absl::StatusOr<std::vector<uint32_t>> values = DecodeAll({0x03, 0x8D, 0xD8, 0x04, 0x01}, 1, 308);
  ASSERT_TRUE(values.ok()) << values.status();
  EXPECT_THAT(std::vector<uint32_t>(values->begin(), values->begin() + 8),
              ElementsAre(1, 0, 1, 1, 0, 0, 0, 1));
  EXPECT_EQ(std::count(values->begin() + 8, values->end(), 1u), 300);
}

TEST(RleHybridDecoderTest, StopsInsideTheLastGroup) {
  // 5 values of the spec example; the group's padding values are never produced.
  absl::StatusOr<std::vector<uint32_t>> values = DecodeAll({0x03, 0x88, 0xC6, 0xFA}, 3, 5);
  ASSERT_TRUE(values.ok()) << values.status();
  EXPECT_THAT(*values, ElementsAre(0, 1, 2, 3, 4));
}

TEST(RleHybridDecoderTest, ContinuesAcrossCalls) {
  const std::vector<uint8_t> data = {0x03, 0x88, 0xC6, 0xFA, 0x06, 0x02};
  RleHybridDecoder decoder(data, 3);
  std::vector<uint32_t> first(6);
  ASSERT_TRUE(decoder.Decode(first).ok());
  std::vector<uint32_t> second(5);
  ASSERT_TRUE(decoder.Decode(second).ok());
  EXPECT_THAT(first, ElementsAre(0, 1, 2, 3, 4, 5));
  EXPECT_THAT(second, ElementsAre(6, 7, 2, 2, 2));
  EXPECT_EQ(decoder.bytes_consumed(), data.size());
}

TEST(RleHybridDecoderTest, BitWidthZeroNeedsNoValueBytes) {
  // RLE run of 10 (header 0x14) and a bit-packed group of 8 (header 0x03) with no data bytes.
  absl::StatusOr<std::vector<uint32_t>> values = DecodeAll({0x14, 0x03}, 0, 18);
  ASSERT_TRUE(values.ok()) << values.status();
  EXPECT_THAT(*values, ElementsAreArray(std::vector<uint32_t>(18, 0)));
}

TEST(RleHybridDecoderTest, BitWidth32) {
  std::vector<uint8_t> data = {0x04, 0xFF, 0xFF, 0xFF, 0xFF, 0x03};  // RLE 2 x 0xFFFFFFFF
  for (uint32_t v = 1; v <= 8; ++v) {
    const uint32_t value = v * 0x01010101u;
    for (int i = 0; i < 4; ++i) data.push_back(static_cast<uint8_t>(value >> (8 * i)));
  }
  absl::StatusOr<std::vector<uint32_t>> values = DecodeAll(data, 32, 10);
  ASSERT_TRUE(values.ok()) << values.status();
  EXPECT_THAT(*values,
              ElementsAre(0xFFFFFFFFu, 0xFFFFFFFFu, 0x01010101u, 0x02020202u, 0x03030303u,
                          0x04040404u, 0x05050505u, 0x06060606u, 0x07070707u, 0x08080808u));
}

TEST(RleHybridDecoderTest, TwoByteRleValue) {
  // Bit width 10: value 0x2AB in two little-endian bytes, 3 times.
  absl::StatusOr<std::vector<uint32_t>> values = DecodeAll({0x06, 0xAB, 0x02}, 10, 3);
  ASSERT_TRUE(values.ok()) << values.status();
  EXPECT_THAT(*values, ElementsAre(0x2AB, 0x2AB, 0x2AB));
}

TEST(RleHybridDecoderTest, TruncatedBitPackedRunYieldsOnlyCompleteValues) {
  // Bit width 3, one group declared, 2 of its 3 bytes present: 16 bits hold 5 whole values.
  EXPECT_TRUE(DecodeAll({0x03, 0x88, 0xC6}, 3, 5).ok());
  absl::StatusOr<std::vector<uint32_t>> six = DecodeAll({0x03, 0x88, 0xC6}, 3, 6);
  ASSERT_FALSE(six.ok());
  EXPECT_THAT(six.status().message(), HasSubstr("ends after 5 of 6 values"));
}

TEST(RleHybridDecoderTest, RejectsMoreValuesThanTheData) {
  absl::StatusOr<std::vector<uint32_t>> values = DecodeAll({0x0A, 0x04}, 3, 6);
  ASSERT_FALSE(values.ok());
  EXPECT_THAT(values.status().message(), HasSubstr("offset 2"));
}

TEST(RleHybridDecoderTest, RejectsTruncatedRleValue) {
  EXPECT_FALSE(DecodeAll({0x06, 0xAB}, 10, 3).ok());
}

TEST(RleHybridDecoderTest, RejectsRleValueWiderThanTheBitWidth) {
  // Bit width 2 allows 0..3; 3 is fine, 4 is not.
  EXPECT_TRUE(DecodeAll({0x02, 0x03}, 2, 1).ok());
  absl::StatusOr<std::vector<uint32_t>> values = DecodeAll({0x02, 0x04}, 2, 1);
  ASSERT_FALSE(values.ok());
  EXPECT_THAT(values.status().message(), HasSubstr("does not fit bit width 2"));
}

TEST(RleHybridDecoderTest, RejectsInvalidBitWidth) {
  EXPECT_FALSE(DecodeAll({0x02, 0x00}, 33, 1).ok());
  EXPECT_FALSE(DecodeAll({0x02, 0x00}, -1, 1).ok());
}

TEST(RleHybridDecoderTest, RejectsTruncatedRunHeader) {
  EXPECT_FALSE(DecodeAll({0x80}, 1, 1).ok());
}

TEST(RleHybridDecoderTest, ZeroLengthRunsMakeProgress) {
  // Empty RLE and bit-packed runs, then one real value.
  absl::StatusOr<std::vector<uint32_t>> values = DecodeAll({0x00, 0x01, 0x01, 0x02, 0x01}, 1, 1);
  ASSERT_TRUE(values.ok()) << values.status();
  EXPECT_THAT(*values, ElementsAre(1));
}

TEST(RleHybridDecoderTest, HugeRunCountIsBoundedByTheOutput) {
  // RLE header for 2^62 copies: the decoder stops at the requested count.
  const std::vector<uint8_t> data = {0x80, 0x80, 0x80, 0x80, 0x80, 0x80,
                                     0x80, 0x80, 0x80, 0x01, 0x01};
  absl::StatusOr<std::vector<uint32_t>> values = DecodeAll(data, 1, 4);
  ASSERT_TRUE(values.ok()) << values.status();
  EXPECT_THAT(*values, ElementsAre(1, 1, 1, 1));
}

}  // namespace
}  // namespace trajbench::argoverse2
