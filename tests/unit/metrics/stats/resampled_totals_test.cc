#include "server/metrics/stats/resampled_totals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace trajbench::metrics {
namespace {

TEST(ResampledColumnTotalsTest, EveryReplicateDrawsRowCountRows) {
  // Column 0 is 1 in every row, so its total is the number of draws, 5, in every replicate.
  // Column 1 is 1 in row 0 only: its total is how often row 0 was drawn, an integer in [0, 5] with
  // mean 5 x 1/5 = 1 over replicates (sd of the mean over 2,000 replicates: sqrt(0.8 / 2000) =
  // 0.02; tolerance 0.1).
  const std::vector<double> rows = {1, 1, 1, 0, 1, 0, 1, 0, 1, 0};
  const auto totals = ResampledColumnTotals(rows, 5, 2, 2000, 9, 2);
  ASSERT_TRUE(totals.ok()) << totals.status();
  ASSERT_EQ(totals->size(), 4000u);
  double row_zero_draws = 0.0;
  for (int r = 0; r < 2000; ++r) {
    EXPECT_EQ((*totals)[2 * r], 5.0);
    const double drawn = (*totals)[2 * r + 1];
    EXPECT_EQ(drawn, std::floor(drawn));
    EXPECT_GE(drawn, 0.0);
    EXPECT_LE(drawn, 5.0);
    row_zero_draws += drawn;
  }
  EXPECT_NEAR(row_zero_draws / 2000.0, 1.0, 0.1);
}

TEST(ResampledColumnTotalsTest, RejectsInconsistentShapesAndOptions) {
  const std::vector<double> rows = {1, 2, 3, 4};
  EXPECT_FALSE(ResampledColumnTotals(rows, 3, 2, 10, 0, 1).ok());  // 4 values, not 3 x 2
  EXPECT_FALSE(ResampledColumnTotals(rows, 0, 0, 10, 0, 1).ok());
  EXPECT_FALSE(ResampledColumnTotals(rows, 2, 2, 0, 0, 1).ok());
  EXPECT_FALSE(ResampledColumnTotals(rows, 2, 2, 10, 0, 0).ok());
  EXPECT_TRUE(ResampledColumnTotals(rows, 2, 2, 10, 0, 1).ok());
}

}  // namespace
}  // namespace trajbench::metrics
