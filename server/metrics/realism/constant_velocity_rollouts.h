// The constant-velocity rollouts of a log: every object continues from its current-step position
// with the velocity of its last two logged steps (current and previous, both valid; otherwise it
// stays where it is), keeping its current heading and z. All rollouts are equal. The C500 subset
// (thesis: the 500 scenes where this prediction has the lowest realism meta metric) is chosen
// from the realism of these rollouts.
#ifndef TRAJBENCH_SERVER_METRICS_REALISM_CONSTANT_VELOCITY_ROLLOUTS_H_
#define TRAJBENCH_SERVER_METRICS_REALISM_CONSTANT_VELOCITY_ROLLOUTS_H_

#include "server/metrics/sim_agents/sim_agents_log.h"

namespace trajbench::metrics {

inline constexpr int kSimAgentsRollouts = 32;

SimAgentsRollouts ConstantVelocityRollouts(const SimAgentsLog& log,
                                           int num_rollouts = kSimAgentsRollouts);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_REALISM_CONSTANT_VELOCITY_ROLLOUTS_H_
