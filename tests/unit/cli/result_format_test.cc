#include "clients/cli/result_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace trajbench::cli {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(FormatValueTest, FourDecimalsAndDashForNonFinite) {
  EXPECT_EQ(FormatValue(1.23456), "1.2346");  // the fifth decimal 6 rounds the fourth up
  EXPECT_EQ(FormatValue(0.0), "0.0000");
  EXPECT_EQ(FormatValue(kNan), "-");
  EXPECT_EQ(FormatValue(std::numeric_limits<double>::infinity()), "-");
}

TEST(FormatDeltaTest, AlwaysSigned) {
  EXPECT_EQ(FormatDelta(0.5), "+0.5000");
  EXPECT_EQ(FormatDelta(-0.25), "-0.2500");
  EXPECT_EQ(FormatDelta(kNan), "-");
}

TEST(FormatPercentTest, OneDecimalSignedWithPercentSign) {
  EXPECT_EQ(FormatPercent(12.5), "+12.5%");
  EXPECT_EQ(FormatPercent(-3.0), "-3.0%");
  EXPECT_EQ(FormatPercent(kNan), "-");
}

TEST(FormatIntervalTest, OnlyWhenTheValueHasOne) {
  v1::MetricValue value;
  value.set_value(1.0);
  value.set_ci_low(0.9);
  value.set_ci_high(1.1);
  EXPECT_EQ(FormatInterval(value), "");
  value.set_has_interval(true);
  EXPECT_EQ(FormatInterval(value), "[0.9000, 1.1000]");
}

TEST(FormatUnixMillisTest, UtcAndDashForZero) {
  EXPECT_EQ(FormatUnixMillis(0), "-");
  // 86,400,000 ms is one day after the epoch; 3,723,000 ms more is 01:02:03.
  EXPECT_EQ(FormatUnixMillis(86400000 + 3723000), "1970-01-02T01:02:03Z");
}

TEST(TextTableTest, PadsToTheWidestCellAndAlignsNumbersRight) {
  TextTable table({"a", "bb"});
  table.AlignRight(1);
  table.AddRow({"xyz", "1"});
  table.AddRow({"q"});  // padded with an empty cell
  // Column widths 3 ("xyz") and 2 ("bb"), separated by two spaces; the last left-aligned cell
  // has no trailing padding, the right-aligned one is padded on its left.
  EXPECT_EQ(table.Render(),
            "a    bb\n"
            "---  --\n"
            "xyz   1\n"
            "q      \n");
}

TEST(MarkdownTableTest, SeparatorRowAndEscapedPipes) {
  EXPECT_EQ(MarkdownTable({"a", "b"}, {{"x|y", "2"}}),
            "| a | b |\n"
            "| --- | --- |\n"
            "| x\\|y | 2 |\n");
}

}  // namespace
}  // namespace trajbench::cli
