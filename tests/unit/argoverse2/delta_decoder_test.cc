#include "datasets/argoverse2/delta_decoder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace trajbench::argoverse2 {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr int64_t kMax = std::numeric_limits<int64_t>::max();
constexpr int64_t kMin = std::numeric_limits<int64_t>::min();

// Parquet encodings spec, DELTA_BINARY_PACKED example 1: 1 2 3 4 5. Header: block size 128
// (0x80 0x01), 4 miniblocks, 5 values, first value zigzag(1) = 2; the one block: min delta
// zigzag(1) = 2, four bit widths 0 and no miniblock bytes.
TEST(DeltaBinaryPackedTest, DecodesSpecExampleOne) {
  const std::vector<uint8_t> data = {0x80, 0x01, 0x04, 0x05, 0x02, 0x02, 0, 0, 0, 0};
  std::vector<int64_t> out;
  absl::StatusOr<size_t> used = DecodeDeltaBinaryPacked(data, 0, 5, out);
  ASSERT_TRUE(used.ok()) << used.status();
  EXPECT_EQ(*used, data.size());
  EXPECT_THAT(out, ElementsAre(1, 2, 3, 4, 5));
}

// Example 2: 7 5 3 1 2 3 4 5. Deltas -2 -2 -2 1 1 1 1, min delta -2 (zigzag 3), relative deltas
// 0 0 0 3 3 3 3 in bit width 2: bytes 0xC0 (0,0,0,3), 0x3F (3,3,3,0), then 6 padding bytes of
// the 32-value miniblock.
TEST(DeltaBinaryPackedTest, DecodesSpecExampleTwo) {
  const std::vector<uint8_t> data = {0x80, 0x01, 0x04, 0x08, 0x0E, 0x03, 2, 0, 0,
                                     0,    0xC0, 0x3F, 0,    0,    0,    0, 0, 0};
  std::vector<int64_t> out = {99};
  absl::StatusOr<size_t> used = DecodeDeltaBinaryPacked(data, 0, 8, out);
  ASSERT_TRUE(used.ok()) << used.status();
  EXPECT_EQ(*used, data.size());
  EXPECT_THAT(out, ElementsAre(99, 7, 5, 3, 1, 2, 3, 4, 5));
}

TEST(DeltaBinaryPackedTest, WrapsModulo64Bits) {
  // kMax then kMin: the delta kMin - kMax wraps to 1 (zigzag 2). zigzag(kMax) = 2^64 - 2.
  const std::vector<uint8_t> data = {0x80, 0x01, 0x04, 0x02, 0xFE, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,
                                     0xFF, 0xFF, 0xFF, 0x01, 0x02, 0,    0,    0,    0};
  std::vector<int64_t> out;
  ASSERT_TRUE(DecodeDeltaBinaryPacked(data, 0, 2, out).ok());
  EXPECT_THAT(out, ElementsAre(kMax, kMin));
}

// Bit width 63 puts the second value at bit 63, spread over nine bytes. Values 0, kMax, -2: the
// deltas kMax and kMax (wrapping) with min delta 0 are two runs of 63 one bits: 15 bytes 0xFF,
// then 0x3F, then zeros up to the miniblock's 32 * 63 / 8 = 252 bytes.
TEST(DeltaBinaryPackedTest, DecodesValuesStraddlingNineBytes) {
  std::vector<uint8_t> data = {0x80, 0x01, 0x04, 0x03, 0x00, 0x00, 63, 0, 0, 0};
  std::vector<uint8_t> miniblock(252, 0);
  for (int i = 0; i < 15; ++i) miniblock[i] = 0xFF;
  miniblock[15] = 0x3F;
  data.insert(data.end(), miniblock.begin(), miniblock.end());
  std::vector<int64_t> out;
  absl::StatusOr<size_t> used = DecodeDeltaBinaryPacked(data, 0, 3, out);
  ASSERT_TRUE(used.ok()) << used.status();
  EXPECT_EQ(*used, data.size());
  EXPECT_THAT(out, ElementsAre(0, kMax, -2));
}

TEST(DeltaBinaryPackedTest, RejectsACountOtherThanThePages) {
  const std::vector<uint8_t> data = {0x80, 0x01, 0x04, 0x05, 0x02, 0x02, 0, 0, 0, 0};
  std::vector<int64_t> out;
  absl::StatusOr<size_t> used = DecodeDeltaBinaryPacked(data, 100, 4, out);
  ASSERT_FALSE(used.ok());
  EXPECT_THAT(std::string(used.status().message()), HasSubstr("holds 5 values"));
  EXPECT_TRUE(out.empty());
}

TEST(DeltaBinaryPackedTest, RejectsABlockSizeThatIsNotAMultipleOf128) {
  const std::vector<uint8_t> data = {0x40, 0x04, 0x01, 0x02};
  std::vector<int64_t> out;
  absl::StatusOr<size_t> used = DecodeDeltaBinaryPacked(data, 0, 1, out);
  ASSERT_FALSE(used.ok());
  EXPECT_THAT(std::string(used.status().message()), HasSubstr("block size 64"));
}

TEST(DeltaBinaryPackedTest, RejectsATruncatedMiniblockWithoutAppending) {
  // Example 2 cut inside its miniblock.
  const std::vector<uint8_t> data = {0x80, 0x01, 0x04, 0x08, 0x0E, 0x03, 2, 0, 0, 0, 0xC0, 0x3F};
  std::vector<int64_t> out;
  EXPECT_FALSE(DecodeDeltaBinaryPacked(data, 0, 8, out).ok());
  EXPECT_TRUE(out.empty());
}

TEST(DeltaBinaryPackedTest, RejectsBitWidthAbove64) {
  const std::vector<uint8_t> data = {0x80, 0x01, 0x04, 0x02, 0x00, 0x00, 65, 0, 0, 0};
  std::vector<int64_t> out;
  absl::StatusOr<size_t> used = DecodeDeltaBinaryPacked(data, 0, 2, out);
  ASSERT_FALSE(used.ok());
  EXPECT_THAT(std::string(used.status().message()), HasSubstr("bit width 65"));
}

// Spec DELTA_LENGTH_BYTE_ARRAY example: Hello World Foobar ABCDEF. Lengths 5 5 6 6: first
// zigzag(5) = 10, deltas 0 1 0, min 0, relative 0 1 0 in bit width 1 (byte 0x02, 3 padding).
TEST(DeltaLengthByteArrayTest, DecodesSpecExample) {
  std::vector<uint8_t> data = {0x80, 0x01, 0x04, 0x04, 0x0A, 0x00, 1, 0, 0, 0, 0x02, 0, 0, 0};
  const std::string bytes = "HelloWorldFoobarABCDEF";
  data.insert(data.end(), bytes.begin(), bytes.end());
  std::vector<std::string> out;
  absl::StatusOr<size_t> used = DecodeDeltaLengthByteArray(data, 0, 4, out);
  ASSERT_TRUE(used.ok()) << used.status();
  EXPECT_EQ(*used, data.size());
  EXPECT_THAT(out, ElementsAre("Hello", "World", "Foobar", "ABCDEF"));
}

TEST(DeltaLengthByteArrayTest, RejectsLengthsPastTheData) {
  std::vector<uint8_t> data = {0x80, 0x01, 0x04, 0x04, 0x0A, 0x00, 1, 0, 0, 0, 0x02, 0, 0, 0};
  const std::string bytes = "HelloWorldFoobarABCDE";
  data.insert(data.end(), bytes.begin(), bytes.end());
  std::vector<std::string> out;
  absl::StatusOr<size_t> used = DecodeDeltaLengthByteArray(data, 0, 4, out);
  ASSERT_FALSE(used.ok());
  EXPECT_THAT(std::string(used.status().message()), HasSubstr("value 3 has length 6"));
  EXPECT_TRUE(out.empty());
}

// Spec DELTA_BYTE_ARRAY example: axis axle babble babyhood = prefixes 0 2 0 3 and suffixes
// axis le babble yhood. Prefixes: deltas 2 -2 3, min -2 (zigzag 3), relative 4 0 5 in bit width
// 3 = bytes 0x44 0x01. Suffix lengths 4 2 6 5: first zigzag(4) = 8, deltas -2 4 -1, min -2,
// relative 0 6 1 in bit width 3 = byte 0x70.
std::vector<uint8_t> AxisExample() {
  std::vector<uint8_t> data = {0x80, 0x01, 0x04, 0x04, 0x00, 0x03, 3, 0, 0, 0, 0x44, 0x01};
  data.resize(data.size() + 10, 0);
  const std::vector<uint8_t> suffix_lengths = {0x80, 0x01, 0x04, 0x04, 0x08, 0x03,
                                               3,    0,    0,    0,    0x70};
  data.insert(data.end(), suffix_lengths.begin(), suffix_lengths.end());
  data.resize(data.size() + 11, 0);
  const std::string suffixes = "axislebabbleyhood";
  data.insert(data.end(), suffixes.begin(), suffixes.end());
  return data;
}

TEST(DeltaByteArrayTest, DecodesSpecExample) {
  const std::vector<uint8_t> data = AxisExample();
  std::vector<std::string> out = {"kept"};
  absl::StatusOr<size_t> used = DecodeDeltaByteArray(data, 0, 4, out);
  ASSERT_TRUE(used.ok()) << used.status();
  EXPECT_EQ(*used, data.size());
  EXPECT_THAT(out, ElementsAre("kept", "axis", "axle", "babble", "babyhood"));
}

TEST(DeltaByteArrayTest, RejectsAPrefixLongerThanThePreviousValue) {
  std::vector<uint8_t> data = AxisExample();
  // First prefix length 1 (zigzag 2) although there is no previous value.
  data[4] = 0x02;
  std::vector<std::string> out;
  absl::StatusOr<size_t> used = DecodeDeltaByteArray(data, 0, 4, out);
  ASSERT_FALSE(used.ok());
  EXPECT_THAT(std::string(used.status().message()), HasSubstr("prefix length 1"));
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace trajbench::argoverse2
