#include "plugins/constant_velocity/constant_velocity_predictor.h"

#include "plugins/baseline_common/agent_state.h"
#include "plugins/baseline_common/baseline_info.h"
#include "plugins/baseline_common/config.h"
#include "plugins/baseline_common/finite_output.h"
#include "plugins/baseline_common/request_checks.h"

namespace trajbench::baselines {
namespace {

constexpr char kName[] = "constant_velocity";
constexpr uint32_t kTasks =
    TRAJBENCH_TASK_MARGINAL | TRAJBENCH_TASK_JOINT | TRAJBENCH_TASK_SIM_AGENTS;

}  // namespace

ConstantVelocityPredictor::ConstantVelocityPredictor(const std::string& config_json) {
  ParseConfig(kName, config_json, {});
}

plugin::Info ConstantVelocityPredictor::Describe() const { return BaselineInfo(kName, kTasks, 1); }

void ConstantVelocityPredictor::Predict(const plugin::Scene& scene, const plugin::Request& request,
                                        plugin::Output& output) {
  CheckRequest(kName, kTasks, scene, request, output);
  const bool sim_agents = request.task() == TRAJBENCH_TASK_SIM_AGENTS;
  const int num_modes = sim_agents ? request.num_modes() : 1;
  output.SetNumModes(num_modes);
  const auto agents = request.output_agents();
  for (size_t slot = 0; slot < agents.size(); ++slot) {
    const AgentState state = CurrentState(scene, agents[slot]);
    for (int step = 0; step < request.horizon_steps(); ++step) {
      const Eigen::Vector2d position = state.ConstantVelocityPosition((step + 1) * request.dt());
      for (int mode = 0; mode < num_modes; ++mode) {
        output.Set(mode, static_cast<int>(slot), step, position.x(), position.y(), state.heading);
      }
    }
    HoldWhereNotFinite(output, static_cast<int>(slot), state.position, state.heading);
  }
  for (int mode = 0; mode < num_modes; ++mode) output.SetProbability(mode, 1.0 / num_modes);
}

}  // namespace trajbench::baselines

TRAJBENCH_EXPORT_PLUGIN(trajbench::baselines::ConstantVelocityPredictor)
