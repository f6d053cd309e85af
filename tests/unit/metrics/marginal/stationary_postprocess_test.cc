#include "server/metrics/marginal/stationary_postprocess.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tests/unit/metrics/marginal/scene_builder.h"

namespace trajbench::metrics {
namespace {

using test_scenes::MakePrediction;
using test_scenes::SetMode;
using ::testing::HasSubstr;

constexpr double kHalfPi = 1.5707963267948966;

// dt 0.1 s, 2 history rows. Agent 0 (id 100): last observed (row 1) at (5, 5), heading 0.3.
// Agent 1 (id 101): only row 0 valid, at the origin with heading 1.0, so its last observation is
// 0.2 s before the first future step.
scene::SceneInput TwoAgents() {
  scene::SceneInput input;
  input.scene_id = "post";
  input.dt = 0.1;
  input.num_history_steps = 2;
  input.current_step = 1;
  for (int i = 0; i < 2; ++i) {
    scene::AgentHistory agent;
    agent.id = 100 + i;
    agent.positions = scene::StepPoints::Zero(2, 2);
    agent.velocities = scene::StepPoints::Zero(2, 2);
    agent.headings = Eigen::VectorXd::Zero(2);
    agent.valid = scene::StepMask::Constant(2, true);
    input.agents.push_back(agent);
  }
  input.agents[0].positions.row(1) << 5.0, 5.0;
  input.agents[0].headings(1) = 0.3;
  input.agents[1].headings(0) = 1.0;
  input.agents[1].valid(1) = false;
  input.agents[1].positions.row(1) << 50.0, 50.0;  // invalid, must be ignored
  return input;
}

// 2 modes of agents 0 and 1 over 4 steps, headings initialised to -9.
Prediction FourCases() {
  Prediction prediction = MakePrediction({0, 1}, 4, {0.5, 0.5});
  for (size_t i = 2; i < prediction.values.size(); i += 3) prediction.values[i] = -9.0;
  // Mode 0, agent 0: jitter ending at (5.5, 5.5), displacement sqrt(0.5) = 0.707 < 1 -> frozen.
  SetMode(prediction, 0, 0, {{5.3, 5.0}, {5.0, 5.4}, {4.7, 5.0}, {5.5, 5.5}});
  // Mode 1, agent 0: 0.5 m per 0.1 s along +y, displacement 2 -> moving, heading pi/2.
  SetMode(prediction, 1, 0, {{5.0, 5.5}, {5.0, 6.0}, {5.0, 6.5}, {5.0, 7.0}});
  // Mode 0, agent 1: step 0 moves 0.15 m in 0.2 s (0.75 m/s) -> hold 1.0; step 1 10 m/s along
  // +x -> 0; step 2 0.5 m/s -> hold 0; step 3 10 m/s along +y -> pi/2. Displacement 1.48.
  SetMode(prediction, 0, 1, {{0.15, 0.0}, {1.15, 0.0}, {1.15, 0.05}, {1.15, 1.05}});
  // Mode 1, agent 1: ends exactly 1 m away: not "less than 1 m", so not frozen; heading 0.
  SetMode(prediction, 1, 1, {{0.25, 0.0}, {0.5, 0.0}, {0.75, 0.0}, {1.0, 0.0}});
  return prediction;
}

TEST(ApplyStationaryPostprocess, FreezesOnlyAgentModesThatMoveLessThanOneMetre) {
  Prediction prediction = FourCases();
  const absl::StatusOr<PostprocessReport> report =
      ApplyStationaryPostprocess(TwoAgents(), &prediction);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_EQ(report->agent_modes, 4);
  EXPECT_EQ(report->frozen, 1);
  EXPECT_EQ(report->skipped, 0);
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(prediction.x(0, 0, t), 5.0);
    EXPECT_EQ(prediction.y(0, 0, t), 5.0);
    EXPECT_EQ(prediction.heading(0, 0, t), 0.3);
  }
  // The 1 m case keeps its positions.
  EXPECT_EQ(prediction.x(1, 1, 3), 1.0);
  EXPECT_EQ(prediction.x(1, 1, 0), 0.25);
}

TEST(ApplyStationaryPostprocess, HeadingFollowsVelocityAndIsHeldWhenSlow) {
  Prediction prediction = FourCases();
  ASSERT_TRUE(ApplyStationaryPostprocess(TwoAgents(), &prediction).ok());
  for (int t = 0; t < 4; ++t) EXPECT_NEAR(prediction.heading(1, 0, t), kHalfPi, 1e-12) << t;
  EXPECT_NEAR(prediction.heading(0, 1, 0), 1.0, 1e-12);
  EXPECT_NEAR(prediction.heading(0, 1, 1), 0.0, 1e-12);
  EXPECT_NEAR(prediction.heading(0, 1, 2), 0.0, 1e-12);
  EXPECT_NEAR(prediction.heading(0, 1, 3), kHalfPi, 1e-12);
  // 0.25 m in 0.2 s = 1.25 m/s at step 0: fast enough, heading 0 from the first step.
  for (int t = 0; t < 4; ++t) EXPECT_NEAR(prediction.heading(1, 1, t), 0.0, 1e-12) << t;
}

TEST(ApplyStationaryPostprocess, ThresholdsAreOptions) {
  // With min_displacement 3 m every agent-mode is frozen (the largest displacement is 2 m).
  Prediction prediction = FourCases();
  PostprocessOptions options;
  options.min_displacement = 3.0;
  const absl::StatusOr<PostprocessReport> report =
      ApplyStationaryPostprocess(TwoAgents(), &prediction, options);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_EQ(report->frozen, 4);
  EXPECT_EQ(prediction.x(1, 1, 3), 0.0);
  EXPECT_EQ(prediction.heading(1, 1, 3), 1.0);
}

TEST(ApplyStationaryPostprocess, AgentWithoutHistoryIsSkipped) {
  scene::SceneInput input = TwoAgents();
  input.agents[1].valid.setConstant(false);
  Prediction prediction = FourCases();
  const absl::StatusOr<PostprocessReport> report = ApplyStationaryPostprocess(input, &prediction);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_EQ(report->skipped, 2);
  EXPECT_EQ(report->frozen, 1);
  EXPECT_EQ(prediction.heading(0, 1, 0), -9.0);
}

TEST(ApplyStationaryPostprocess, BadInputIsRejectedAndLeavesThePredictionAlone) {
  Prediction prediction = FourCases();
  prediction.values[prediction.Index(0, 0, 2)] = std::numeric_limits<double>::quiet_NaN();
  const Prediction before = prediction;
  const absl::StatusOr<PostprocessReport> report =
      ApplyStationaryPostprocess(TwoAgents(), &prediction);
  ASSERT_EQ(report.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(report.status().message(), HasSubstr("step 2"));
  EXPECT_EQ(prediction.values[prediction.Index(0, 0, 3)], before.values[before.Index(0, 0, 3)]);

  scene::SceneInput no_dt = TwoAgents();
  no_dt.dt = 0.0;
  Prediction clean = FourCases();
  EXPECT_EQ(ApplyStationaryPostprocess(no_dt, &clean).status().code(),
            absl::StatusCode::kInvalidArgument);

  scene::SceneInput short_history = TwoAgents();
  short_history.agents[1].headings = Eigen::VectorXd::Zero(1);
  EXPECT_THAT(ApplyStationaryPostprocess(short_history, &clean).status().message(),
              HasSubstr("id 101"));
}

TEST(RecordPostprocess, StoresThePooledFrozenFraction) {
  SceneMetrics metrics;
  RecordPostprocess(PostprocessReport{8, 2, 0}, &metrics);
  ASSERT_EQ(metrics.values.count("postprocess.frozen_fraction"), 1u);
  EXPECT_EQ(metrics.values["postprocess.frozen_fraction"].sum, 2.0);
  EXPECT_EQ(metrics.values["postprocess.frozen_fraction"].weight, 8.0);
  SceneMetrics empty;
  RecordPostprocess(PostprocessReport{}, &empty);
  EXPECT_TRUE(empty.values.empty());
}

}  // namespace
}  // namespace trajbench::metrics
