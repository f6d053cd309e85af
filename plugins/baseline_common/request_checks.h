// Checks every baseline runs before predicting: the task is one the plugin serves, the request's
// shape is usable (horizon >= 1, finite dt > 0, modes >= 1, output agents inside the scene), the
// view's agent and map arrays are present and the host buffer matches the request. Throws
// plugin::Error (TRAJBENCH_UNSUPPORTED for a task the plugin does not serve,
// TRAJBENCH_INVALID_ARGUMENT otherwise) with a message naming the plugin and the scene. Zero
// output agents is a valid request: the plugin then writes only its mode probabilities.
#ifndef TRAJBENCH_PLUGINS_BASELINE_COMMON_REQUEST_CHECKS_H_
#define TRAJBENCH_PLUGINS_BASELINE_COMMON_REQUEST_CHECKS_H_

#include <cstdint>
#include <string>

#include "trajbench/plugin.hpp"

namespace trajbench::baselines {

// The TRAJBENCH_TASK_* name of `task` ("marginal", "joint", "sim-agents", or the number).
std::string TaskName(uint32_t task);

void CheckRequest(const std::string& plugin_name, uint32_t supported_tasks,
                  const plugin::Scene& scene, const plugin::Request& request,
                  const plugin::Output& output);

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_BASELINE_COMMON_REQUEST_CHECKS_H_
