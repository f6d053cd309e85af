// Diversity of a multi-modal prediction (thesis 5.4.1): for each agent, the mean over all
// unordered pairs of modes (samples) of the distance between their final predicted positions;
// then the mean over agents. Metres; probabilities play no part. It applies to any Prediction:
// a marginal one (one agent, K agent modes), a joint one (scene modes) or sim-agents rollouts.
#ifndef TRAJBENCH_SERVER_METRICS_MARGINAL_DIVERSITY_H_
#define TRAJBENCH_SERVER_METRICS_MARGINAL_DIVERSITY_H_

#include <optional>
#include <span>

#include "server/metrics/core/prediction.h"

namespace trajbench::metrics {

// The diversity over the prediction slots `agent_slots` (indices into prediction.agents, assumed
// in range and the prediction validated). Absent when there are fewer than 2 modes, no step or no
// agent slot.
std::optional<double> FinalPositionDiversity(const Prediction& prediction,
                                             std::span<const int> agent_slots);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_MARGINAL_DIVERSITY_H_
