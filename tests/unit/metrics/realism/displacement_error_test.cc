#include "server/metrics/realism/displacement_error.h"

#include <gtest/gtest.h>

#include <vector>

namespace trajbench::metrics {
namespace {

SimAgentsObject Object(int64_t id, bool evaluated, std::vector<float> x, std::vector<float> y,
                       std::vector<uint8_t> valid) {
  SimAgentsObject object;
  object.id = id;
  object.evaluated = evaluated;
  object.x = std::move(x);
  object.y = std::move(y);
  object.z.assign(object.x.size(), 0.0f);
  object.heading.assign(object.x.size(), 0.0f);
  object.valid = std::move(valid);
  return object;
}

// Log: current step 1, 2 future steps (4 steps). A: valid everywhere, future at (2, 0), (3, 0).
// B: invalid at the last step (3 valid steps), future step 0 at (0, 10). C: not evaluated.
SimAgentsLog TwoAgentLog() {
  SimAgentsLog log;
  log.scenario_id = "ade";
  log.current_step = 1;
  log.num_future_steps = 2;
  log.objects.push_back(Object(1, true, {0, 1, 2, 3}, {0, 0, 0, 0}, {1, 1, 1, 1}));
  log.objects.push_back(Object(2, true, {0, 0, 0, 0}, {8, 9, 10, 11}, {1, 1, 1, 0}));
  log.objects.push_back(Object(3, false, {5, 5, 5, 5}, {5, 5, 5, 5}, {1, 1, 1, 1}));
  return log;
}

void SetState(SimAgentsRollouts& rollouts, int r, int o, int t, float x, float y, float z) {
  const size_t i = rollouts.Index(r, o, t);
  rollouts.x[i] = x;
  rollouts.y[i] = y;
  rollouts.z[i] = z;
}

// Rollout 0: A errors 0 and |(0, 4, 0)| = 4 -> 4 / 4 = 1; B error |(0, 0, 3)| = 3 (the invalid
// step ignored) -> 3 / 3 = 1. Rollout 1: A errors 3 and 12 -> 15 / 4 = 3.75; B error |(6, 8)| = 10
// -> 10 / 3. ADE = (1 + 1 + 3.75 + 10/3) / 4; minADE = min(1, (3.75 + 10/3) / 2) = 1.
TEST(DisplacementErrorTest, HandMadeTwoRollouts) {
  const SimAgentsLog log = TwoAgentLog();
  SimAgentsRollouts rollouts;
  rollouts.num_rollouts = 2;
  rollouts.num_objects = 3;
  rollouts.num_future_steps = 2;
  rollouts.x.assign(12, 0.0f);
  rollouts.y.assign(12, 0.0f);
  rollouts.z.assign(12, 0.0f);
  rollouts.heading.assign(12, 0.0f);
  SetState(rollouts, 0, 0, 0, 2, 0, 0);
  SetState(rollouts, 0, 0, 1, 3, 4, 0);
  SetState(rollouts, 0, 1, 0, 0, 10, 3);
  SetState(rollouts, 0, 1, 1, 100, 100, 100);
  SetState(rollouts, 1, 0, 0, 5, 0, 0);
  SetState(rollouts, 1, 0, 1, 3, 0, 12);
  SetState(rollouts, 1, 1, 0, 6, 18, 0);
  SetState(rollouts, 1, 1, 1, -50, 0, 0);
  const absl::StatusOr<DisplacementErrors> errors = ComputeDisplacementErrors(log, rollouts);
  ASSERT_TRUE(errors.ok()) << errors.status();
  EXPECT_NEAR(errors->average, (1.0 + 1.0 + 3.75 + 10.0 / 3.0) / 4.0, 1e-6);
  EXPECT_NEAR(errors->min_average, 1.0, 1e-6);
}

TEST(DisplacementErrorTest, MismatchedRolloutsAreInvalid) {
  const SimAgentsLog log = TwoAgentLog();
  SimAgentsRollouts rollouts;
  rollouts.num_rollouts = 1;
  rollouts.num_objects = 2;
  rollouts.num_future_steps = 2;
  rollouts.x.assign(4, 0.0f);
  rollouts.y.assign(4, 0.0f);
  rollouts.z.assign(4, 0.0f);
  rollouts.heading.assign(4, 0.0f);
  const absl::StatusOr<DisplacementErrors> errors = ComputeDisplacementErrors(log, rollouts);
  EXPECT_EQ(errors.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(errors.status().message().find("ade"), std::string_view::npos) << errors.status();
}

}  // namespace
}  // namespace trajbench::metrics
