// The sim_sampler baseline (sim agents only). For request.num_modes rollouts of every output
// agent:
// - Per agent, once: candidate lane paths (baseline_common/candidate_paths.h, up to kMaxPaths)
//   with probabilities = softmax of their plausibility.
// - Per rollout and agent, from its own RandomStream (deterministic): request.seed is used as
//   given (the host's seed already differs per scene), rollout r's seed is DeriveSeed(seed, r)
//   and the agent in slot k draws from DeriveSeed(rollout seed, k), so one agent's draws never
//   shift another's. Each agent draws: a path by probability, a speed factor
//   1 + speed_factor_sigma N(0, 1) clamped to [0.5, 1.5], and a lateral offset
//   lateral_sigma N(0, 1) that the agent drifts to as its initial offset decays. Agents without a
//   path (pedestrians, off-map, static, ...) move at constant velocity scaled by the speed factor,
//   direction turned by heading_sigma N(0, 1).
// - All agents advance together step by step: the desired speed follows the damped speed profile
//   (baseline_common/path_motion.h) with speed recovery limited to kMaxRecoveryAcceleration; an
//   agent whose path ahead holds another agent (in front of it, within kLateralBand of its line of
//   motion) advances at most to that agent's longitudinal distance minus the safe gap of its type
//   (collision-aware; it stops when already closer). Every agent checks the others' positions at
//   the start of the step (so the slot order does not matter), looking only at those whose x is
//   within its reach (positions sorted by x per step). More than 4,096 output agents throws
//   plugin::Error(TRAJBENCH_UNSUPPORTED); zero output agents gives the requested rollouts' equal
//   probabilities and no trajectories.
// - Heading = direction of motion, held while the step's speed is below 0.5 m/s.
// - A rollout of an agent holding any non-finite value (overflow from huge finite inputs) is
//   replaced by the agent's last known pose at every step (baseline_common/finite_output.h).
// Config: {"speed_factor_sigma": (default 0.1), "lateral_sigma": m (default 0.3),
// "heading_sigma": rad (default 0.1)}. Stateless: thread safe.
#ifndef TRAJBENCH_PLUGINS_SIM_SAMPLER_SIM_SAMPLER_PREDICTOR_H_
#define TRAJBENCH_PLUGINS_SIM_SAMPLER_SIM_SAMPLER_PREDICTOR_H_

#include <string>

#include "trajbench/plugin.hpp"

namespace trajbench::baselines {

class SimSamplerPredictor : public plugin::Predictor {
 public:
  explicit SimSamplerPredictor(const std::string& config_json);

  plugin::Info Describe() const override;
  void Predict(const plugin::Scene& scene, const plugin::Request& request,
               plugin::Output& output) override;

 private:
  double speed_factor_sigma_ = 0.1;
  double lateral_sigma_ = 0.3;
  double heading_sigma_ = 0.1;
};

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_SIM_SAMPLER_SIM_SAMPLER_PREDICTOR_H_
