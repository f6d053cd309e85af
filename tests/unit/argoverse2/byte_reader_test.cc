#include "datasets/argoverse2/byte_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace trajbench::argoverse2 {
namespace {

using ::testing::HasSubstr;

TEST(ZigZagDecodeTest, MapsSpecExamples) {
  EXPECT_EQ(ZigZagDecode(0), 0);
  EXPECT_EQ(ZigZagDecode(1), -1);
  EXPECT_EQ(ZigZagDecode(2), 1);
  EXPECT_EQ(ZigZagDecode(3), -2);
  EXPECT_EQ(ZigZagDecode(4294967294u), 2147483647);
  EXPECT_EQ(ZigZagDecode(4294967295u), -2147483648LL);
  EXPECT_EQ(ZigZagDecode(UINT64_MAX), INT64_MIN);
  EXPECT_EQ(ZigZagDecode(UINT64_MAX - 1), INT64_MAX);
}

TEST(ByteReaderTest, ReadsUleb128) {
  // 1, 127, 128 = 0x80 0x01, 300 = 0xAC 0x02, 624485 = 0xE5 0x8E 0x26.
  const std::vector<uint8_t> bytes = {0x01, 0x7F, 0x80, 0x01, 0xAC, 0x02, 0xE5, 0x8E, 0x26};
  ByteReader reader(bytes);
  EXPECT_EQ(*reader.ReadUleb128(), 1u);
  EXPECT_EQ(*reader.ReadUleb128(), 127u);
  EXPECT_EQ(*reader.ReadUleb128(), 128u);
  EXPECT_EQ(*reader.ReadUleb128(), 300u);
  EXPECT_EQ(*reader.ReadUleb128(), 624485u);
  EXPECT_EQ(reader.remaining(), 0u);
}

TEST(ByteReaderTest, ReadsMaximalUleb128) {
  std::vector<uint8_t> bytes(9, 0xFF);
  bytes.push_back(0x01);
  ByteReader reader(bytes);
  EXPECT_EQ(*reader.ReadUleb128(), UINT64_MAX);
}

TEST(ByteReaderTest, RejectsUleb128Overflow) {
  std::vector<uint8_t> bytes(9, 0xFF);
  bytes.push_back(0x02);
  ByteReader reader(bytes, 100);
  absl::StatusOr<uint64_t> value = reader.ReadUleb128();
  ASSERT_FALSE(value.ok());
  EXPECT_THAT(value.status().message(), HasSubstr("offset 100"));
  EXPECT_THAT(value.status().message(), HasSubstr("overflow"));
  EXPECT_EQ(reader.position(), 0u);
}

TEST(ByteReaderTest, RejectsOverlongUleb128) {
  const std::vector<uint8_t> bytes(11, 0x80);
  ByteReader reader(bytes);
  EXPECT_FALSE(reader.ReadUleb128().ok());
}

TEST(ByteReaderTest, RejectsTruncatedUleb128WithOffset) {
  const std::vector<uint8_t> bytes = {0x05, 0x80, 0x80};
  ByteReader reader(bytes, 40);
  ASSERT_TRUE(reader.ReadUleb128().ok());
  absl::StatusOr<uint64_t> value = reader.ReadUleb128();
  ASSERT_FALSE(value.ok());
  EXPECT_THAT(value.status().message(), HasSubstr("offset 41"));
  EXPECT_EQ(reader.position(), 1u);
}

TEST(ByteReaderTest, ReadsZigZagVarint) {
  // 3 -> -2, 0xAC 0x02 = 300 -> 150.
  const std::vector<uint8_t> bytes = {0x03, 0xAC, 0x02};
  ByteReader reader(bytes);
  EXPECT_EQ(*reader.ReadZigZag(), -2);
  EXPECT_EQ(*reader.ReadZigZag(), 150);
}

TEST(ByteReaderTest, ReadsLittleEndianFixedWidth) {
  const std::vector<uint8_t> bytes = {0x78, 0x56, 0x34, 0x12, 0x08, 0x07, 0x06, 0x05, 0x04, 0x03,
                                      0x02, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF8, 0x3F};
  ByteReader reader(bytes);
  EXPECT_EQ(*reader.ReadFixed32(), 0x12345678u);
  EXPECT_EQ(*reader.ReadFixed64(), 0x0102030405060708u);
  EXPECT_EQ(*reader.ReadDouble(), 1.5);  // 0x3FF8000000000000
  EXPECT_EQ(reader.remaining(), 0u);
}

TEST(ByteReaderTest, RejectsShortFixedWidthWithoutAdvancing) {
  const std::vector<uint8_t> bytes = {0x01, 0x02, 0x03};
  ByteReader reader(bytes, 7);
  absl::StatusOr<uint32_t> value = reader.ReadFixed32();
  ASSERT_FALSE(value.ok());
  EXPECT_EQ(value.status().code(), absl::StatusCode::kOutOfRange);
  EXPECT_THAT(value.status().message(), HasSubstr("offset 7"));
  EXPECT_EQ(reader.position(), 0u);
  EXPECT_FALSE(reader.ReadFixed64().ok());
  EXPECT_FALSE(reader.ReadDouble().ok());
}

TEST(ByteReaderTest, ReadsSlicesAndSkips) {
  const std::vector<uint8_t> bytes = {1, 2, 3, 4, 5};
  ByteReader reader(bytes);
  absl::StatusOr<std::span<const uint8_t>> slice = reader.ReadBytes(2);
  ASSERT_TRUE(slice.ok());
  EXPECT_EQ(slice->size(), 2u);
  EXPECT_EQ((*slice)[1], 2);
  ASSERT_TRUE(reader.Skip(2).ok());
  EXPECT_EQ(*reader.ReadByte(), 5);
  EXPECT_FALSE(reader.ReadByte().ok());
  EXPECT_FALSE(reader.ReadBytes(1).ok());
  EXPECT_FALSE(reader.Skip(1).ok());
  EXPECT_TRUE(reader.ReadBytes(0).ok());
}

TEST(ByteReaderTest, RejectsHugeSliceWithoutOverflow) {
  const std::vector<uint8_t> bytes = {1, 2};
  ByteReader reader(bytes);
  ASSERT_TRUE(reader.Skip(1).ok());
  EXPECT_FALSE(reader.ReadBytes(SIZE_MAX).ok());
  EXPECT_FALSE(reader.Skip(SIZE_MAX).ok());
}

TEST(ByteReaderTest, EmptySpanFailsEveryRead) {
  ByteReader reader(std::span<const uint8_t>{});
  EXPECT_FALSE(reader.ReadByte().ok());
  EXPECT_FALSE(reader.ReadUleb128().ok());
  EXPECT_FALSE(reader.ReadZigZag().ok());
}

}  // namespace
}  // namespace trajbench::argoverse2
