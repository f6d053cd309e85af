#include "server/scoring/a2_forecast_prediction.h"

#include <cmath>
#include <string>
#include <unordered_map>

#include "absl/strings/str_cat.h"

namespace trajbench::scoring {
namespace {

constexpr double kMinHeadingStep = 0.01;  // metres

}  // namespace

absl::StatusOr<metrics::Prediction> PredictionFromA2Forecast(
    const scene::Scene& scene, const argoverse2::A2ScenarioForecast& forecast) {
  const scene::SceneInput& input = scene.input;
  std::unordered_map<std::string, int> agent_of_track;
  for (size_t i = 0; i < input.agents.size(); ++i) {
    agent_of_track.emplace(input.agents[i].native_id, static_cast<int>(i));
  }
  metrics::Prediction prediction;
  prediction.num_modes = static_cast<int>(forecast.probabilities.size());
  prediction.num_steps = scene.truth.num_future_steps;
  prediction.probabilities = forecast.probabilities;
  for (const argoverse2::A2TrackForecast& track : forecast.tracks) {
    auto it = agent_of_track.find(track.track_id);
    if (it == agent_of_track.end()) {
      return absl::InvalidArgumentError(absl::StrCat("scenario ", forecast.scenario_id, ": track ",
                                                     track.track_id, " is not in the scene"));
    }
    prediction.agents.push_back(it->second);
  }
  prediction.values.assign(static_cast<size_t>(prediction.num_modes) * prediction.agents.size() *
                               static_cast<size_t>(prediction.num_steps) *
                               metrics::kPredictionChannels,
                           0.0);
  for (size_t a = 0; a < forecast.tracks.size(); ++a) {
    const argoverse2::A2TrackForecast& track = forecast.tracks[a];
    const scene::AgentHistory& agent = input.agents[prediction.agents[a]];
    const int last = input.num_history_steps - 1;
    if (track.x.size() != forecast.probabilities.size() ||
        track.y.size() != forecast.probabilities.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat("scenario ", forecast.scenario_id, ": track ", track.track_id, " has ",
                       track.x.size(), " worlds, the scenario ", forecast.probabilities.size()));
    }
    for (int m = 0; m < prediction.num_modes; ++m) {
      if (static_cast<int>(track.x[m].size()) != prediction.num_steps ||
          track.y[m].size() != track.x[m].size()) {
        return absl::InvalidArgumentError(absl::StrCat(
            "scenario ", forecast.scenario_id, ": track ", track.track_id, " has ",
            track.x[m].size(), " steps, the scene's horizon is ", prediction.num_steps));
      }
      double previous_x = agent.positions(last, 0);
      double previous_y = agent.positions(last, 1);
      double heading = agent.headings(last);
      for (int t = 0; t < prediction.num_steps; ++t) {
        const double x = track.x[m][t];
        const double y = track.y[m][t];
        if (std::hypot(x - previous_x, y - previous_y) >= kMinHeadingStep) {
          heading = std::atan2(y - previous_y, x - previous_x);
          previous_x = x;
          previous_y = y;
        }
        const size_t base = prediction.Index(m, static_cast<int>(a), t);
        prediction.values[base] = x;
        prediction.values[base + 1] = y;
        prediction.values[base + 2] = heading;
      }
    }
  }
  return prediction;
}

}  // namespace trajbench::scoring
