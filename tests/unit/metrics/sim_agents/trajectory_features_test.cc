#include "server/metrics/sim_agents/trajectory_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace trajbench::metrics {
namespace {

using Flags = std::vector<uint8_t>;

SimAgentsObject Object(int64_t id, bool evaluated, float y, const Flags& valid) {
  SimAgentsObject object;
  object.id = id;
  object.type = scene::AgentType::kVehicle;
  object.evaluated = evaluated;
  object.length = 4;
  object.width = 2;
  object.height = 1.5f;
  for (size_t s = 0; s < valid.size(); ++s) {
    // Invalid steps hold zeros, as the log builders store them.
    object.x.push_back(valid[s] ? static_cast<float>(s) : 0.0f);
    object.y.push_back(valid[s] ? y : 0.0f);
    object.z.push_back(0.0f);
    object.heading.push_back(0.0f);
    object.valid.push_back(valid[s]);
  }
  return object;
}

// Current step 2, 5 future steps (8 steps), dt 0.1. Three eastbound 4 x 2 cars at 1 m per step
// (10 m/s), x = step: object 0 (evaluated) at y = 0, object 1 (not evaluated) at y = 5, object 2
// (evaluated) at y = -100, invalid at future step 2. Road edge: y = -3 pointing east (road above).
SimAgentsLog SmallLog() {
  SimAgentsLog log;
  log.scenario_id = "small";
  log.dt = 0.1f;
  log.current_step = 2;
  log.num_future_steps = 5;
  log.objects = {Object(10, true, 0.0f, Flags(8, 1)), Object(11, false, 5.0f, Flags(8, 1)),
                 Object(12, true, -100.0f, {1, 1, 1, 1, 1, 0, 1, 1})};
  log.road_edges = {{Eigen::Vector3f(-1000, -3, 0), Eigen::Vector3f(1000, -3, 0)}};
  return log;
}

TEST(TrajectoryFeaturesTest, LogFeaturesShapesMasksAndValues) {
  const absl::StatusOr<TrajectoryFeatures> features = ComputeLogFeatures(SmallLog());
  ASSERT_TRUE(features.ok()) << features.status();
  EXPECT_EQ(features->num_rollouts, 1);
  EXPECT_EQ(features->num_evaluated, 2);
  EXPECT_EQ(features->num_steps, 5);
  EXPECT_EQ(features->evaluated, (std::vector<int>{0, 2}));
  EXPECT_EQ(features->linear_speed.size(), 10u);
  EXPECT_EQ(features->traffic_light_violation, Flags(10, 0));
  // Masks: object 0 valid throughout; object 2 future validity 11011 -> speed: only index 2 has
  // both neighbours valid; acceleration: none.
  EXPECT_EQ(features->log_valid, (Flags{1, 1, 1, 1, 1, 1, 1, 0, 1, 1}));
  EXPECT_EQ(features->speed_valid, (Flags{0, 1, 1, 1, 0, 0, 0, 1, 0, 0}));
  EXPECT_EQ(features->acceleration_valid, (Flags{0, 0, 1, 0, 0, 0, 0, 0, 0, 0}));
  for (int t = 0; t < 4; ++t) EXPECT_NEAR(features->linear_speed[t], 10.0f, 1e-4) << t;
  EXPECT_TRUE(std::isnan(features->linear_speed[4]));  // last step: no next position
  for (int t = 0; t < 3; ++t) EXPECT_NEAR(features->linear_acceleration[t], 0.0f, 1e-3) << t;
  EXPECT_TRUE(std::isnan(features->linear_acceleration[3]));
  // Object 0: 5 m beside object 1 (gap 5 - 1 - 1 = 3; flat facing sides, so rounding does not
  // change it); corners at y = -1 and +1 are 2 and 4 m left of the edge -> -2; nobody ahead.
  for (int t = 0; t < 5; ++t) {
    EXPECT_NEAR(features->distance_to_nearest_object[t], 3.0f, 1e-4) << t;
    EXPECT_NEAR(features->distance_to_road_edge[t], -2.0f, 1e-4) << t;
    EXPECT_EQ(features->time_to_collision[t], 5.0f) << t;
    EXPECT_EQ(features->collision[t], 0);
    EXPECT_EQ(features->offroad[t], 0);
  }
  // Object 2: 100 m below object 0 (gap 98), corners 96 and 98 m right of the edge -> +98,
  // off-road; at its invalid step the sentinels 1e10 and -1e10.
  for (int t = 0; t < 5; ++t) {
    const size_t cell = features->Index(0, 1, t);
    if (t == 2) {
      EXPECT_EQ(features->distance_to_nearest_object[cell], 1e10f);
      EXPECT_EQ(features->distance_to_road_edge[cell], -1e10f);
      EXPECT_EQ(features->offroad[cell], 0);
    } else {
      EXPECT_NEAR(features->distance_to_nearest_object[cell], 98.0f, 1e-3) << t;
      EXPECT_NEAR(features->distance_to_road_edge[cell], 98.0f, 1e-3) << t;
      EXPECT_EQ(features->offroad[cell], 1) << t;
    }
  }
}

// Two rollouts: rollout 0 continues the log (object 2 included at its logged-invalid step),
// rollout 1 has object 0 at 2 m per step.
SimAgentsRollouts TwoRollouts() {
  SimAgentsRollouts rollouts;
  rollouts.num_rollouts = 2;
  rollouts.num_objects = 3;
  rollouts.num_future_steps = 5;
  const float ys[3] = {0.0f, 5.0f, -100.0f};
  for (int r = 0; r < 2; ++r) {
    for (int o = 0; o < 3; ++o) {
      for (int t = 0; t < 5; ++t) {
        const float x = (r == 1 && o == 0) ? 2.0f + 2.0f * (t + 1) : 3.0f + t;
        rollouts.x.push_back(x);
        rollouts.y.push_back(ys[o]);
        rollouts.z.push_back(0.0f);
        rollouts.heading.push_back(0.0f);
      }
    }
  }
  return rollouts;
}

TEST(TrajectoryFeaturesTest, SimulatedFeaturesShapesMasksAndValues) {
  const SimAgentsLog log = SmallLog();
  const absl::StatusOr<TrajectoryFeatures> features = ComputeSimulatedFeatures(log, TwoRollouts());
  ASSERT_TRUE(features.ok()) << features.status();
  EXPECT_EQ(features->num_rollouts, 2);
  EXPECT_EQ(features->num_evaluated, 2);
  EXPECT_EQ(features->distance_to_road_edge.size(), 20u);
  // Masks come from the log, not from the (all valid) simulation.
  EXPECT_EQ(features->log_valid, (Flags{1, 1, 1, 1, 1, 1, 1, 0, 1, 1}));
  EXPECT_EQ(features->speed_valid, (Flags{0, 1, 1, 1, 0, 0, 0, 1, 0, 0}));
  // Simulated objects are valid at every future step: object 2 at future step 2 has real values.
  EXPECT_NEAR(features->distance_to_nearest_object[features->Index(0, 1, 2)], 98.0f, 1e-3);
  EXPECT_NEAR(features->distance_to_road_edge[features->Index(0, 1, 2)], 98.0f, 1e-3);
  // Rollout 1, object 0: positions x = 0, 1, 2 (history), 4, 6, 8, ... The first future speed
  // uses the logged current step: (6 - 2) / 2 / 0.1 = 20; the speed at the current step is
  // (4 - 1) / 2 / 0.1 = 15, so the first future acceleration is (20 - 15) / 2 / 0.1 = 25.
  EXPECT_NEAR(features->linear_speed[features->Index(1, 0, 0)], 20.0f, 1e-3);
  EXPECT_NEAR(features->linear_acceleration[features->Index(1, 0, 0)], 25.0f, 1e-2);
  EXPECT_NEAR(features->linear_speed[features->Index(0, 0, 0)], 10.0f, 1e-3);
}

TEST(TrajectoryFeaturesTest, MalformedInputIsInvalidArgument) {
  SimAgentsLog short_arrays = SmallLog();
  short_arrays.objects[1].x.pop_back();
  EXPECT_EQ(ComputeLogFeatures(short_arrays).status().code(), absl::StatusCode::kInvalidArgument);
  SimAgentsLog no_edges = SmallLog();
  no_edges.road_edges.clear();
  EXPECT_EQ(ComputeLogFeatures(no_edges).status().code(), absl::StatusCode::kInvalidArgument);
  SimAgentsLog bad_signals = SmallLog();
  bad_signals.signal_states.resize(3);
  EXPECT_EQ(ComputeLogFeatures(bad_signals).status().code(), absl::StatusCode::kInvalidArgument);
  SimAgentsRollouts wrong_objects = TwoRollouts();
  wrong_objects.num_objects = 2;
  EXPECT_EQ(ComputeSimulatedFeatures(SmallLog(), wrong_objects).status().code(),
            absl::StatusCode::kInvalidArgument);
  SimAgentsRollouts non_finite = TwoRollouts();
  non_finite.y[7] = NAN;
  const absl::Status status = ComputeSimulatedFeatures(SmallLog(), non_finite).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("object 11"), std::string::npos) << status;
}

}  // namespace
}  // namespace trajbench::metrics
