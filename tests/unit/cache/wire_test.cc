#include "datasets/cache/wire.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace trajbench::cache {
namespace {

using ::testing::HasSubstr;

TEST(WireTest, VarintBytesMatchTheLeb128Definition) {
  std::string bytes;
  WireWriter out(&bytes);
  out.PutVarint(0);
  out.PutVarint(127);
  out.PutVarint(300);  // 0b1_0010_1100: low 7 bits 0x2c with the continuation bit, then 0x02
  EXPECT_EQ(bytes, std::string("\x00\x7f\xac\x02", 4));
}

TEST(WireTest, ZigzagMapsSmallMagnitudesToSmallCodes) {
  std::string bytes;
  WireWriter out(&bytes);
  out.PutSignedVarint(0);    // 0
  out.PutSignedVarint(-1);   // 1
  out.PutSignedVarint(1);    // 2
  out.PutSignedVarint(-64);  // 127
  EXPECT_EQ(bytes, std::string("\x00\x01\x02\x7f", 4));
}

TEST(WireTest, FixedWidthValuesAreLittleEndian) {
  std::string bytes;
  WireWriter out(&bytes);
  out.PutFixed32(0x01020304u);
  out.PutFixed64(0x1122334455667788ull);
  EXPECT_EQ(bytes, std::string("\x04\x03\x02\x01\x88\x77\x66\x55\x44\x33\x22\x11", 12));
}

TEST(WireTest, RoundTripsExtremeValues) {
  std::string bytes;
  WireWriter out(&bytes);
  const uint64_t max_u = std::numeric_limits<uint64_t>::max();
  const int64_t min_s = std::numeric_limits<int64_t>::min();
  const int64_t max_s = std::numeric_limits<int64_t>::max();
  out.PutVarint(max_u);
  out.PutSignedVarint(min_s);
  out.PutSignedVarint(max_s);
  out.PutDouble(-0.0);
  out.PutString("scene/1");
  WireReader in(bytes, "test");
  EXPECT_EQ(*in.ReadVarint("a"), max_u);
  EXPECT_EQ(*in.ReadSignedVarint("b"), min_s);
  EXPECT_EQ(*in.ReadSignedVarint("c"), max_s);
  const double zero = *in.ReadDouble("d");
  EXPECT_EQ(zero, 0.0);
  EXPECT_TRUE(std::signbit(zero));
  EXPECT_EQ(*in.ReadString(100, "e"), "scene/1");
  EXPECT_TRUE(in.ExpectEnd().ok());
}

TEST(WireTest, TruncatedReadsFailWithWhereOffsetAndField) {
  const std::string bytes("\x80\x80", 2);  // a varint whose continuation never ends
  WireReader in(bytes, "cache 'x' scene 3");
  const absl::StatusOr<uint64_t> value = in.ReadVarint("agent count");
  ASSERT_FALSE(value.ok());
  EXPECT_EQ(value.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(value.status().message(), HasSubstr("cache 'x' scene 3"));
  EXPECT_THAT(value.status().message(), HasSubstr("agent count"));
  EXPECT_THAT(value.status().message(), HasSubstr("truncated"));

  WireReader fixed(std::string_view("\x01\x02\x03", 3), "w");
  EXPECT_FALSE(fixed.ReadFixed32("f").ok());
  EXPECT_FALSE(fixed.ReadFixed64("f").ok());
  EXPECT_FALSE(fixed.ReadBytes(4, "f").ok());
  EXPECT_TRUE(fixed.ReadBytes(3, "f").ok());
  EXPECT_FALSE(fixed.ReadU8("f").ok());
}

TEST(WireTest, RejectsOverlongAndOverflowingVarints) {
  const std::string overlong_bytes = std::string(10, '\x80') + std::string("\x01", 1);
  WireReader overlong(overlong_bytes, "w");
  EXPECT_FALSE(overlong.ReadVarint("v").ok());
  // Ten bytes whose last carries more than the one bit left of 64.
  const std::string overflow_bytes = std::string(9, '\xff') + std::string("\x02", 1);
  WireReader overflow(overflow_bytes, "w");
  const absl::StatusOr<uint64_t> value = overflow.ReadVarint("v");
  ASSERT_FALSE(value.ok());
  EXPECT_THAT(value.status().message(), HasSubstr("overflows"));
}

TEST(WireTest, ReadVarintsDecodesRunsAndRejectsWhatReadVarintRejects) {
  // 0, 127 and 300 as in VarintBytesMatchTheLeb128Definition, then 2^63 (nine 0x80 bytes and a
  // final 0x01: the largest tenth byte allowed).
  const std::string bytes =
      std::string("\x00\x7f\xac\x02", 4) + std::string(9, '\x80') + std::string("\x01", 1);
  WireReader in(bytes, "w");
  std::vector<uint64_t> values(4);
  ASSERT_TRUE(in.ReadVarints(values, "v").ok());
  EXPECT_EQ(values, (std::vector<uint64_t>{0, 127, 300, uint64_t{1} << 63}));
  EXPECT_TRUE(in.ExpectEnd().ok());

  const std::string truncated_bytes("\x05\xac", 2);  // 5, then a varint cut after one byte
  WireReader truncated(truncated_bytes, "w");
  std::vector<uint64_t> two(2);
  const absl::Status cut = truncated.ReadVarints(two, "col");
  EXPECT_THAT(cut.message(), HasSubstr("col: truncated varint"));

  const std::string overlong_bytes = std::string(10, '\x80') + std::string("\x01", 1);
  WireReader overlong(overlong_bytes, "w");
  WireReader overlong_single(overlong_bytes, "w");
  std::vector<uint64_t> one(1);
  // The tenth byte carries a continuation bit, so it exceeds the one bit left: the same error.
  const absl::Status run = overlong.ReadVarints(one, "v");
  EXPECT_EQ(run.message(), overlong_single.ReadVarint("v").status().message());
  EXPECT_THAT(run.message(), HasSubstr("overflows"));
  const std::string overflow_bytes = std::string(9, '\xff') + std::string("\x02", 1);
  WireReader overflow(overflow_bytes, "w");
  EXPECT_THAT(overflow.ReadVarints(one, "v").message(), HasSubstr("overflows"));
}

TEST(WireTest, CountsAndRangesAreCheckedBeforeUse) {
  std::string bytes;
  WireWriter out(&bytes);
  out.PutVarint(1'000'000);
  out.PutSignedVarint(-5);
  out.PutString("abcdef");
  WireReader in(bytes, "w");
  const absl::StatusOr<size_t> count = in.ReadCount(1000, "scene count");
  ASSERT_FALSE(count.ok());
  EXPECT_THAT(count.status().message(), HasSubstr("1000000 exceeds the limit 1000"));
  EXPECT_EQ(*in.ReadCount(1'000'000, "scene count"), 1'000'000u);
  EXPECT_FALSE(in.ReadSignedInRange(0, 10, "index").ok());
  EXPECT_EQ(*in.ReadSignedInRange(-5, 10, "index"), -5);
  EXPECT_FALSE(in.ReadString(5, "id").ok());
  EXPECT_EQ(*in.ReadString(6, "id"), "abcdef");
  EXPECT_TRUE(in.ExpectEnd().ok());
}

TEST(WireTest, ExpectEndReportsTrailingBytes) {
  WireReader in(std::string_view("ab", 2), "w");
  const absl::Status status = in.ExpectEnd();
  EXPECT_EQ(status.code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(status.message(), HasSubstr("2 unexpected trailing bytes"));
}

}  // namespace
}  // namespace trajbench::cache
