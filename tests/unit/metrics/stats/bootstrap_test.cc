#include "server/metrics/stats/bootstrap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"

namespace trajbench::metrics {
namespace {

MetricAccumulator SceneValues(const std::vector<double>& values) {
  MetricAccumulator accumulator;
  for (size_t i = 0; i < values.size(); ++i) {
    SceneMetrics scene;
    scene.scene_id = absl::StrCat("scene_", i);
    scene.Set("minADE6", values[i]);
    EXPECT_TRUE(accumulator.Add(scene).ok());
  }
  return accumulator;
}

std::vector<double> SpreadValues(int n) {
  std::vector<double> values;
  for (int i = 0; i < n; ++i) values.push_back(0.5 + 0.37 * (i % 11) + 0.01 * (i % 3));
  return values;
}

TEST(BootstrapTest, ConstantDataGivesAPointInterval) {
  // Every replicate averages copies of 3.0: (3 k) / k = 3 exactly.
  const auto intervals = BootstrapIntervals(SceneValues(std::vector<double>(50, 3.0)), {});
  ASSERT_TRUE(intervals.ok()) << intervals.status();
  const BootstrapInterval& interval = intervals->at("minADE6");
  EXPECT_EQ(interval.estimate, 3.0);
  EXPECT_EQ(interval.lower, 3.0);
  EXPECT_EQ(interval.upper, 3.0);
  EXPECT_EQ(interval.replicates_used, 1000);
}

TEST(BootstrapTest, IntervalContainsTheMean) {
  const MetricAccumulator accumulator = SceneValues(SpreadValues(200));
  const auto intervals = BootstrapIntervals(accumulator, {});
  ASSERT_TRUE(intervals.ok()) << intervals.status();
  const BootstrapInterval& interval = intervals->at("minADE6");
  double mean = 0.0;
  for (double v : SpreadValues(200)) mean += v / 200.0;
  EXPECT_NEAR(interval.estimate, mean, 1e-12);
  EXPECT_LT(interval.lower, mean);
  EXPECT_GT(interval.upper, mean);
}

TEST(BootstrapTest, DeterministicForASeedAndIndependentOfThreads) {
  const MetricAccumulator accumulator = SceneValues(SpreadValues(300));
  BootstrapOptions options;
  options.replicates = 200;
  options.seed = 11;
  const auto first = BootstrapIntervals(accumulator, options);
  const auto again = BootstrapIntervals(accumulator, options);
  options.threads = 3;
  const auto threaded = BootstrapIntervals(accumulator, options);
  options.threads = 1;
  options.seed = 12;
  const auto other_seed = BootstrapIntervals(accumulator, options);
  ASSERT_TRUE(first.ok() && again.ok() && threaded.ok() && other_seed.ok());
  const BootstrapInterval& a = first->at("minADE6");
  for (const auto* same : {&*again, &*threaded}) {
    EXPECT_EQ(same->at("minADE6").lower, a.lower);
    EXPECT_EQ(same->at("minADE6").upper, a.upper);
  }
  const BootstrapInterval& b = other_seed->at("minADE6");
  EXPECT_TRUE(b.lower != a.lower || b.upper != a.upper);
}

TEST(BootstrapTest, TwoValuedDataMatchesTheNormalApproximation) {
  // 200 scenes of 0 and 200 of 1: mean 0.5, sd 0.5 (plug-in), so the sample mean has sd
  // 0.5 / sqrt(400) = 0.025 and the normal 95 % interval has width 2 x 1.96 x 0.025 = 0.098,
  // centred at 0.5. With 4,000 replicates the Monte Carlo error of each 2.5 % / 97.5 % quantile is
  // about sqrt(0.025 x 0.975 / 4000) / phi(1.96) x 0.025 = 0.0011, so the width is known to ~1.5 %;
  // the binomial's skew is nil at p = 0.5. Tolerance 8 % of the width (> 5 Monte Carlo sd).
  std::vector<double> values(400, 0.0);
  for (int i = 0; i < 200; ++i) values[2 * i + 1] = 1.0;
  BootstrapOptions options;
  options.replicates = 4000;
  options.seed = 2024;
  const auto intervals = BootstrapIntervals(SceneValues(values), options);
  ASSERT_TRUE(intervals.ok()) << intervals.status();
  const BootstrapInterval& interval = intervals->at("minADE6");
  const double analytic_width = 2.0 * 1.96 * 0.5 / std::sqrt(400.0);
  EXPECT_NEAR(interval.upper - interval.lower, analytic_width, 0.08 * analytic_width);
  EXPECT_NEAR(0.5 * (interval.lower + interval.upper), 0.5, 0.005);
}

TEST(BootstrapTest, LevelNarrowsTheInterval) {
  // A 50 % interval lies inside the 95 % one of the same replicates (same seed).
  const MetricAccumulator accumulator = SceneValues(SpreadValues(100));
  BootstrapOptions options;
  const auto wide = BootstrapIntervals(accumulator, options);
  options.level = 0.5;
  const auto narrow = BootstrapIntervals(accumulator, options);
  ASSERT_TRUE(wide.ok() && narrow.ok());
  EXPECT_GT(narrow->at("minADE6").lower, wide->at("minADE6").lower);
  EXPECT_LT(narrow->at("minADE6").upper, wide->at("minADE6").upper);
}

TEST(BootstrapTest, RareKeyLeavesOutReplicatesThatMissIt) {
  // "rare" is in 1 of 101 scenes: a replicate misses it with probability (100 / 101)^101 = 0.366,
  // so about 366 of 1000 replicates have no value (binomial sd 15; bounds +-4 sd). The others see
  // only that scene's 2.5, so the interval is the point 2.5.
  std::vector<double> values(100, 1.0);
  MetricAccumulator accumulator = SceneValues(values);
  SceneMetrics rare;
  rare.scene_id = "rare_scene";
  rare.Set("rare", 2.5);
  ASSERT_TRUE(accumulator.Add(rare).ok());
  const auto intervals = BootstrapIntervals(accumulator, {});
  ASSERT_TRUE(intervals.ok()) << intervals.status();
  const BootstrapInterval& interval = intervals->at("rare");
  EXPECT_GT(1000 - interval.replicates_used, 366 - 61);
  EXPECT_LT(1000 - interval.replicates_used, 366 + 61);
  EXPECT_EQ(interval.lower, 2.5);
  EXPECT_EQ(interval.upper, 2.5);
  EXPECT_EQ(intervals->at("minADE6").replicates_used, 1000);
}

TEST(BootstrapTest, InvalidOptionsAndEmptyInputAreErrors) {
  const MetricAccumulator accumulator = SceneValues({1.0, 2.0});
  BootstrapOptions options;
  options.replicates = 0;
  EXPECT_EQ(BootstrapIntervals(accumulator, options).status().code(),
            absl::StatusCode::kInvalidArgument);
  options = {};
  options.level = 1.0;
  EXPECT_EQ(BootstrapIntervals(accumulator, options).status().code(),
            absl::StatusCode::kInvalidArgument);
  options = {};
  options.threads = 0;
  EXPECT_EQ(BootstrapIntervals(accumulator, options).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(BootstrapIntervals(MetricAccumulator(), {}).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace trajbench::metrics
