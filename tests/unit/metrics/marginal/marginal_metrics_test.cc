#include "server/metrics/marginal/marginal_metrics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "tests/unit/metrics/marginal/scene_builder.h"

namespace trajbench::metrics {
namespace {

using test_scenes::Line;
using test_scenes::MakePrediction;
using test_scenes::MakeScene;
using test_scenes::SetMode;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr int kSteps = 10;

double Value(const SceneMetrics& metrics, const std::string& key) {
  const auto it = metrics.values.find(key);
  EXPECT_NE(it, metrics.values.end()) << "missing " << key;
  if (it == metrics.values.end()) return std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(it->second.weight, 1.0) << key;
  return it->second.value();
}

// Truth at the origin for 10 steps. Mode 0 (p 0.6): (0.5 t, 0), errors 0 .. 4.5, ADE 2.25,
// FDE 4.5. Mode 1 (p 0.4): (3, 0) everywhere, ADE 3, FDE 3. The min-ADE mode (0) is not the
// min-FDE mode (1), which separates the thesis and A2 conventions.
struct AdeFdeDisagree {
  scene::Scene scene = MakeScene("disagree", 1, kSteps);
  Prediction prediction = MakePrediction({0}, kSteps, {0.6, 0.4});
  AdeFdeDisagree() {
    SetMode(prediction, 0, 0, Line(kSteps, 0.0, 0.0, 0.5, 0.0));
    SetMode(prediction, 1, 0, Line(kSteps, 3.0, 0.0, 0.0, 0.0));
  }
};

TEST(ScoreMarginal, ThesisAndA2ConventionsDifferWhenArgminAdeIsNotArgminFde) {
  const AdeFdeDisagree f;
  const absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(f.scene, f.prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_EQ(metrics->scene_id, "disagree");
  // Top mode = mode 0: ADE 2.25, FDE 4.5 > 2 -> miss.
  EXPECT_NEAR(Value(*metrics, "minADE1"), 2.25, 1e-12);
  EXPECT_NEAR(Value(*metrics, "minFDE1"), 4.5, 1e-12);
  EXPECT_EQ(Value(*metrics, "MR1"), 1.0);
  // Thesis: independent minima, ADE from mode 0 and FDE from mode 1; 3 > 2 -> miss.
  EXPECT_NEAR(Value(*metrics, "minADE6"), 2.25, 1e-12);
  EXPECT_NEAR(Value(*metrics, "minFDE6"), 3.0, 1e-12);
  EXPECT_EQ(Value(*metrics, "MR6"), 1.0);
  // A2: k* = mode 1, so minADE is mode 1's ADE 3. Brier: 3 + (1 - 0.4)^2 = 3.36.
  EXPECT_NEAR(Value(*metrics, "a2.minADE6"), 3.0, 1e-12);
  EXPECT_NEAR(Value(*metrics, "a2.minFDE6"), 3.0, 1e-12);
  EXPECT_EQ(Value(*metrics, "a2.MR6"), 1.0);
  EXPECT_NEAR(Value(*metrics, "a2.brierMinFDE6"), 3.36, 1e-12);
  EXPECT_NEAR(Value(*metrics, "brierMinFDE6"), 3.36, 1e-12);
  // Final positions (4.5, 0) and (3, 0): one pair, distance 1.5.
  EXPECT_NEAR(Value(*metrics, "diversity"), 1.5, 1e-12);
}

TEST(ScoreMarginal, MissThresholdIsAParameter) {
  // Same fixture with a 3.5 m threshold: top-mode FDE 4.5 misses, best FDE 3 does not.
  const AdeFdeDisagree f;
  MarginalOptions options;
  options.miss_threshold = 3.5;
  const absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(f.scene, f.prediction, options);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_EQ(Value(*metrics, "MR1"), 1.0);
  EXPECT_EQ(Value(*metrics, "MR6"), 0.0);
  EXPECT_EQ(Value(*metrics, "a2.MR6"), 0.0);
}

TEST(ScoreMarginal, MissAtUpstreamThresholds) {
  // Upstream A2 case: forecast (t, 0) against the origin, FDE 9. Threshold 9.01 -> no miss;
  // 8.99 -> miss.
  scene::Scene scene = MakeScene("straight", 1, kSteps);
  Prediction prediction = MakePrediction({0}, kSteps, {1.0});
  SetMode(prediction, 0, 0, Line(kSteps, 0.0, 0.0, 1.0, 0.0));
  MarginalOptions options;
  options.miss_threshold = 9.01;
  absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(scene, prediction, options);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_EQ(Value(*metrics, "a2.MR6"), 0.0);
  EXPECT_EQ(Value(*metrics, "MR1"), 0.0);
  options.miss_threshold = 8.99;
  metrics = ScoreMarginal(scene, prediction, options);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_EQ(Value(*metrics, "a2.MR6"), 1.0);
  EXPECT_EQ(Value(*metrics, "MR1"), 1.0);
}

TEST(ScoreMarginal, UpstreamBrierWithSixEqualForecasts) {
  // Upstream A2: six copies of the (t, 0) forecast, FDE 9 each.
  // p = 1/6: brier = 9 + (5/6)^2 = 9.69444; p = [0.9, 0.02 x 5]: k* = mode 0 (first of the
  // FDE ties in probability order), brier 9 + 0.1^2 = 9.01.
  const scene::Scene scene = MakeScene("brier", 1, kSteps);
  Prediction uniform = MakePrediction({0}, kSteps, std::vector<double>(6, 1.0 / 6.0));
  Prediction skewed = MakePrediction({0}, kSteps, {0.9, 0.02, 0.02, 0.02, 0.02, 0.02});
  for (int m = 0; m < 6; ++m) {
    SetMode(uniform, m, 0, Line(kSteps, 0.0, 0.0, 1.0, 0.0));
    SetMode(skewed, m, 0, Line(kSteps, 0.0, 0.0, 1.0, 0.0));
  }
  const absl::StatusOr<SceneMetrics> a = ScoreMarginal(scene, uniform);
  ASSERT_TRUE(a.ok()) << a.status();
  EXPECT_NEAR(Value(*a, "a2.brierMinFDE6"), 9.69444, 1e-5);
  EXPECT_NEAR(Value(*a, "a2.minADE6"), 4.5, 1e-12);
  const absl::StatusOr<SceneMetrics> b = ScoreMarginal(scene, skewed);
  ASSERT_TRUE(b.ok()) << b.status();
  EXPECT_NEAR(Value(*b, "a2.brierMinFDE6"), 9.01, 1e-12);
}

TEST(ScoreMarginal, FdeTieGoesToTheMoreProbableMode) {
  // Mode 0 (p 0.2): (0.25 t, 0), ADE 0.25 * 4.5 = 1.125, FDE 2.25. Mode 1 (p 0.8): (2.25, 0),
  // ADE 2.25, FDE 2.25. In probability order mode 1 comes first, so k* = mode 1:
  // a2.minADE6 = 2.25 and brier = 2.25 + 0.2^2 = 2.29 (mode 0 would give 1.125 and 2.89).
  const scene::Scene scene = MakeScene("tie", 1, kSteps);
  Prediction prediction = MakePrediction({0}, kSteps, {0.2, 0.8});
  SetMode(prediction, 0, 0, Line(kSteps, 0.0, 0.0, 0.25, 0.0));
  SetMode(prediction, 1, 0, Line(kSteps, 2.25, 0.0, 0.0, 0.0));
  const absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(scene, prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_NEAR(Value(*metrics, "a2.minADE6"), 2.25, 1e-12);
  EXPECT_NEAR(Value(*metrics, "a2.brierMinFDE6"), 2.29, 1e-12);
  EXPECT_NEAR(Value(*metrics, "minADE6"), 1.125, 1e-12);
  // The top mode is mode 1.
  EXPECT_NEAR(Value(*metrics, "minADE1"), 2.25, 1e-12);
}

TEST(ScoreMarginal, OnlyTheTopSixCountAndTheirProbabilitiesAreRenormalised) {
  // 8 modes, probabilities [0.05, 0.15 x 6, 0.05] (sum 1): the top 6 are modes 1..6, each
  // renormalised to 0.15 / 0.9 = 1/6. Modes 0 and 7 are perfect (at the truth) but excluded.
  // Mode m in 1..6 sits at (m, 0): ADE = FDE = m, so the best kept mode is 1 with error 1.
  // Brier: 1 + (5/6)^2 = 1.694444 (1.7225 without renormalisation).
  const scene::Scene scene = MakeScene("eight", 1, kSteps);
  Prediction prediction =
      MakePrediction({0}, kSteps, {0.05, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.05});
  for (int m = 1; m <= 6; ++m) SetMode(prediction, m, 0, Line(kSteps, m, 0.0, 0.0, 0.0));
  const absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(scene, prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_NEAR(Value(*metrics, "minADE6"), 1.0, 1e-12);
  EXPECT_NEAR(Value(*metrics, "minFDE6"), 1.0, 1e-12);
  EXPECT_NEAR(Value(*metrics, "brierMinFDE6"), 1.0 + 25.0 / 36.0, 1e-12);
  EXPECT_NEAR(Value(*metrics, "a2.brierMinFDE6"), 1.0 + 25.0 / 36.0, 1e-12);
  // Top mode: mode 1 (first of the 0.15 ties).
  EXPECT_NEAR(Value(*metrics, "minFDE1"), 1.0, 1e-12);
}

TEST(ScoreMarginal, FewerThanSixModesUsesAllAndOneModeHasNoDiversity) {
  const scene::Scene scene = MakeScene("one", 1, kSteps);
  Prediction prediction = MakePrediction({0}, kSteps, {1.0});
  SetMode(prediction, 0, 0, Line(kSteps, 0.0, 1.0, 0.0, 0.0));  // (0, 1): every error 1
  const absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(scene, prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_NEAR(Value(*metrics, "minADE6"), 1.0, 1e-12);
  EXPECT_NEAR(Value(*metrics, "minFDE6"), 1.0, 1e-12);
  EXPECT_EQ(Value(*metrics, "MR6"), 0.0);
  // p renormalised = 1: brier = FDE.
  EXPECT_NEAR(Value(*metrics, "brierMinFDE6"), 1.0, 1e-12);
  EXPECT_EQ(metrics->values.count("diversity"), 0u);
}

TEST(ScoreMarginal, CurvesFollowTheTopModeAndTheMinAdeMode) {
  // Fixture modes: top = mode 0 with errors 0.5 t; min-ADE = mode 0 too. Swap probabilities so
  // the top mode is mode 1 (errors 3) while the min-ADE mode stays mode 0.
  AdeFdeDisagree f;
  f.prediction.probabilities = {0.4, 0.6};
  const absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(f.scene, f.prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  ASSERT_EQ(metrics->curves.count("error_per_step.minFDE1"), 1u);
  ASSERT_EQ(metrics->curves.count("error_per_step.minADE6"), 1u);
  EXPECT_THAT(metrics->curves.at("error_per_step.minFDE1"),
              ElementsAre(3, 3, 3, 3, 3, 3, 3, 3, 3, 3));
  EXPECT_THAT(metrics->curves.at("error_per_step.minADE6"),
              ElementsAre(0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5));
  EXPECT_NEAR(Value(*metrics, "minADE1"), 3.0, 1e-12);
}

TEST(ScoreMarginal, InvalidLastStepDropsFinalMetricsAndCurves) {
  // Fixture with the last step invalid: ADE over steps 0..8. Mode 0: mean(0.5 t, t < 9) = 2;
  // mode 1: 3. Every FDE-based key is absent, and so are the curves.
  AdeFdeDisagree f;
  f.scene.truth.agents[0].valid(kSteps - 1) = false;
  const absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(f.scene, f.prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_NEAR(Value(*metrics, "minADE1"), 2.0, 1e-12);
  EXPECT_NEAR(Value(*metrics, "minADE6"), 2.0, 1e-12);
  for (const char* key : {"minFDE1", "minFDE6", "MR1", "MR6", "brierMinFDE6", "a2.minADE6",
                          "a2.minFDE6", "a2.MR6", "a2.brierMinFDE6"}) {
    EXPECT_EQ(metrics->values.count(key), 0u) << key;
  }
  EXPECT_TRUE(metrics->curves.empty());
}

TEST(ScoreMarginal, NoValidFutureStepGivesNoValues) {
  AdeFdeDisagree f;
  f.scene.truth.agents[0].valid.setConstant(false);
  const absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(f.scene, f.prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_TRUE(metrics->values.empty());
  EXPECT_TRUE(metrics->curves.empty());
}

TEST(ScoreMarginal, FallsBackToTheFirstEvaluatedAgent) {
  // Two agents; no target, evaluated = {1}. Agent 1's truth is at (0, 2); a prediction of agent 1
  // at the origin has ADE 2.
  scene::Scene scene = MakeScene("fallback", 2, kSteps);
  scene.input.target_agents.clear();
  scene.truth.evaluated_agents = {1};
  test_scenes::SetFuture(scene, 1, Line(kSteps, 0.0, 2.0, 0.0, 0.0));
  const Prediction prediction = MakePrediction({1}, kSteps, {1.0});
  const absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(scene, prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_NEAR(Value(*metrics, "minADE1"), 2.0, 1e-12);
}

TEST(ScoreMarginal, NonFiniteValueNamesSceneAgentAndStep) {
  AdeFdeDisagree f;
  f.prediction.values[f.prediction.Index(1, 0, 3)] = std::numeric_limits<double>::infinity();
  const absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(f.scene, f.prediction);
  ASSERT_EQ(metrics.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(metrics.status().message(), HasSubstr("disagree"));
  EXPECT_THAT(metrics.status().message(), HasSubstr("agent 0 (id 100)"));
  EXPECT_THAT(metrics.status().message(), HasSubstr("step 3"));
  EXPECT_THAT(metrics.status().message(), HasSubstr("mode 1"));
}

TEST(ScoreMarginal, NanValueIsRejected) {
  AdeFdeDisagree f;
  f.prediction.values[f.prediction.Index(0, 0, 7) + 1] = std::numeric_limits<double>::quiet_NaN();
  const absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(f.scene, f.prediction);
  ASSERT_EQ(metrics.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(metrics.status().message(), HasSubstr("step 7"));
}

TEST(ScoreMarginal, MissingTargetIsRejected) {
  const scene::Scene scene = MakeScene("missing", 2, kSteps);
  const Prediction prediction = MakePrediction({1}, kSteps, {1.0});
  const absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(scene, prediction);
  ASSERT_EQ(metrics.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(metrics.status().message(), HasSubstr("missing agent 0 (id 100)"));
  EXPECT_THAT(metrics.status().message(), HasSubstr("scene missing"));
}

TEST(ScoreMarginal, WrongStepCountIsRejected) {
  const scene::Scene scene = MakeScene("steps", 1, kSteps);
  const Prediction prediction = MakePrediction({0}, kSteps - 1, {1.0});
  EXPECT_EQ(ScoreMarginal(scene, prediction).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(ScoreMarginal, MalformedTruthIsRejected) {
  scene::Scene scene = MakeScene("truth", 1, kSteps);
  scene.truth.agents[0].positions = scene::StepPoints::Zero(kSteps - 2, 2);
  const Prediction prediction = MakePrediction({0}, kSteps, {1.0});
  const absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(scene, prediction);
  ASSERT_EQ(metrics.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(metrics.status().message(), HasSubstr("id 100"));
}

TEST(ScoreMarginal, NoTargetAtAllIsRejected) {
  scene::Scene scene = MakeScene("empty", 1, kSteps);
  scene.input.target_agents.clear();
  scene.truth.evaluated_agents.clear();
  const Prediction prediction = MakePrediction({0}, kSteps, {1.0});
  EXPECT_EQ(ScoreMarginal(scene, prediction).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace trajbench::metrics
