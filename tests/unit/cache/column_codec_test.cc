#include "datasets/cache/column_codec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace trajbench::cache {
namespace {

using ::testing::HasSubstr;

std::string Encode(const std::vector<double>& values, ColumnPrecision precision) {
  std::string bytes;
  WireWriter out(&bytes);
  EncodeColumn(values, precision, out);
  return bytes;
}

std::vector<double> RoundTrip(const std::vector<double>& values, ColumnPrecision precision) {
  const std::string bytes = Encode(values, precision);
  WireReader in(bytes, "column");
  absl::StatusOr<std::vector<double>> decoded = DecodeColumn(values.size(), in, "values");
  EXPECT_TRUE(decoded.ok()) << decoded.status();
  EXPECT_TRUE(in.ExpectEnd().ok());
  return decoded.ok() ? *decoded : std::vector<double>{};
}

void ExpectBitIdentical(const std::vector<double>& expected, const std::vector<double>& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(std::bit_cast<uint64_t>(expected[i]), std::bit_cast<uint64_t>(actual[i]))
        << "value " << i << ": " << expected[i] << " vs " << actual[i];
  }
}

TEST(ColumnCodecTest, EmptyColumnIsThreeHeaderBytes) {
  EXPECT_EQ(Encode({}, ColumnPrecision::kExact).size(), 3u);
  EXPECT_TRUE(RoundTrip({}, ColumnPrecision::kExact).empty());
}

TEST(ColumnCodecTest, CentimetreValuesAreStoredAsDecimalIntegers) {
  // A2 map points: two decimals. Kind 0 (decimal) with 2 decimals; the integers -43310, -43208,
  // -43125 have a constant-ish step, so each delta fits one or two varint bytes.
  const std::vector<double> values = {-433.1, -432.08, -431.25, -431.18, -431.17};
  const std::string bytes = Encode(values, ColumnPrecision::kExact);
  ASSERT_GE(bytes.size(), 3u);
  EXPECT_EQ(bytes[0], 0);
  EXPECT_EQ(bytes[1], 2);
  EXPECT_LT(bytes.size(), 3 + 5 * 3u);
  ExpectBitIdentical(values, RoundTrip(values, ColumnPrecision::kExact));
}

TEST(ColumnCodecTest, IntegersUseZeroDecimals) {
  const std::vector<double> values = {0.0, 1.0, -2.0, 1e15};
  const std::string bytes = Encode(values, ColumnPrecision::kExact);
  EXPECT_EQ(bytes[0], 0);
  EXPECT_EQ(bytes[1], 0);
  ExpectBitIdentical(values, RoundTrip(values, ColumnPrecision::kExact));
}

TEST(ColumnCodecTest, Float32ValuesAreStoredInFourBytesOrLess) {
  std::vector<double> values;
  for (int i = 0; i < 100; ++i) {
    values.push_back(static_cast<double>(static_cast<float>(-7792.00341796875 + 0.37 * i)));
  }
  const std::string bytes = Encode(values, ColumnPrecision::kExact);
  EXPECT_EQ(bytes[0], 1);  // float32
  EXPECT_LE(bytes.size(), 3 + 4 * values.size());
  ExpectBitIdentical(values, RoundTrip(values, ColumnPrecision::kExact));
}

TEST(ColumnCodecTest, SpecialDoublesRoundTripBitForBit) {
  const std::vector<double> values = {-0.0,
                                      0.0,
                                      std::numeric_limits<double>::denorm_min(),
                                      -std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::lowest(),
                                      std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity(),
                                      std::bit_cast<double>(uint64_t{0x7ff8000000000123}),
                                      1.0 / 3.0,
                                      -M_PI};
  ExpectBitIdentical(values, RoundTrip(values, ColumnPrecision::kExact));
  ExpectBitIdentical(values, RoundTrip(values, ColumnPrecision::kMillimetre));
}

TEST(ColumnCodecTest, FullPrecisionDoublesRoundTripExactly) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coordinate(-8000.0, 8000.0);
  std::vector<double> values;
  for (int i = 0; i < 1000; ++i) values.push_back(coordinate(rng));
  ExpectBitIdentical(values, RoundTrip(values, ColumnPrecision::kExact));
}

TEST(ColumnCodecTest, MillimetreColumnsAreWithinHalfAMillimetre) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(-8000.0, 8000.0);
  std::vector<double> values;
  for (int i = 0; i < 1000; ++i) values.push_back(coordinate(rng));
  const std::vector<double> decoded = RoundTrip(values, ColumnPrecision::kMillimetre);
  ASSERT_EQ(decoded.size(), values.size());
  double max_error = 0.0;
  for (size_t i = 0; i < values.size(); ++i) {
    max_error = std::max(max_error, std::fabs(decoded[i] - values[i]));
    // On the 1 mm grid: decoded * 1000 is an integer (up to the division's rounding).
    EXPECT_NEAR(decoded[i] * 1000.0, std::round(decoded[i] * 1000.0), 1e-6);
  }
  EXPECT_LE(max_error, 0.5e-3 + 1e-12);
  EXPECT_GT(max_error, 0.0);  // random doubles are not on the grid, so rounding did happen
}

TEST(ColumnCodecTest, MillimetreColumnsKeepDecimalValuesExact) {
  const std::vector<double> values = {-433.1, 1355.72, 100.001, -0.002, 7.0};
  ExpectBitIdentical(values, RoundTrip(values, ColumnPrecision::kMillimetre));
}

TEST(ColumnCodecTest, SmoothSequencesUseSecondDifferences) {
  // A straight line sampled every 0.123 m, on the 1 mm grid the integers -7000000 + 123 i: first
  // differences of 123 take two varint bytes (zigzag 246), second differences of 0 take one, so
  // order 2 wins and the column is about one byte per value.
  std::vector<double> values;
  for (int i = 0; i < 200; ++i) values.push_back(-7000.0 + 0.123 * i);
  const std::string bytes = Encode(values, ColumnPrecision::kMillimetre);
  EXPECT_EQ(bytes[0], 0);
  EXPECT_EQ(bytes[1], 3);
  EXPECT_EQ(bytes[2], 2);
  EXPECT_LE(bytes.size(), 3 + 200 + 8u);
  const std::vector<double> decoded = RoundTrip(values, ColumnPrecision::kMillimetre);
  ASSERT_EQ(decoded.size(), values.size());
  for (size_t i = 0; i < values.size(); ++i) EXPECT_NEAR(decoded[i], values[i], 0.5e-3);
}

TEST(ColumnCodecTest, RejectsUnknownKindDecimalsAndOrder) {
  for (const std::string& header : {std::string("\x03\x00\x00", 3), std::string("\x00\x07\x00", 3),
                                    std::string("\x00\x00\x03", 3)}) {
    const std::string bytes = header + std::string("\x00", 1);
    WireReader in(bytes, "cache 'c' scene 2 input");
    const absl::StatusOr<std::vector<double>> decoded = DecodeColumn(1, in, "position x");
    ASSERT_FALSE(decoded.ok());
    EXPECT_EQ(decoded.status().code(), absl::StatusCode::kDataLoss);
    EXPECT_THAT(decoded.status().message(), HasSubstr("cache 'c' scene 2 input"));
    EXPECT_THAT(decoded.status().message(), HasSubstr("position x"));
  }
}

TEST(ColumnCodecTest, RejectsCountsLargerThanTheBytesLeft) {
  const std::string bytes = Encode({1.0, 2.0}, ColumnPrecision::kExact);
  WireReader in(bytes, "c");
  const absl::StatusOr<std::vector<double>> decoded = DecodeColumn(size_t{1} << 60, in, "x");
  ASSERT_FALSE(decoded.ok());
  EXPECT_THAT(decoded.status().message(), HasSubstr("cannot fit"));
}

TEST(ColumnCodecTest, TruncatedColumnsFail) {
  const std::string bytes = Encode({1.25, -3.5, 1e-300, 7.0}, ColumnPrecision::kExact);
  for (size_t size = 0; size < bytes.size(); ++size) {
    WireReader in(std::string_view(bytes).substr(0, size), "c");
    EXPECT_FALSE(DecodeColumn(4, in, "x").ok()) << "size " << size;
  }
}

}  // namespace
}  // namespace trajbench::cache
