// Builders of the Sim Agents inputs from the data layer: the log from a RawScene (the native
// protocol) or from a homogenized Scene, and the rollouts from a Waymo submission or from a
// Prediction.
#ifndef TRAJBENCH_SERVER_METRICS_REALISM_SIM_AGENTS_INPUTS_H_
#define TRAJBENCH_SERVER_METRICS_REALISM_SIM_AGENTS_INPUTS_H_

#include "absl/status/statusor.h"
#include "datasets/scene/raw_scene.h"
#include "datasets/scene/scene.h"
#include "datasets/waymo/sim_agents_submission.h"
#include "server/metrics/core/prediction.h"
#include "server/metrics/sim_agents/sim_agents_log.h"

namespace trajbench::metrics {

// Native protocol. Simulated objects: every track valid at `current_step`, in track order;
// evaluated: the ego (WO sdc) and the tracks to predict (WO tracks_to_predict; A2 scored and focal
// tracks). Boxes: the current-step sizes (A2: the per-type defaults). Road edges: WO road edges;
// A2 the boundary of the union of the drivable areas. Signal lanes: WO surface-street lanes,
// signal states sliced / padded (with steps of no signal) to num_steps(); a signal without a stop
// point keeps (0, 0, 0). An ego or scored track invalid at the current step is not simulated and
// so not evaluated. dt is the reference's fixed 0.1 s for 10 Hz timestamps (mean spacing within
// 1 ms of it), else the mean spacing over the log's steps. InvalidArgument when the
// scene is shorter than current_step + 1 + num_future_steps (naming both) or has no road edge.
absl::StatusOr<SimAgentsLog> SimAgentsLogFromRawScene(const scene::RawScene& raw, int current_step,
                                                      int num_future_steps);

// Homogenized protocol: history rows then future rows (current step = num_history_steps - 1 in
// the log's own numbering), z = 0 everywhere, boxes and evaluation map from SceneTruth; simulated
// objects are the agents valid at the current step, evaluated ones SceneTruth::evaluated_agents
// (those among them). InvalidArgument when ValidateScene fails or there is no road edge.
absl::StatusOr<SimAgentsLog> SimAgentsLogFromScene(const scene::Scene& scene);

// The rollouts of one SimAgentsScenarioRollouts, matched to the log's objects by id:
// InvalidArgument when an object is missing or extra, a trajectory has the wrong length, or a value
// is not finite (naming the scenario, rollout, object id and step).
absl::StatusOr<SimAgentsRollouts> RolloutsFromSubmission(
    const waymo::SimAgentsScenarioRollouts& submission, const SimAgentsLog& log);

// The rollouts of a Prediction over the scene the log was built from (modes = rollouts; z = 0).
absl::StatusOr<SimAgentsRollouts> RolloutsFromPrediction(const scene::SceneInput& input,
                                                         const Prediction& prediction,
                                                         const SimAgentsLog& log);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_REALISM_SIM_AGENTS_INPUTS_H_
