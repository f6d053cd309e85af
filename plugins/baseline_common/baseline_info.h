// What every bundled baseline says about itself: rule-based (no learned parameters), version
// "1.0", stateless Predict and so thread-safe; only the name, tasks and mode count differ.
#ifndef TRAJBENCH_PLUGINS_BASELINE_COMMON_BASELINE_INFO_H_
#define TRAJBENCH_PLUGINS_BASELINE_COMMON_BASELINE_INFO_H_

#include <cstdint>

#include "trajbench/plugin.hpp"

namespace trajbench::baselines {

inline plugin::Info BaselineInfo(const char* name, uint32_t supported_tasks, int num_modes) {
  plugin::Info info;
  info.name = name;
  info.version = "1.0";
  info.parameter_count = 0;
  info.supported_tasks = supported_tasks;
  info.num_modes = num_modes;
  info.thread_safe = true;
  return info;
}

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_BASELINE_COMMON_BASELINE_INFO_H_
