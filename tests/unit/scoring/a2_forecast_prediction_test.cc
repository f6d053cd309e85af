#include "server/scoring/a2_forecast_prediction.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace trajbench::scoring {
namespace {

using ::testing::HasSubstr;

// Agents "AV" (index 0) and "42" (index 1), two history steps, the current one at (0, 0) with
// heading pi / 2 for both; a horizon of 3 steps.
scene::Scene TwoAgents() {
  scene::Scene scene;
  scene.input.scene_id = "s";
  scene.input.num_history_steps = 2;
  scene.input.current_step = 1;
  for (const char* id : {"AV", "42"}) {
    scene::AgentHistory agent;
    agent.native_id = id;
    agent.positions = scene::StepPoints::Zero(2, 2);
    agent.velocities = scene::StepPoints::Zero(2, 2);
    agent.headings = Eigen::VectorXd::Constant(2, std::numbers::pi / 2);
    agent.valid = scene::StepMask::Constant(2, true);
    scene.input.agents.push_back(agent);
  }
  scene.truth.num_future_steps = 3;
  return scene;
}

TEST(PredictionFromA2Forecast, MatchesTracksAndDerivesHeadingsFromMotion) {
  argoverse2::A2ScenarioForecast forecast;
  forecast.scenario_id = "s";
  forecast.probabilities = {0.4, 0.6};
  // World 0 of track 42: east 1 m, then 0.5 cm (heading held), then north-east.
  // World 1: no motion at all (the current heading pi / 2 is kept).
  forecast.tracks.push_back(argoverse2::A2TrackForecast{
      "42", {{1.0, 1.005, 2.0}, {0, 0, 0}}, {{0.0, 0.0, 1.0}, {0, 0, 0}}});
  auto prediction = PredictionFromA2Forecast(TwoAgents(), forecast);
  ASSERT_TRUE(prediction.ok()) << prediction.status();
  EXPECT_EQ(prediction->agents, std::vector<int>{1});
  EXPECT_EQ(prediction->num_modes, 2);
  EXPECT_EQ(prediction->num_steps, 3);
  EXPECT_EQ(prediction->probabilities, (std::vector<double>{0.4, 0.6}));
  EXPECT_DOUBLE_EQ(prediction->x(0, 0, 1), 1.005);
  EXPECT_DOUBLE_EQ(prediction->y(0, 0, 2), 1.0);
  EXPECT_DOUBLE_EQ(prediction->heading(0, 0, 0), 0.0);
  EXPECT_DOUBLE_EQ(prediction->heading(0, 0, 1), 0.0);
  // From (1, 0) (the last position that set a heading) to (2, 1): 45 degrees.
  EXPECT_DOUBLE_EQ(prediction->heading(0, 0, 2), std::numbers::pi / 4);
  for (int t = 0; t < 3; ++t) EXPECT_DOUBLE_EQ(prediction->heading(1, 0, t), std::numbers::pi / 2);
}

TEST(PredictionFromA2Forecast, NamesAnUnknownTrackAndAWrongHorizon) {
  argoverse2::A2ScenarioForecast forecast;
  forecast.scenario_id = "s";
  forecast.probabilities = {1.0};
  forecast.tracks.push_back(argoverse2::A2TrackForecast{"7", {{1, 2, 3}}, {{1, 2, 3}}});
  EXPECT_THAT(PredictionFromA2Forecast(TwoAgents(), forecast).status().message(),
              HasSubstr("scenario s: track 7 is not in the scene"));
  forecast.tracks[0] = argoverse2::A2TrackForecast{"AV", {{1, 2}}, {{1, 2}}};
  EXPECT_THAT(PredictionFromA2Forecast(TwoAgents(), forecast).status().message(),
              HasSubstr("track AV has 2 steps, the scene's horizon is 3"));
}

}  // namespace
}  // namespace trajbench::scoring
