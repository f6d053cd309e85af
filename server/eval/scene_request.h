// What the runner does to one scene before it reaches the predictor: cut its truth to the
// evaluated horizon, and build the PredictRequest from the SceneInput (plus, for a joint scene,
// a check against SceneTruth that the requested agents cover the evaluated ones).
//
// Output agents per task:
// - marginal: input.target_agents (the protocol keeps one target); with none, the first evaluated
//   agent; with neither, InvalidArgument.
// - joint: input.target_agents, which must contain every truth.evaluated_agents entry;
//   InvalidArgument naming the scene and the first evaluated agent (index and id) missing.
// - sim agents: every agent valid at the current step (history row num_history_steps - 1), in
//   agent order; num_modes is the rollout count.
// Seed: options_seed XOR the 64-bit FNV-1a hash of the scene id, so that every scene gets its own
// reproducible stream whatever the thread that runs it.
#ifndef TRAJBENCH_SERVER_EVAL_SCENE_REQUEST_H_
#define TRAJBENCH_SERVER_EVAL_SCENE_REQUEST_H_

#include <cstdint>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/homogenize/task.h"
#include "datasets/scene/scene.h"
#include "server/predictor/predictor.h"

namespace trajbench::eval {

// 64-bit FNV-1a (offset basis 14695981039346656037, prime 1099511628211).
uint64_t SceneIdHash(std::string_view scene_id);

// Keeps the first `horizon_steps` future steps of every agent (and of the traffic-light states).
// InvalidArgument when horizon_steps < 1 or exceeds truth.num_future_steps (naming both).
absl::Status TruncateHorizon(int horizon_steps, scene::Scene* scene);

struct RequestCounts {
  int num_modes = 6;
  int num_rollouts = 32;
  uint64_t seed = 0;
};

absl::StatusOr<predictor::PredictRequest> BuildPredictRequest(const scene::Scene& scene,
                                                              homogenize::Task task,
                                                              const RequestCounts& counts);

}  // namespace trajbench::eval

#endif  // TRAJBENCH_SERVER_EVAL_SCENE_REQUEST_H_
