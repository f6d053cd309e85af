#include "server/metrics/stats/percentile_interval.h"

#include <gtest/gtest.h>

#include <vector>

namespace trajbench::metrics {
namespace {

TEST(QuantileTest, InterpolatesBetweenOrderStatistics) {
  // {1, 2, 3, 4}: h = 3 p. p = 0.5 -> h = 1.5 -> 2 + 0.5 (3 - 2) = 2.5; p = 0.25 -> h = 0.75
  // -> 1 + 0.75 (2 - 1) = 1.75; p = 0 and 1 give the extremes.
  const std::vector<double> sorted = {1.0, 2.0, 3.0, 4.0};
  EXPECT_DOUBLE_EQ(Quantile(sorted, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile(sorted, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Quantile(sorted, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile(sorted, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(Quantile({5.0}, 0.3), 5.0);
}

TEST(PercentileIntervalTest, SortsAndTakesTheCentralRange) {
  // 0..100 in reverse order; level 0.9 -> p = 0.05 and 0.95 -> h = 5 and 95 -> values 5 and 95.
  std::vector<double> values;
  for (int i = 100; i >= 0; --i) values.push_back(i);
  const auto [lower, upper] = PercentileInterval(values, 0.9);
  EXPECT_DOUBLE_EQ(lower, 5.0);
  EXPECT_DOUBLE_EQ(upper, 95.0);
}

}  // namespace
}  // namespace trajbench::metrics
