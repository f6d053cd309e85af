#include "server/metrics/core/prediction.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace trajbench::metrics {
namespace {

using ::testing::HasSubstr;

// Three agents with ids 10, 11, 12 and two history steps.
scene::SceneInput ThreeAgents() {
  scene::SceneInput input;
  input.scene_id = "scene-a";
  input.num_history_steps = 2;
  input.current_step = 1;
  for (int i = 0; i < 3; ++i) {
    scene::AgentHistory agent;
    agent.id = 10 + i;
    input.agents.push_back(agent);
  }
  return input;
}

// Two modes of agents 2 and 0 over 4 steps, every value 1, probabilities 0.25 / 0.75.
Prediction TwoModes() {
  Prediction prediction;
  prediction.agents = {2, 0};
  prediction.num_modes = 2;
  prediction.num_steps = 4;
  prediction.values.assign(2 * 2 * 4 * 3, 1.0);
  prediction.probabilities = {0.25, 0.75};
  return prediction;
}

PredictionRequirements FourSteps() {
  PredictionRequirements requirements;
  requirements.num_steps = 4;
  requirements.max_modes = 6;
  requirements.agents = {0, 2};
  return requirements;
}

TEST(ValidatePrediction, AcceptsAWellFormedPrediction) {
  EXPECT_TRUE(ValidatePrediction(ThreeAgents(), TwoModes(), FourSteps()).ok());
}

TEST(ValidatePrediction, IndexIsModeMajorThenAgentThenStep) {
  const Prediction prediction = TwoModes();
  // ((1 * 2 + 1) * 4 + 3) * 3 = 45: the last (x, y, heading) triple of the 48 values.
  EXPECT_EQ(prediction.Index(1, 1, 3), 45u);
  EXPECT_EQ(prediction.Index(0, 1, 0), 12u);
}

TEST(ValidatePrediction, NamesSceneModeAgentAndStepOfANonFiniteValue) {
  Prediction prediction = TwoModes();
  prediction.values[prediction.Index(1, 0, 2) + 1] = std::numeric_limits<double>::quiet_NaN();
  const absl::Status status = ValidatePrediction(ThreeAgents(), prediction, FourSteps());
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("scene scene-a"));
  EXPECT_THAT(status.message(), HasSubstr("value y"));
  EXPECT_THAT(status.message(), HasSubstr("mode 1"));
  EXPECT_THAT(status.message(), HasSubstr("agent 2 (id 12)"));
  EXPECT_THAT(status.message(), HasSubstr("step 2"));

  prediction = TwoModes();
  prediction.values[prediction.Index(0, 1, 0) + 2] = std::numeric_limits<double>::infinity();
  EXPECT_THAT(ValidatePrediction(ThreeAgents(), prediction, FourSteps()).message(),
              HasSubstr("value heading = inf at mode 0, agent 0 (id 10), step 0"));
}

TEST(ValidatePrediction, NamesAMissingRequiredAgent) {
  Prediction prediction = TwoModes();
  prediction.agents = {2, 1};
  const absl::Status status = ValidatePrediction(ThreeAgents(), prediction, FourSteps());
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("missing agent 0 (id 10)"));
}

TEST(ValidatePrediction, RejectsBadAgentIndicesAndShapes) {
  Prediction prediction = TwoModes();
  prediction.agents = {2, 3};
  EXPECT_THAT(ValidatePrediction(ThreeAgents(), prediction, FourSteps()).message(),
              HasSubstr("agent index 3"));
  prediction.agents = {2, 2};
  EXPECT_THAT(ValidatePrediction(ThreeAgents(), prediction, FourSteps()).message(),
              HasSubstr("twice"));

  prediction = TwoModes();
  prediction.values.pop_back();
  EXPECT_THAT(ValidatePrediction(ThreeAgents(), prediction, FourSteps()).message(),
              HasSubstr("47 values, expected 48"));

  prediction = TwoModes();
  PredictionRequirements five_steps = FourSteps();
  five_steps.num_steps = 5;
  EXPECT_THAT(ValidatePrediction(ThreeAgents(), prediction, five_steps).message(),
              HasSubstr("4 steps, expected 5"));

  PredictionRequirements one_mode = FourSteps();
  one_mode.max_modes = 1;
  EXPECT_THAT(ValidatePrediction(ThreeAgents(), prediction, one_mode).message(),
              HasSubstr("2 modes, expected 1 to 1"));

  prediction.probabilities = {1.0};
  EXPECT_THAT(ValidatePrediction(ThreeAgents(), prediction, FourSteps()).message(),
              HasSubstr("1 probabilities for 2 modes"));
}

TEST(ValidatePrediction, ChecksProbabilities) {
  Prediction prediction = TwoModes();
  prediction.probabilities = {0.25, 0.70};
  EXPECT_THAT(ValidatePrediction(ThreeAgents(), prediction, FourSteps()).message(),
              HasSubstr("sum to 0.95"));

  PredictionRequirements no_sum = FourSteps();
  no_sum.probabilities_sum_to_one = false;
  EXPECT_TRUE(ValidatePrediction(ThreeAgents(), prediction, no_sum).ok());

  // Within the 1e-3 tolerance.
  prediction.probabilities = {0.25, 0.7505};
  EXPECT_TRUE(ValidatePrediction(ThreeAgents(), prediction, FourSteps()).ok());

  prediction.probabilities = {-0.25, 1.25};
  EXPECT_THAT(ValidatePrediction(ThreeAgents(), prediction, FourSteps()).message(),
              HasSubstr("mode 0 = -0.25 is not a number in [0, 1]"));
  prediction.probabilities = {std::nan(""), 1.0};
  EXPECT_THAT(ValidatePrediction(ThreeAgents(), prediction, FourSteps()).message(),
              HasSubstr("mode 0 = nan"));
}

}  // namespace
}  // namespace trajbench::metrics
