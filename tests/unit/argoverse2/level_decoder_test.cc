#include "datasets/argoverse2/level_decoder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace trajbench::argoverse2 {
namespace {

using ::testing::Each;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(DecodeLevelsV1Test, MaximumZeroUsesNoBytes) {
  const std::vector<uint8_t> data = {0xAB};
  std::vector<uint32_t> out(4, 7);
  absl::StatusOr<size_t> used = DecodeLevelsV1(data, 0, Encoding::kBitPacked, 0, out);
  ASSERT_TRUE(used.ok()) << used.status();
  EXPECT_EQ(*used, 0u);
  EXPECT_THAT(out, Each(0u));
}

TEST(DecodeLevelsV1Test, ReadsTheLengthPrefixAndTheRuns) {
  // Length 2, then an RLE run of five 1s (header 5 << 1), then bytes of the values section.
  const std::vector<uint8_t> data = {0x02, 0x00, 0x00, 0x00, 0x0A, 0x01, 0xEE, 0xEE};
  std::vector<uint32_t> out(5);
  absl::StatusOr<size_t> used = DecodeLevelsV1(data, 0, Encoding::kRle, 1, out);
  ASSERT_TRUE(used.ok()) << used.status();
  EXPECT_EQ(*used, 6u);
  EXPECT_THAT(out, ElementsAre(1, 1, 1, 1, 1));
}

TEST(DecodeLevelsV1Test, RejectsALevelAboveTheMaximum) {
  // Maximum 2 (bit width 2), RLE run of 3s.
  const std::vector<uint8_t> data = {0x02, 0x00, 0x00, 0x00, 0x04, 0x03};
  std::vector<uint32_t> out(2);
  absl::StatusOr<size_t> used = DecodeLevelsV1(data, 50, Encoding::kRle, 2, out);
  ASSERT_FALSE(used.ok());
  EXPECT_THAT(std::string(used.status().message()), HasSubstr("exceeds the maximum 2"));
}

TEST(DecodeLevelsV1Test, RejectsALengthPastTheData) {
  const std::vector<uint8_t> data = {0x09, 0x00, 0x00, 0x00, 0x0A, 0x01};
  std::vector<uint32_t> out(5);
  absl::StatusOr<size_t> used = DecodeLevelsV1(data, 0, Encoding::kRle, 1, out);
  ASSERT_FALSE(used.ok());
  EXPECT_THAT(std::string(used.status().message()), HasSubstr("levels of 9 bytes"));
}

TEST(DecodeLevelsV1Test, RejectsTooFewLevels) {
  const std::vector<uint8_t> data = {0x02, 0x00, 0x00, 0x00, 0x0A, 0x01};
  std::vector<uint32_t> out(6);
  EXPECT_FALSE(DecodeLevelsV1(data, 0, Encoding::kRle, 1, out).ok());
}

TEST(DecodeLevelsV1Test, RefusesBitPackedLevels) {
  const std::vector<uint8_t> data = {0x01};
  std::vector<uint32_t> out(1);
  absl::StatusOr<size_t> used = DecodeLevelsV1(data, 0, Encoding::kBitPacked, 1, out);
  ASSERT_FALSE(used.ok());
  EXPECT_EQ(used.status().code(), absl::StatusCode::kUnimplemented);
  EXPECT_THAT(std::string(used.status().message()), HasSubstr("unsupported level encoding"));
}

TEST(DecodeLevelsV2Test, DecodesWithoutAPrefix) {
  // One bit-packed group of width 1: 1 0 1 1 0 0 0 1 = bits 0, 2, 3, 7 = 0x8D.
  const std::vector<uint8_t> data = {0x03, 0x8D};
  std::vector<uint32_t> out(8);
  ASSERT_TRUE(DecodeLevelsV2(data, 0, 1, out).ok());
  EXPECT_THAT(out, ElementsAre(1, 0, 1, 1, 0, 0, 0, 1));
}

TEST(DecodeLevelsV2Test, RejectsBytesForAColumnWithoutLevels) {
  const std::vector<uint8_t> data = {0x03};
  std::vector<uint32_t> out(1);
  EXPECT_FALSE(DecodeLevelsV2(data, 0, 0, out).ok());
}

}  // namespace
}  // namespace trajbench::argoverse2
