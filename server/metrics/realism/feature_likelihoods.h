// Scene likelihoods of the Sim Agents features (reference/waymo.md section 4), from the logged
// and the simulated feature arrays of the evaluated agents.
//
// Layouts as in sim_agents/trajectory_features.h: R rollouts, E evaluated agents, T future
// steps; simulated values at (r * E + e) * T + t, logged values and masks at e * T + t, per-agent
// values at e and per-(rollout, agent) values at r * E + e.
//
// Time series: with independent_timesteps one histogram per agent over its R x T simulated
// samples (otherwise one per (agent, step) over its R samples), the logged value scored at every
// masked cell; likelihood = exp(mean log p over the masked cells of the scene). Scenario level:
// one Bernoulli estimator per agent over its R simulated flags, scored at the logged flag;
// likelihood = exp(mean log p over the masked agents). An empty mean (no masked cell or agent) is
// 0 / 0 as in the reference, so the likelihood is NaN. The means are accumulated in double and
// rounded to float32; everything else is float32 as in the reference.
#ifndef TRAJBENCH_SERVER_METRICS_REALISM_FEATURE_LIKELIHOODS_H_
#define TRAJBENCH_SERVER_METRICS_REALISM_FEATURE_LIKELIHOODS_H_

#include <cstdint>
#include <vector>

#include "server/metrics/realism/realism_config.h"

namespace trajbench::metrics {

struct FeatureShape {
  int num_rollouts = 0;
  int num_evaluated = 0;
  int num_steps = 0;
};

float TimeSeriesLikelihood(const HistogramEstimator& histogram, bool nan_samples_in_last_bin,
                           const std::vector<float>& log_values,
                           const std::vector<float>& sim_values, const std::vector<uint8_t>& mask,
                           const FeatureShape& shape);

// Per (rollout, agent) of `flags` (R x E x T; R = shape.num_rollouts): whether a flag is set at a
// step where `mask` (E x T) is set.
std::vector<uint8_t> AnyOverMaskedSteps(const std::vector<uint8_t>& flags,
                                        const std::vector<uint8_t>& mask,
                                        const FeatureShape& shape);

float ScenarioLevelLikelihood(const BernoulliEstimator& bernoulli,
                              const std::vector<uint8_t>& log_flags,
                              const std::vector<uint8_t>& sim_flags,
                              const std::vector<uint8_t>& agent_mask, const FeatureShape& shape);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_REALISM_FEATURE_LIKELIHOODS_H_
