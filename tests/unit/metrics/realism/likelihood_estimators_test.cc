#include "server/metrics/realism/likelihood_estimators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace trajbench::metrics {
namespace {

HistogramEstimator UnitHistogram(int bins, float smoothing) {
  HistogramEstimator histogram;
  histogram.min = 0.0f;
  histogram.max = 1.0f;
  histogram.bins = bins;
  histogram.additive_smoothing = smoothing;
  return histogram;
}

float LogProbabilityOf(const HistogramEstimator& histogram, const std::vector<float>& samples,
                       float value, bool nan_in_last_bin = true) {
  HistogramCounts counts(histogram, nan_in_last_bin);
  for (const float sample : samples) counts.Add(sample);
  return counts.LogProbabilities()[static_cast<size_t>(counts.Bin(value))];
}

// waymo.md 6.5: samples T, F, F, F scored at T: (1 + 0.001) / (4 + 2 x 0.001).
TEST(BernoulliEstimatorTest, OneTrueOfFourScoredAtTrue) {
  const std::vector<uint8_t> samples = {1, 0, 0, 0};
  EXPECT_NEAR(BernoulliLogProbability(BernoulliEstimator{}, samples, true), std::log(1.001 / 4.002),
              1e-6);
  // The complement: (3 + 0.001) / 4.002.
  EXPECT_NEAR(BernoulliLogProbability(BernoulliEstimator{}, samples, false),
              std::log(3.001 / 4.002), 1e-6);
}

// waymo.md 6.5: [0, 1], 10 bins, no smoothing, samples 0, 0, 0, 1 scored at 0.5: bin 5 is empty.
TEST(HistogramEstimatorTest, EmptyBinWithoutSmoothingIsMinusInfinity) {
  const float log_p = LogProbabilityOf(UnitHistogram(10, 0.0f), {0.0f, 0.0f, 0.0f, 1.0f}, 0.5f);
  EXPECT_TRUE(std::isinf(log_p) && log_p < 0.0f) << log_p;
  // The bin of 0 holds 3 of 4 samples.
  EXPECT_NEAR(LogProbabilityOf(UnitHistogram(10, 0.0f), {0.0f, 0.0f, 0.0f, 1.0f}, 0.0f),
              std::log(0.75), 1e-6);
}

// Two bins, a = 0.1, samples 0.1, 0.1, 0.9: p = (2 + 0.1) / (3 + 0.2) and (1 + 0.1) / 3.2.
TEST(HistogramEstimatorTest, AdditiveSmoothing) {
  const std::vector<float> samples = {0.1f, 0.1f, 0.9f};
  EXPECT_NEAR(LogProbabilityOf(UnitHistogram(2, 0.1f), samples, 0.2f), std::log(2.1 / 3.2), 1e-6);
  EXPECT_NEAR(LogProbabilityOf(UnitHistogram(2, 0.1f), samples, 0.7f), std::log(1.1 / 3.2), 1e-6);
}

TEST(HistogramEstimatorTest, EdgesAreALinspaceWithExactEnds) {
  const std::vector<float> edges = HistogramBinEdges(UnitHistogram(10, 0.1f));
  ASSERT_EQ(edges.size(), 11u);
  EXPECT_EQ(edges.front(), 0.0f);
  EXPECT_EQ(edges.back(), 1.0f);
  // 5 x float(0.1) = 0.50000000745 rounds to 0.5 in float32.
  EXPECT_EQ(edges[5], 0.5f);
  HistogramEstimator angular;
  angular.min = -0.628f;
  angular.max = 0.628f;
  angular.bins = 11;
  const std::vector<float> angular_edges = HistogramBinEdges(angular);
  ASSERT_EQ(angular_edges.size(), 12u);
  EXPECT_EQ(angular_edges.front(), -0.628f);
  EXPECT_EQ(angular_edges.back(), 0.628f);
  // Step 1.256 / 11 = 0.1141818...; edge 1 = -0.628 + 0.1141818 = -0.5138182.
  EXPECT_NEAR(angular_edges[1], -0.5138182f, 1e-6f);
}

TEST(HistogramEstimatorTest, BinsAreHalfOpenAndValuesClipped) {
  const std::vector<float> edges = HistogramBinEdges(UnitHistogram(2, 0.1f));  // 0, 0.5, 1
  EXPECT_EQ(HistogramBin(edges, 0.0f), 0);
  EXPECT_EQ(HistogramBin(edges, 0.4999f), 0);
  EXPECT_EQ(HistogramBin(edges, 0.5f), 1);  // [0.5, 1]: an inner edge opens the next bin
  EXPECT_EQ(HistogramBin(edges, 1.0f), 1);  // the last bin is closed
  EXPECT_EQ(HistogramBin(edges, -5.0f), 0);
  EXPECT_EQ(HistogramBin(edges, 7.0f), 1);
  EXPECT_EQ(HistogramBin(edges, std::numeric_limits<float>::infinity()), 1);
  EXPECT_EQ(HistogramBin(edges, -std::numeric_limits<float>::infinity()), 0);
}

// Quirk 1: a NaN sample lands in the last bin and counts in the normaliser. Samples 0.2, NaN over
// 2 bins with a = 0: each bin holds 1 of 2, so p(last) = 0.5. Dropping the NaN leaves the last bin
// empty (log 0) and the first certain (log 1 = 0).
TEST(HistogramEstimatorTest, NanSamplesInLastBinOrDropped) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(HistogramBin(HistogramBinEdges(UnitHistogram(2, 0.0f)), nan), 1);
  EXPECT_NEAR(LogProbabilityOf(UnitHistogram(2, 0.0f), {0.2f, nan}, 0.9f, true), std::log(0.5),
              1e-6);
  const float dropped = LogProbabilityOf(UnitHistogram(2, 0.0f), {0.2f, nan}, 0.9f, false);
  EXPECT_TRUE(std::isinf(dropped) && dropped < 0.0f) << dropped;
  EXPECT_NEAR(LogProbabilityOf(UnitHistogram(2, 0.0f), {0.2f, nan}, 0.1f, false), 0.0, 1e-6);
}

TEST(HistogramEstimatorTest, ValidationNamesTheFeature) {
  HistogramEstimator bad = UnitHistogram(0, 0.1f);
  const absl::Status status = ValidateHistogramEstimator(bad, "linear_speed");
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("linear_speed"), std::string_view::npos) << status;
  bad = UnitHistogram(10, 0.1f);
  bad.max = bad.min;
  EXPECT_FALSE(ValidateHistogramEstimator(bad, "x").ok());
  EXPECT_TRUE(ValidateHistogramEstimator(UnitHistogram(10, 0.1f), "x").ok());
  EXPECT_FALSE(ValidateBernoulliEstimator(BernoulliEstimator{-1.0f}, "collision").ok());
}

}  // namespace
}  // namespace trajbench::metrics
