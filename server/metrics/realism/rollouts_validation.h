// Shape and value checks of a log and its rollouts before the Sim Agents realism score reads them.
#ifndef TRAJBENCH_SERVER_METRICS_REALISM_ROLLOUTS_VALIDATION_H_
#define TRAJBENCH_SERVER_METRICS_REALISM_ROLLOUTS_VALIDATION_H_

#include "absl/status/status.h"
#include "server/metrics/sim_agents/sim_agents_log.h"

namespace trajbench::metrics {

// InvalidArgument, naming the scenario (and the object id, rollout and step where one is at
// fault), unless: the log has current_step >= 0, num_future_steps >= 1, a finite dt > 0 and
// every object has num_steps() entries in each array; the rollouts have num_rollouts >= 1, the
// log's object count and future steps, arrays of num_rollouts x num_objects x num_future_steps
// values, and every value finite.
absl::Status ValidateRolloutsMatchLog(const SimAgentsLog& log, const SimAgentsRollouts& rollouts);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_REALISM_ROLLOUTS_VALIDATION_H_
