#include "server/metrics/stats/paired_bootstrap.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "absl/strings/str_cat.h"

namespace trajbench::metrics {
namespace {

using ::testing::HasSubstr;

MetricAccumulator SceneValues(const std::vector<double>& values, double shift = 0.0) {
  MetricAccumulator accumulator;
  for (size_t i = 0; i < values.size(); ++i) {
    SceneMetrics scene;
    scene.scene_id = absl::StrCat("scene_", i);
    scene.Set("minFDE6", values[i] + shift);
    EXPECT_TRUE(accumulator.Add(scene).ok());
  }
  return accumulator;
}

TEST(PairedBootstrapTest, IdenticalResultsGiveZeroDifference) {
  const MetricAccumulator a = SceneValues({0.4, 1.2, 3.3, 0.7, 2.9});
  const auto result = PairedBootstrap(a, a, {});
  ASSERT_TRUE(result.ok()) << result.status();
  const PairedDifference& d = result->at("minFDE6");
  EXPECT_EQ(d.difference, 0.0);
  EXPECT_EQ(d.lower, 0.0);
  EXPECT_EQ(d.upper, 0.0);
  EXPECT_EQ(d.p_value, 1.0);  // difference 0 -> p = 1 by definition
  EXPECT_EQ(d.scenes, 5);
}

TEST(PairedBootstrapTest, ConstantShiftIsRecoveredExactly) {
  // 8 scenes with values on a 1/4 grid, B = A + 0.5. Every replicate has 8 drawn scenes, so each
  // ratio is (grid sum) / 8 and B - A = (S + 8 x 0.5) / 8 - S / 8 = 0.5 without rounding. All
  // replicates are > 0, none opposite: p = 0.
  const std::vector<double> values = {0.25, 1.0, 2.75, 0.5, 3.0, 1.25, 0.75, 2.0};
  const auto result = PairedBootstrap(SceneValues(values), SceneValues(values, 0.5), {});
  ASSERT_TRUE(result.ok()) << result.status();
  const PairedDifference& d = result->at("minFDE6");
  EXPECT_EQ(d.difference, 0.5);
  EXPECT_EQ(d.lower, 0.5);
  EXPECT_EQ(d.upper, 0.5);
  EXPECT_EQ(d.p_value, 0.0);
}

TEST(PairedBootstrapTest, PValueIsTwiceTheOppositeSignFraction) {
  // Per-scene B - A is +1 on 6 scenes and -1 on 4 (n = 10): difference = (6 - 4) / 10 = 0.2.
  // A replicate with k "+1" draws has difference (2 k - 10) / 10, k ~ Binomial(10, 0.6); it is <= 0
  // for k <= 5, P = 0.000105 + 0.001573 + 0.010617 + 0.042467 + 0.111477 + 0.200658 = 0.366897,
  // so p = 2 x 0.3669 = 0.7338. With 4,000 replicates its Monte Carlo sd is
  // 2 sqrt(0.367 x 0.633 / 4000) = 0.015; tolerance 0.06 (4 sd).
  const std::vector<double> a_values(10, 2.0);
  std::vector<double> b_values;
  for (int i = 0; i < 10; ++i) b_values.push_back(i < 6 ? 3.0 : 1.0);
  BootstrapOptions options;
  options.replicates = 4000;
  options.seed = 5;
  const auto forward = PairedBootstrap(SceneValues(a_values), SceneValues(b_values), options);
  const auto backward = PairedBootstrap(SceneValues(b_values), SceneValues(a_values), options);
  ASSERT_TRUE(forward.ok() && backward.ok());
  const PairedDifference& f = forward->at("minFDE6");
  EXPECT_NEAR(f.difference, 0.2, 1e-12);
  EXPECT_NEAR(f.p_value, 0.7338, 0.06);
  EXPECT_LT(f.lower, 0.0);
  EXPECT_GT(f.upper, 0.2);
  // Swapping A and B negates every replicate (same draws), so the sign flips and p is unchanged.
  const PairedDifference& b = backward->at("minFDE6");
  EXPECT_NEAR(b.difference, -0.2, 1e-12);
  EXPECT_EQ(b.p_value, f.p_value);
  EXPECT_NEAR(b.lower, -f.upper, 1e-12);
}

TEST(PairedBootstrapTest, DifferentSceneSetsAreAnErrorNamingTheMissingScene) {
  MetricAccumulator a = SceneValues({1.0, 2.0});
  MetricAccumulator b = SceneValues({1.0, 2.0});
  SceneMetrics extra;
  extra.scene_id = "wo_only_in_b";
  extra.Set("minFDE6", 1.0);
  ASSERT_TRUE(b.Add(extra).ok());
  auto result = PairedBootstrap(a, b, {});
  EXPECT_EQ(result.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(result.status().message()), HasSubstr("wo_only_in_b"));
  result = PairedBootstrap(b, a, {});
  EXPECT_THAT(std::string(result.status().message()), HasSubstr("wo_only_in_b"));
}

TEST(PairedBootstrapTest, PooledRatiosUseScenesPairedOnTheKey) {
  // actorMR pooled: A misses 1 of 2 and 0 of 2 actors -> 1 / 4; B misses 2 of 2 and 1 of 2 -> 3
  // / 4. B - A = 0.5.
  MetricAccumulator a, b;
  for (int i = 0; i < 2; ++i) {
    SceneMetrics row_a, row_b;
    row_a.scene_id = row_b.scene_id = absl::StrCat("s", i);
    row_a.SetRatio("actorMR", i == 0 ? 1.0 : 0.0, 2.0);
    row_b.SetRatio("actorMR", i == 0 ? 2.0 : 1.0, 2.0);
    ASSERT_TRUE(a.Add(row_a).ok());
    ASSERT_TRUE(b.Add(row_b).ok());
  }
  const auto result = PairedBootstrap(a, b, {});
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_DOUBLE_EQ(result->at("actorMR").difference, 0.5);
  EXPECT_EQ(result->at("actorMR").scenes, 2);
}

}  // namespace
}  // namespace trajbench::metrics
