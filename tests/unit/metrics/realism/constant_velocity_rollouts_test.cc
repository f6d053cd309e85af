#include "server/metrics/realism/constant_velocity_rollouts.h"

#include <gtest/gtest.h>

namespace trajbench::metrics {
namespace {

// Current step 1, 3 future steps. Object 0 moves (+1, +2) per step; object 1 was invalid at the
// previous step, so it stays.
SimAgentsLog TwoObjects() {
  SimAgentsLog log;
  log.current_step = 1;
  log.num_future_steps = 3;
  SimAgentsObject moving;
  moving.x = {0, 1, 0, 0, 0};
  moving.y = {0, 2, 0, 0, 0};
  moving.z = {5, 5, 0, 0, 0};
  moving.heading = {0.5f, 0.25f, 0, 0, 0};
  moving.valid = {1, 1, 0, 0, 0};
  SimAgentsObject appearing = moving;
  appearing.x = {9, 10, 0, 0, 0};
  appearing.valid = {0, 1, 1, 1, 1};
  log.objects = {moving, appearing};
  return log;
}

TEST(ConstantVelocityRollouts, ExtrapolatesTheLastLoggedStep) {
  const SimAgentsRollouts rollouts = ConstantVelocityRollouts(TwoObjects(), 2);
  EXPECT_EQ(rollouts.num_rollouts, 2);
  EXPECT_EQ(rollouts.num_objects, 2);
  EXPECT_EQ(rollouts.num_future_steps, 3);
  ASSERT_EQ(rollouts.x.size(), 12u);
  for (int r = 0; r < 2; ++r) {
    for (int t = 0; t < 3; ++t) {
      // Object 0 at step 1 + (t + 1): (1 + (t + 1), 2 + 2 (t + 1)).
      EXPECT_FLOAT_EQ(rollouts.x[rollouts.Index(r, 0, t)], 2.0f + t);
      EXPECT_FLOAT_EQ(rollouts.y[rollouts.Index(r, 0, t)], 4.0f + 2.0f * t);
      EXPECT_FLOAT_EQ(rollouts.z[rollouts.Index(r, 0, t)], 5.0f);
      EXPECT_FLOAT_EQ(rollouts.heading[rollouts.Index(r, 0, t)], 0.25f);
      EXPECT_FLOAT_EQ(rollouts.x[rollouts.Index(r, 1, t)], 10.0f);
      EXPECT_FLOAT_EQ(rollouts.y[rollouts.Index(r, 1, t)], 2.0f);
    }
  }
}

}  // namespace
}  // namespace trajbench::metrics
