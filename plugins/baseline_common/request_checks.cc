#include "plugins/baseline_common/request_checks.h"

#include <cmath>

namespace trajbench::baselines {
namespace {

[[noreturn]] void Fail(trajbench_status code, const std::string& plugin_name,
                       const plugin::Scene& scene, const std::string& what) {
  throw plugin::Error(code, plugin_name + ": scene " + std::string(scene.id()) + ": " + what);
}

}  // namespace

std::string TaskName(uint32_t task) {
  switch (task) {
    case TRAJBENCH_TASK_MARGINAL:
      return "marginal";
    case TRAJBENCH_TASK_JOINT:
      return "joint";
    case TRAJBENCH_TASK_SIM_AGENTS:
      return "sim-agents";
    default:
      return "task " + std::to_string(task);
  }
}

void CheckRequest(const std::string& plugin_name, uint32_t supported_tasks,
                  const plugin::Scene& scene, const plugin::Request& request,
                  const plugin::Output& output) {
  const uint32_t task = request.task();
  const bool single_bit = task != 0 && (task & (task - 1)) == 0;
  if (!single_bit || (task & supported_tasks) == 0) {
    Fail(TRAJBENCH_UNSUPPORTED, plugin_name, scene, TaskName(task) + " is not supported");
  }
  if (request.horizon_steps() < 1) {
    Fail(TRAJBENCH_INVALID_ARGUMENT, plugin_name, scene,
         "horizon_steps " + std::to_string(request.horizon_steps()) + " < 1");
  }
  if (!std::isfinite(request.dt()) || request.dt() <= 0.0) {
    Fail(TRAJBENCH_INVALID_ARGUMENT, plugin_name, scene, "request dt must be finite and > 0");
  }
  if (request.num_modes() < 1) {
    Fail(TRAJBENCH_INVALID_ARGUMENT, plugin_name, scene,
         "num_modes " + std::to_string(request.num_modes()) + " < 1");
  }
  if (scene.num_history_steps() < 1) {
    Fail(TRAJBENCH_INVALID_ARGUMENT, plugin_name, scene, "num_history_steps < 1");
  }
  const trajbench_scene_input& view = scene.raw();
  if (view.num_agents < 0 ||
      (view.num_agents > 0 &&
       (view.positions == nullptr || view.velocities == nullptr || view.headings == nullptr ||
        view.valid == nullptr || view.agent_types == nullptr || view.agent_ids == nullptr))) {
    Fail(TRAJBENCH_INVALID_ARGUMENT, plugin_name, scene, "agent arrays missing from the view");
  }
  if (view.num_map_elements < 0 ||
      (view.num_map_elements > 0 &&
       (view.map_types == nullptr || view.map_point_offsets == nullptr))) {
    Fail(TRAJBENCH_INVALID_ARGUMENT, plugin_name, scene, "map arrays missing from the view");
  }
  if (request.raw().num_output_agents > 0 && request.raw().output_agents == nullptr) {
    Fail(TRAJBENCH_INVALID_ARGUMENT, plugin_name, scene, "output_agents is NULL");
  }
  const auto agents = request.output_agents();
  for (size_t slot = 0; slot < agents.size(); ++slot) {
    if (agents[slot] < 0 || agents[slot] >= scene.num_agents()) {
      Fail(TRAJBENCH_INVALID_ARGUMENT, plugin_name, scene,
           "output slot " + std::to_string(slot) + " names agent index " +
               std::to_string(agents[slot]) + " outside [0, " + std::to_string(scene.num_agents()) +
               ")");
    }
  }
  if (output.num_agents() != static_cast<int>(agents.size()) ||
      output.num_steps() != request.horizon_steps() || output.mode_capacity() < 1) {
    Fail(TRAJBENCH_INVALID_ARGUMENT, plugin_name, scene,
         "output buffer capacity (modes " + std::to_string(output.mode_capacity()) + ", agents " +
             std::to_string(output.num_agents()) + ", steps " + std::to_string(output.num_steps()) +
             ") does not match the request");
  }
  if (task == TRAJBENCH_TASK_SIM_AGENTS && output.mode_capacity() < request.num_modes()) {
    Fail(TRAJBENCH_INVALID_ARGUMENT, plugin_name, scene,
         "mode capacity " + std::to_string(output.mode_capacity()) + " < " +
             std::to_string(request.num_modes()) + " rollouts requested");
  }
}

}  // namespace trajbench::baselines
