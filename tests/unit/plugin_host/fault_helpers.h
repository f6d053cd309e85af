// Helpers for the plugin host tests that run the fault plugin (plugins/fault): options for a
// mode, a marginal request for agent 0 and the expected constant-velocity value.
#ifndef TRAJBENCH_TESTS_UNIT_PLUGIN_HOST_FAULT_HELPERS_H_
#define TRAJBENCH_TESTS_UNIT_PLUGIN_HOST_FAULT_HELPERS_H_

#include <string>

#include "absl/strings/str_cat.h"
#include "server/plugin_host/plugin_host.h"

namespace trajbench::plugin_host {

inline PluginHostOptions FaultOptions(Isolation isolation, const std::string& mode,
                                      int at_scene = 0, int sleep_ms = 0) {
  PluginHostOptions options;
  options.library_path = TRAJBENCH_FAULT_PLUGIN_PATH;
  options.worker_path = TRAJBENCH_PLUGIN_WORKER_PATH;
  options.isolation = isolation;
  options.config_json = absl::StrCat(R"({"mode": ")", mode, R"(", "at_scene": )", at_scene,
                                     R"(, "sleep_ms": )", sleep_ms, "}");
  options.deadline = absl::Seconds(5);
  options.max_restarts = 4;
  return options;
}

inline predictor::PredictRequest MarginalRequest() {
  predictor::PredictRequest request;
  request.task = homogenize::Task::kMarginal;
  request.horizon_steps = 3;
  request.dt = 0.1;
  request.num_modes = 6;
  request.output_agents = {0};
  return request;
}

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_TESTS_UNIT_PLUGIN_HOST_FAULT_HELPERS_H_
