#include "server/metrics/realism/feature_likelihoods.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace trajbench::metrics {
namespace {

HistogramEstimator TwoBins() {
  HistogramEstimator histogram;
  histogram.min = 0.0f;
  histogram.max = 1.0f;
  histogram.bins = 2;  // [0, 0.5), [0.5, 1]
  histogram.additive_smoothing = 0.1f;
  return histogram;
}

// R = 2 rollouts, E = 2 agents, T = 2 steps; simulated index (r * 2 + e) * 2 + t.
const FeatureShape kShape{2, 2, 2};
// Agent 0: rollout 0 [0.1, 0.2], rollout 1 [0.3, 0.9]. Agent 1: [0.6, 0.7], [0.8, 0.9].
const std::vector<float> kSimulated = {0.1f, 0.2f, 0.6f, 0.7f, 0.3f, 0.9f, 0.8f, 0.9f};
// Logged agent 0 [0.2, 0.8] (both scored), agent 1 [0.1, 0.9] (only step 1 scored).
const std::vector<float> kLogged = {0.2f, 0.8f, 0.1f, 0.9f};
const std::vector<uint8_t> kMask = {1, 1, 0, 1};

// Pooled steps: agent 0 has 3 samples in bin 0 and 1 in bin 1 -> p = 3.1 / 4.2, 1.1 / 4.2; agent
// 1 has 4 in bin 1 -> p(bin 1) = 4.1 / 4.2. Likelihood = exp(mean of the 3 logs) = the cube root
// of the product.
TEST(FeatureLikelihoodsTest, TimeSeriesPoolsTheStepsOfAnAgent) {
  const float likelihood =
      TimeSeriesLikelihood(TwoBins(), true, kLogged, kSimulated, kMask, kShape);
  EXPECT_NEAR(likelihood, std::cbrt(3.1 * 1.1 * 4.1 / (4.2 * 4.2 * 4.2)), 1e-6);
}

// Per step: agent 0 step 0 samples 0.1, 0.3 (2 in bin 0) -> 2.1 / 2.2 at 0.2; step 1 samples 0.2,
// 0.9 -> 1.1 / 2.2 at 0.8; agent 1 step 1 samples 0.7, 0.9 -> 2.1 / 2.2 at 0.9.
TEST(FeatureLikelihoodsTest, TimeSeriesPerStepWhenStepsAreNotIndependent) {
  HistogramEstimator histogram = TwoBins();
  histogram.independent_timesteps = false;
  const float likelihood =
      TimeSeriesLikelihood(histogram, true, kLogged, kSimulated, kMask, kShape);
  EXPECT_NEAR(likelihood, std::cbrt(2.1 * 1.1 * 2.1 / (2.2 * 2.2 * 2.2)), 1e-6);
}

TEST(FeatureLikelihoodsTest, EmptyMaskGivesNan) {
  const std::vector<uint8_t> none(4, 0);
  EXPECT_TRUE(std::isnan(TimeSeriesLikelihood(TwoBins(), true, kLogged, kSimulated, none, kShape)));
}

// Flags of R = 1, E = 2, T = 3: agent 0 [0, 1, 0] with mask [1, 0, 1] -> not flagged; agent 1
// [0, 0, 1] with mask [0, 0, 1] -> flagged.
TEST(FeatureLikelihoodsTest, AnyOverMaskedSteps) {
  const std::vector<uint8_t> flags = {0, 1, 0, 0, 0, 1};
  const std::vector<uint8_t> mask = {1, 0, 1, 0, 0, 1};
  EXPECT_EQ(AnyOverMaskedSteps(flags, mask, FeatureShape{1, 2, 3}), (std::vector<uint8_t>{0, 1}));
}

// R = 4, E = 2, per (r, e) at r * 2 + e. Agent 0 flags T F F F, logged T -> 1.001 / 4.002; agent 1
// F F F F, logged F -> 4.001 / 4.002. Likelihood = exp(mean of the two logs).
TEST(FeatureLikelihoodsTest, ScenarioLevelBernoulliPerAgent) {
  const std::vector<uint8_t> simulated = {1, 0, 0, 0, 0, 0, 0, 0};
  const std::vector<uint8_t> logged = {1, 0};
  const FeatureShape shape{4, 2, 1};
  EXPECT_NEAR(ScenarioLevelLikelihood(BernoulliEstimator{}, logged, simulated, {1, 1}, shape),
              std::sqrt(1.001 / 4.002 * 4.001 / 4.002), 1e-6);
  EXPECT_NEAR(ScenarioLevelLikelihood(BernoulliEstimator{}, logged, simulated, {1, 0}, shape),
              1.001 / 4.002, 1e-6);
  EXPECT_TRUE(
      std::isnan(ScenarioLevelLikelihood(BernoulliEstimator{}, logged, simulated, {0, 0}, shape)));
}

}  // namespace
}  // namespace trajbench::metrics
