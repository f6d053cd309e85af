#include "datasets/scene/prediction.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace trajbench::scene {
namespace {

using ::testing::HasSubstr;

constexpr int kSteps = 2;

TrajectoryTensor Tensor(int modes, int agents, int steps, TrajectoryLayout layout) {
  return *TrajectoryTensor::Create(modes, agents, steps, layout);
}

// Targets are scene agents 3 and 1 (slots 0 and 1), two modes each.
MarginalPrediction ValidMarginal() {
  MarginalPrediction prediction;
  prediction.agents = {3, 1};
  prediction.trajectories = Tensor(2, 2, kSteps, TrajectoryLayout::kXy);
  prediction.probabilities = {0.25, 0.75, 0.5, 0.5};
  return prediction;
}

JointPrediction ValidJoint() {
  JointPrediction prediction;
  prediction.agents = {0, 1, 2};
  prediction.trajectories = Tensor(3, 3, kSteps, TrajectoryLayout::kXyHeading);
  prediction.probabilities = {0.2, 0.3, 0.5};
  return prediction;
}

SimAgentsRollouts ValidRollouts() {
  SimAgentsRollouts rollouts;
  rollouts.agents = {0, 1};
  rollouts.trajectories = Tensor(4, 2, kSteps, TrajectoryLayout::kXyHeading);
  return rollouts;
}

const std::vector<int> kMarginalAgents = {1, 3};
const std::vector<int> kSceneAgents = {0, 1, 2};

void ExpectInvalid(const absl::Status& status, const std::string& fragment) {
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << fragment;
  EXPECT_THAT(status.message(), HasSubstr(fragment));
}

absl::Status CheckMarginal(const MarginalPrediction& prediction) {
  return ValidateMarginalPrediction(prediction, kMarginalAgents, kSteps, /*max_modes=*/6);
}

TEST(TrajectoryTensorTest, LayoutIsModeAgentStepValue) {
  // 2 modes x 1 agent x 2 steps x 2 values = 8 values 0..7: (mode 1, step 1) starts at
  // ((1 x 1 + 0) x 2 + 1) x 2 = 6.
  std::vector<double> values(8);
  std::iota(values.begin(), values.end(), 0.0);
  const TrajectoryTensor tensor =
      *TrajectoryTensor::FromValues(2, 1, 2, TrajectoryLayout::kXy, values);
  EXPECT_EQ(tensor.num_modes(), 2);
  EXPECT_EQ(tensor.num_agents(), 1);
  EXPECT_EQ(tensor.num_steps(), 2);
  EXPECT_EQ(tensor.values_per_step(), 2);
  EXPECT_EQ(tensor.x(1, 0, 1), 6.0);
  EXPECT_EQ(tensor.y(1, 0, 1), 7.0);
  EXPECT_EQ(tensor.x(0, 0, 1), 2.0);
  const auto trajectory = tensor.TrajectoryOf(1, 0);
  ASSERT_EQ(trajectory.rows(), 2);
  ASSERT_EQ(trajectory.cols(), 2);
  EXPECT_EQ(trajectory(0, 0), 4.0);
  EXPECT_EQ(trajectory(0, 1), 5.0);
  EXPECT_EQ(trajectory(1, 1), 7.0);
}

TEST(TrajectoryTensorTest, WritesThroughAccessors) {
  TrajectoryTensor tensor = Tensor(1, 2, 3, TrajectoryLayout::kXyHeading);
  EXPECT_EQ(tensor.values().size(), 1u * 2 * 3 * 3);
  tensor.at(0, 1, 2, 2) = 1.5;
  tensor.TrajectoryOf(0, 1)(0, 0) = -4.0;
  EXPECT_EQ(tensor.heading(0, 1, 2), 1.5);
  // (agent 1, step 0) starts at (0 x 2 + 1) x 3 x 3 = 9; heading of step 2 is 9 + 2 x 3 + 2 = 17.
  EXPECT_EQ(tensor.values()[9], -4.0);
  EXPECT_EQ(tensor.values()[17], 1.5);
}

TEST(TrajectoryTensorTest, CreateRejectsBadShapes) {
  ExpectInvalid(TrajectoryTensor::Create(-1, 2, 3, TrajectoryLayout::kXy).status(),
                "negative shape");
  ExpectInvalid(TrajectoryTensor::Create(1 << 20, 1 << 20, 80, TrajectoryLayout::kXy).status(),
                "exceeds");
  ExpectInvalid(TrajectoryTensor::Create(1, 1, 1, static_cast<TrajectoryLayout>(4)).status(),
                "layout 4");
}

TEST(TrajectoryTensorTest, FromValuesRejectsWrongValueCount) {
  ExpectInvalid(
      TrajectoryTensor::FromValues(2, 1, 2, TrajectoryLayout::kXy, std::vector<double>(7)).status(),
      "7 values for shape 2 x 1 x 2 x 2 (8 expected)");
}

TEST(MarginalPredictionTest, ProbabilityAccessorIsAgentMajor) {
  const MarginalPrediction prediction = ValidMarginal();
  EXPECT_EQ(prediction.probability(0, 1), 0.75);
  EXPECT_EQ(prediction.probability(1, 0), 0.5);
}

TEST(MarginalPredictionTest, ValidPredictionPassesInAnyAgentOrder) {
  EXPECT_TRUE(CheckMarginal(ValidMarginal()).ok());
}

TEST(MarginalPredictionTest, SumWithinToleranceIsAccepted) {
  MarginalPrediction prediction = ValidMarginal();
  prediction.probabilities[1] += 5e-7;
  EXPECT_TRUE(CheckMarginal(prediction).ok());
  prediction.probabilities[1] += 1e-6;
  ExpectInvalid(CheckMarginal(prediction), "sum to");
}

TEST(MarginalPredictionTest, RejectsMissingAgent) {
  MarginalPrediction prediction = ValidMarginal();
  const absl::Status status =
      ValidateMarginalPrediction(prediction, std::vector<int>{1, 3, 5}, kSteps, 6);
  ExpectInvalid(status, "scene agent 5 is expected but missing");
}

TEST(MarginalPredictionTest, RejectsUnexpectedAgent) {
  MarginalPrediction prediction = ValidMarginal();
  prediction.agents = {3, 4};
  ExpectInvalid(CheckMarginal(prediction), "agent slot 1 (scene agent 4) is not an expected agent");
}

TEST(MarginalPredictionTest, RejectsRepeatedAgent) {
  MarginalPrediction prediction = ValidMarginal();
  prediction.agents = {3, 3};
  ExpectInvalid(CheckMarginal(prediction), "agent slot 1 (scene agent 3) repeats an earlier slot");
}

TEST(MarginalPredictionTest, RejectsAgentListNotMatchingTensor) {
  MarginalPrediction prediction = ValidMarginal();
  prediction.agents = {3, 1, 0};
  ExpectInvalid(CheckMarginal(prediction),
                "agents lists 3 slots but the trajectories hold 2 agents");
}

TEST(MarginalPredictionTest, RejectsWrongStepCount) {
  ExpectInvalid(ValidateMarginalPrediction(ValidMarginal(), kMarginalAgents, 60, 6),
                "2 steps, expected 60");
}

TEST(MarginalPredictionTest, RejectsModeCounts) {
  ExpectInvalid(ValidateMarginalPrediction(ValidMarginal(), kMarginalAgents, kSteps, 1),
                "2 modes, expected 1 to 1");
  MarginalPrediction none = ValidMarginal();
  none.trajectories = Tensor(0, 2, kSteps, TrajectoryLayout::kXy);
  none.probabilities.clear();
  ExpectInvalid(CheckMarginal(none), "0 modes, expected 1 to 6");
}

TEST(MarginalPredictionTest, RejectsNonFiniteValueNamingWhere) {
  MarginalPrediction prediction = ValidMarginal();
  prediction.trajectories.at(1, 0, 1, 1) = std::nan("");
  ExpectInvalid(CheckMarginal(prediction),
                "mode 1, agent slot 0 (scene agent 3), step 1: y is nan");
}

TEST(MarginalPredictionTest, RejectsInfiniteHeading) {
  MarginalPrediction prediction = ValidMarginal();
  prediction.trajectories = Tensor(2, 2, kSteps, TrajectoryLayout::kXyHeading);
  prediction.trajectories.at(0, 1, 0, 2) = std::numeric_limits<double>::infinity();
  ExpectInvalid(CheckMarginal(prediction),
                "mode 0, agent slot 1 (scene agent 1), step 0: heading is inf");
}

TEST(MarginalPredictionTest, RejectsWrongProbabilityCount) {
  MarginalPrediction prediction = ValidMarginal();
  prediction.probabilities = {0.5, 0.5};
  ExpectInvalid(CheckMarginal(prediction),
                "probabilities has 2 values, expected agents x modes = 4");
}

TEST(MarginalPredictionTest, RejectsNegativeProbability) {
  MarginalPrediction prediction = ValidMarginal();
  prediction.probabilities = {0.25, 0.75, -0.25, 1.25};
  ExpectInvalid(CheckMarginal(prediction),
                "probability of mode 0 of agent slot 1 (scene agent 1) is -0.25");
}

TEST(MarginalPredictionTest, RejectsNonFiniteProbability) {
  MarginalPrediction prediction = ValidMarginal();
  prediction.probabilities[1] = std::nan("");
  ExpectInvalid(CheckMarginal(prediction),
                "probability of mode 1 of agent slot 0 (scene agent 3) is nan");
}

TEST(MarginalPredictionTest, RejectsProbabilitiesNotSummingToOne) {
  MarginalPrediction prediction = ValidMarginal();
  prediction.probabilities = {0.25, 0.75, 0.5, 0.4};
  ExpectInvalid(CheckMarginal(prediction),
                "probabilities of agent slot 1 (scene agent 1) sum to 0.9, expected 1");
}

TEST(JointPredictionTest, ValidPredictionPasses) {
  EXPECT_TRUE(ValidateJointPrediction(ValidJoint(), kSceneAgents, kSteps, 6).ok());
}

TEST(JointPredictionTest, RejectsMissingAgent) {
  JointPrediction prediction = ValidJoint();
  ExpectInvalid(ValidateJointPrediction(prediction, std::vector<int>{0, 1, 2, 3}, kSteps, 6),
                "scene agent 3 is expected but missing");
}

TEST(JointPredictionTest, RejectsTooManySceneModes) {
  ExpectInvalid(ValidateJointPrediction(ValidJoint(), kSceneAgents, kSteps, 2),
                "3 scene modes, expected 1 to 2");
}

TEST(JointPredictionTest, RejectsWrongStepCount) {
  ExpectInvalid(ValidateJointPrediction(ValidJoint(), kSceneAgents, 41, 6), "2 steps, expected 41");
}

TEST(JointPredictionTest, RejectsNonFiniteValue) {
  JointPrediction prediction = ValidJoint();
  prediction.trajectories.at(2, 1, 0, 0) = -std::numeric_limits<double>::infinity();
  ExpectInvalid(ValidateJointPrediction(prediction, kSceneAgents, kSteps, 6),
                "scene mode 2, agent slot 1 (scene agent 1), step 0: x is -inf");
}

TEST(JointPredictionTest, RejectsOneProbabilityPerAgentInsteadOfPerMode) {
  JointPrediction prediction = ValidJoint();
  prediction.probabilities = {0.5, 0.5};
  ExpectInvalid(ValidateJointPrediction(prediction, kSceneAgents, kSteps, 6),
                "probabilities has 2 values, expected one per scene mode = 3");
}

TEST(JointPredictionTest, RejectsNegativeProbability) {
  JointPrediction prediction = ValidJoint();
  prediction.probabilities = {-0.1, 0.6, 0.5};
  ExpectInvalid(ValidateJointPrediction(prediction, kSceneAgents, kSteps, 6),
                "probability of scene mode 0 is -0.1");
}

TEST(JointPredictionTest, RejectsProbabilitiesNotSummingToOne) {
  JointPrediction prediction = ValidJoint();
  prediction.probabilities = {0.2, 0.3, 0.6};
  ExpectInvalid(ValidateJointPrediction(prediction, kSceneAgents, kSteps, 6),
                "probabilities sum to 1.1, expected 1");
}

TEST(SimAgentsRolloutsTest, ValidRolloutsPass) {
  EXPECT_TRUE(ValidateSimAgentsRollouts(ValidRollouts(), std::vector<int>{1, 0}, kSteps, 4).ok());
}

TEST(SimAgentsRolloutsTest, RejectsExtraAgent) {
  ExpectInvalid(ValidateSimAgentsRollouts(ValidRollouts(), std::vector<int>{0}, kSteps, 4),
                "agent slot 1 (scene agent 1) is not an expected agent");
}

TEST(SimAgentsRolloutsTest, RejectsWrongRolloutCount) {
  ExpectInvalid(ValidateSimAgentsRollouts(ValidRollouts(), std::vector<int>{0, 1}, kSteps, 32),
                "4 rollouts, expected 32");
}

TEST(SimAgentsRolloutsTest, RejectsWrongStepCount) {
  ExpectInvalid(ValidateSimAgentsRollouts(ValidRollouts(), std::vector<int>{0, 1}, 80, 4),
                "2 steps, expected 80");
}

TEST(SimAgentsRolloutsTest, RejectsRolloutsWithoutHeading) {
  SimAgentsRollouts rollouts = ValidRollouts();
  rollouts.trajectories = Tensor(4, 2, kSteps, TrajectoryLayout::kXy);
  ExpectInvalid(ValidateSimAgentsRollouts(rollouts, std::vector<int>{0, 1}, kSteps, 4),
                "2 values per step, expected 3 (x, y, heading)");
}

TEST(SimAgentsRolloutsTest, RejectsNonFiniteHeading) {
  SimAgentsRollouts rollouts = ValidRollouts();
  rollouts.trajectories.at(3, 0, 1, 2) = std::nan("");
  ExpectInvalid(ValidateSimAgentsRollouts(rollouts, std::vector<int>{0, 1}, kSteps, 4),
                "rollout 3, agent slot 0 (scene agent 0), step 1: heading is nan");
}

}  // namespace
}  // namespace trajbench::scene
