// Stationary-agent post-processing (thesis 5.3.8), applied to every model's prediction alike
// before scoring.
//
// For each agent and mode of a Prediction:
// - "Moves" is the straight-line displacement from the agent's last observed position (its last
//   valid history step) to its final predicted position. This is what the thesis' public code
//   measures (start to end of the predicted curve), and unlike the path length it does not count
//   the jitter that the correction is meant to remove. An agent-mode that moves less than
//   `min_displacement` (strictly, as the thesis text says; the public code uses <=) is frozen:
//   every step gets the last observed position and heading.
// - Otherwise the heading at each step follows the velocity direction, the finite difference of
//   consecutive predicted positions (the first step differences against the last observed
//   position, over the time between them); while the speed is below `min_speed` the heading is
//   held at the previous step's value (at the first step: the last observed heading).
// Agents with no valid history step are left unchanged and counted as skipped.
#ifndef TRAJBENCH_SERVER_METRICS_MARGINAL_STATIONARY_POSTPROCESS_H_
#define TRAJBENCH_SERVER_METRICS_MARGINAL_STATIONARY_POSTPROCESS_H_

#include "absl/status/statusor.h"
#include "datasets/scene/scene.h"
#include "server/metrics/core/prediction.h"
#include "server/metrics/core/scene_metrics.h"

namespace trajbench::metrics {

struct PostprocessOptions {
  double min_displacement = 1.0;  // metres
  double min_speed = 1.0;         // m/s
};

struct PostprocessReport {
  int agent_modes = 0;  // modes x agents of the prediction
  int frozen = 0;       // agent-modes that kept the last observed state
  int skipped = 0;      // agent-modes of agents without a valid history step (unchanged)
};

// Rewrites `prediction` in place. InvalidArgument (and `prediction` untouched) when the prediction
// does not fit `input` (ValidatePrediction with its own step count, probabilities not required to
// sum to 1), when dt is not finite and > 0, or when an agent's history arrays do not have
// num_history_steps rows.
absl::StatusOr<PostprocessReport> ApplyStationaryPostprocess(
    const scene::SceneInput& input, Prediction* prediction, const PostprocessOptions& options = {});

// Records the report in `metrics` as `postprocess.frozen_fraction` = frozen / agent_modes (a
// pooled ratio); nothing when there were no agent-modes.
void RecordPostprocess(const PostprocessReport& report, SceneMetrics* metrics);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_MARGINAL_STATIONARY_POSTPROCESS_H_
