// Predictor: what the evaluation runner (server/eval) asks a model for, whatever runs it — a plugin
// in this process or in a sandboxed worker (server/plugin_host), or a remote client.
//
// Predict receives only a SceneInput (never SceneTruth) and a PredictRequest, and returns a
// Prediction (server/metrics/core) of request.num_modes modes at most (marginal, joint) or exactly
// (sim agents), of exactly request.output_agents in that order, over request.horizon_steps steps,
// already checked by the implementation: finite values, the promised shape, probabilities summing
// to 1 (sim agents: equal probabilities set by the implementation).
//
// Predict is safe to call from several threads at once (an implementation serialises or pools as
// the model requires). A failed prediction is a Status whose code says what happened and whose
// message names the scene id and what was wrong:
// - kInvalidArgument: the model returned a bad output (shape, NaN / inf, probabilities);
// - kDeadlineExceeded: the model took longer than the per-scene deadline;
// - kResourceExhausted: the model ran out of memory or CPU time;
// - kAborted: the model's process died (the message names the signal or exit status);
// - kUnimplemented: the model does not serve this task, horizon or mode count;
// - kInternal / kUnknown: the model reported an error of its own;
// - kUnavailable: the predictor can no longer serve (e.g. too many worker restarts): the runner
//   stops, whatever its failure policy.
#ifndef TRAJBENCH_SERVER_PREDICTOR_PREDICTOR_H_
#define TRAJBENCH_SERVER_PREDICTOR_PREDICTOR_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/homogenize/task.h"
#include "datasets/scene/scene.h"
#include "server/metrics/core/prediction.h"

namespace trajbench::predictor {

struct PredictorInfo {
  std::string name;
  std::string version;
  int64_t parameter_count = 0;
  bool marginal = false;  // supported tasks
  bool joint = false;
  bool sim_agents = false;
  int num_modes = 1;  // modes it produces for marginal / joint
  bool thread_safe = false;
  std::string isolation;  // "inprocess", "process" or "remote"

  bool Supports(homogenize::Task task) const {
    switch (task) {
      case homogenize::Task::kMarginal:
        return marginal;
      case homogenize::Task::kJoint:
        return joint;
      case homogenize::Task::kSimAgents:
        return sim_agents;
    }
    return false;
  }
};

struct PredictRequest {
  homogenize::Task task = homogenize::Task::kMarginal;
  int horizon_steps = 0;
  double dt = 0.1;
  int num_modes = 6;               // modes, or rollouts for sim agents
  std::vector<int> output_agents;  // SceneInput agent indices, in output order
  uint64_t seed = 0;
};

class Predictor {
 public:
  virtual ~Predictor() = default;
  virtual const PredictorInfo& info() const = 0;
  virtual absl::StatusOr<metrics::Prediction> Predict(const scene::SceneInput& input,
                                                      const PredictRequest& request) = 0;
};

}  // namespace trajbench::predictor

#endif  // TRAJBENCH_SERVER_PREDICTOR_PREDICTOR_H_
