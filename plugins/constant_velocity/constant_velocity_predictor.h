// The constant_velocity baseline: every output agent keeps the velocity and heading of its last
// valid step (see baseline_common/agent_state.h for how velocity is chosen when the view's is
// missing). Marginal and joint: one mode with probability 1 whatever the request asks (K copies
// would add nothing). Sim agents: the requested number of rollouts, all identical. An agent whose
// extrapolation overflows (huge finite inputs) holds its last known pose at every step instead
// (baseline_common/finite_output.h). Config: {} (no keys). Stateless, so thread safe.
#ifndef TRAJBENCH_PLUGINS_CONSTANT_VELOCITY_CONSTANT_VELOCITY_PREDICTOR_H_
#define TRAJBENCH_PLUGINS_CONSTANT_VELOCITY_CONSTANT_VELOCITY_PREDICTOR_H_

#include <string>

#include "trajbench/plugin.hpp"

namespace trajbench::baselines {

class ConstantVelocityPredictor : public plugin::Predictor {
 public:
  explicit ConstantVelocityPredictor(const std::string& config_json);

  plugin::Info Describe() const override;
  void Predict(const plugin::Scene& scene, const plugin::Request& request,
               plugin::Output& output) override;
};

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_CONSTANT_VELOCITY_CONSTANT_VELOCITY_PREDICTOR_H_
