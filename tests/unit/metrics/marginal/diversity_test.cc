#include "server/metrics/marginal/diversity.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "tests/unit/metrics/marginal/scene_builder.h"

namespace trajbench::metrics {
namespace {

using test_scenes::MakePrediction;
using test_scenes::SetMode;

TEST(FinalPositionDiversity, MeanPairwiseFinalDistanceAveragedOverAgents) {
  // 3 modes, 2 agents, 2 steps; only the final step counts (step 0 is set far away).
  // Agent slot 0 finals: (0, 0), (3, 4), (6, 8): pair distances 5, 10, 5 -> mean 20/3.
  // Agent slot 1 finals: (1, 1) three times: mean 0. Over both agents: 10/3.
  Prediction prediction = MakePrediction({0, 1}, 2, {0.2, 0.3, 0.5});
  SetMode(prediction, 0, 0, {{100, 0}, {0, 0}});
  SetMode(prediction, 1, 0, {{-100, 0}, {3, 4}});
  SetMode(prediction, 2, 0, {{0, 100}, {6, 8}});
  for (int m = 0; m < 3; ++m) SetMode(prediction, m, 1, {{7 * m, 0}, {1, 1}});
  const std::array<int, 2> both = {0, 1};
  EXPECT_NEAR(*FinalPositionDiversity(prediction, both), 10.0 / 3.0, 1e-12);
  const std::array<int, 1> first = {0};
  EXPECT_NEAR(*FinalPositionDiversity(prediction, first), 20.0 / 3.0, 1e-12);
}

TEST(FinalPositionDiversity, AbsentWithOneModeOrNoAgent) {
  const Prediction one_mode = MakePrediction({0}, 3, {1.0});
  const std::array<int, 1> slot = {0};
  EXPECT_FALSE(FinalPositionDiversity(one_mode, slot).has_value());
  const Prediction two_modes = MakePrediction({0}, 3, {0.5, 0.5});
  EXPECT_FALSE(FinalPositionDiversity(two_modes, {}).has_value());
  EXPECT_NEAR(*FinalPositionDiversity(two_modes, slot), 0.0, 1e-12);
}

}  // namespace
}  // namespace trajbench::metrics
