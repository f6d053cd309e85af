// Opening a predictor plugin (plugins/sdk/trajbench/plugin.h) as a predictor::Predictor.
//
// Two isolations:
// - kInProcess ("inprocess"): the library is loaded into this process. `instances` plugin
//   instances serve Predict calls in parallel (one shared instance when the plugin reports
//   thread_safe). The per-scene deadline is NOT enforced and a plugin that crashes, aborts or
//   hangs takes the whole host with it: use it for trusted plugins and for measurements.
// - kProcess ("process", the default): one sandboxed worker process (trajbench-plugin-worker) per
//   instance, see process_predictor.h. A crash, hang or memory exhaustion fails only that scene;
//   the worker is restarted on the next call, at most max_restarts times over the predictor's
//   life, after which every call returns Unavailable (only the host decides that: no code a
//   worker sends becomes Unavailable).
//
// OpenPlugin fails cleanly, with the reason (for process isolation the worker's reason, e.g. the
// ABI handshake refusal) in the message.
#ifndef TRAJBENCH_SERVER_PLUGIN_HOST_PLUGIN_HOST_H_
#define TRAJBENCH_SERVER_PLUGIN_HOST_PLUGIN_HOST_H_

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "server/predictor/predictor.h"

namespace trajbench::plugin_host {

enum class Isolation { kInProcess, kProcess };

// "inprocess" or "process"; InvalidArgument naming the string otherwise.
absl::StatusOr<Isolation> ParseIsolation(std::string_view name);

struct PluginHostOptions {
  std::string library_path;
  std::string config_json = "{}";
  Isolation isolation = Isolation::kProcess;
  int instances = 1;  // parallel instances / worker processes
  // Per scene, process isolation only (in-process calls are not interrupted).
  absl::Duration deadline = absl::Seconds(10);
  int64_t address_space_bytes = 8LL << 30;  // RLIMIT_AS per worker
  // CPU seconds per scene (and for loading the plugin), process isolation only: the worker's soft
  // RLIMIT_CPU is raised before each scene to its CPU time so far plus this budget (SIGXCPU ->
  // ResourceExhausted). A plugin can raise its own soft limit: the deadline stays the bound.
  double cpu_seconds = 3600;
  int max_restarts = 16;
  // Empty: $TRAJBENCH_PLUGIN_WORKER, else trajbench-plugin-worker next to /proc/self/exe, else in
  // ../bin/ of it.
  std::string worker_path;
};

struct PluginHostStats {
  int restarts = 0;  // worker processes restarted after a death or a deadline kill
};

class PluginPredictor : public predictor::Predictor {
 public:
  virtual PluginHostStats stats() const = 0;
};

absl::StatusOr<std::unique_ptr<PluginPredictor>> OpenPluginPredictor(
    const PluginHostOptions& options);

absl::StatusOr<std::unique_ptr<predictor::Predictor>> OpenPlugin(const PluginHostOptions& options);

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_SERVER_PLUGIN_HOST_PLUGIN_HOST_H_
