// Average displacement error of Sim Agents rollouts (reference/waymo.md section 4, quirk 3): per
// (rollout, evaluated object) the sum of the 3D error over the future steps where the log is
// valid, divided by the number of log-valid steps over the whole log (history and current step
// included, where the rollout equals the log and the error is 0). float32 errors as in the
// reference; sums accumulated in double.
#ifndef TRAJBENCH_SERVER_METRICS_REALISM_DISPLACEMENT_ERROR_H_
#define TRAJBENCH_SERVER_METRICS_REALISM_DISPLACEMENT_ERROR_H_

#include "absl/status/statusor.h"
#include "server/metrics/sim_agents/sim_agents_log.h"

namespace trajbench::metrics {

struct DisplacementErrors {
  // Mean over rollouts and evaluated objects.
  float average = 0.0f;
  // Minimum over rollouts of the mean over evaluated objects (a joint minimum).
  float min_average = 0.0f;
};

// The evaluated objects are the log's objects flagged `evaluated`. InvalidArgument as
// ValidateRolloutsMatchLog, or when no object is evaluated.
absl::StatusOr<DisplacementErrors> ComputeDisplacementErrors(const SimAgentsLog& log,
                                                             const SimAgentsRollouts& rollouts);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_REALISM_DISPLACEMENT_ERROR_H_
