// The shape checks a scorer makes before it reads a scene's truth, so that a malformed scene gives
// an error instead of an out-of-range read. ValidateScene checks much more (and costs more); the
// scorers here assume the loader ran it and check only what they index.
#ifndef TRAJBENCH_SERVER_METRICS_MARGINAL_TRUTH_CHECKS_H_
#define TRAJBENCH_SERVER_METRICS_MARGINAL_TRUTH_CHECKS_H_

#include <span>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/scene/scene.h"
#include "server/metrics/core/prediction.h"

namespace trajbench::metrics {

// InvalidArgument unless truth.agents is parallel to input.agents, num_future_steps >= 1 and every
// agent of `agents` is in range with positions and valid of num_future_steps rows.
absl::Status CheckTruthShapes(const scene::Scene& scene, std::span<const int> agents);

// The position of scene agent `agent` in prediction.agents; InvalidArgument naming the scene and
// the agent when it is not there.
absl::StatusOr<int> PredictionSlot(const scene::SceneInput& input, const Prediction& prediction,
                                   int agent);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_MARGINAL_TRUTH_CHECKS_H_
