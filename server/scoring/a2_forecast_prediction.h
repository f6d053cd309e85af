// The Prediction (server/metrics/core/prediction.h) of one A2 submission scenario over the
// homogenized scene of its ground truth (datasets/homogenize, horizon 60 steps = the submission's
// positions): agents matched by native track id, worlds = modes with the world probabilities.
// A2 forecasts carry no heading: a step's heading is the direction from the last position that set
// one (at first the agent's current position) once the forecast has moved 1 cm or more from it;
// before that the heading is held (an agent that never moves keeps its current heading).
// InvalidArgument naming the scenario and track when a track is not in the scene or the number of
// steps differs from the scene's horizon.
#ifndef TRAJBENCH_SERVER_SCORING_A2_FORECAST_PREDICTION_H_
#define TRAJBENCH_SERVER_SCORING_A2_FORECAST_PREDICTION_H_

#include "absl/status/statusor.h"
#include "datasets/argoverse2/a2_submission.h"
#include "datasets/scene/scene.h"
#include "server/metrics/core/prediction.h"

namespace trajbench::scoring {

absl::StatusOr<metrics::Prediction> PredictionFromA2Forecast(
    const scene::Scene& scene, const argoverse2::A2ScenarioForecast& forecast);

}  // namespace trajbench::scoring

#endif  // TRAJBENCH_SERVER_SCORING_A2_FORECAST_PREDICTION_H_
