// The process isolation (plugin_host.h, Isolation::kProcess): `instances` sandboxed worker
// processes (worker_process.h), each serving one call at a time; Predict waits (mutex + condition
// variable) for a free one. A worker that died or was killed at its deadline is restarted by the
// next Predict that picks its slot; each restart counts. A restart that fails fails that scene
// (Aborted); once max_restarts restarts have been made the next one is refused and every call
// from then on returns Unavailable. No exception leaves Predict (std::bad_alloc ->
// ResourceExhausted, any other -> Internal) and a slot always returns to the pool.
#ifndef TRAJBENCH_SERVER_PLUGIN_HOST_PROCESS_PREDICTOR_H_
#define TRAJBENCH_SERVER_PLUGIN_HOST_PROCESS_PREDICTOR_H_

#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <vector>

#include "absl/status/statusor.h"
#include "server/plugin_host/plugin_host.h"
#include "server/plugin_host/spawn_thread.h"
#include "server/plugin_host/worker_process.h"

namespace trajbench::plugin_host {

class ProcessPredictor : public PluginPredictor {
 public:
  // `worker_path` already resolved.
  static absl::StatusOr<std::unique_ptr<ProcessPredictor>> Open(const PluginHostOptions& options,
                                                                const std::string& worker_path);

  const predictor::PredictorInfo& info() const override { return info_; }
  absl::StatusOr<metrics::Prediction> Predict(const scene::SceneInput& input,
                                              const predictor::PredictRequest& request) override;
  PluginHostStats stats() const override;

 private:
  ProcessPredictor() = default;

  // Puts `slot` back into free_ and wakes one waiting call when destroyed; when destroyed by an
  // exception, first ends the slot's worker (its state is unknown), to be restarted.
  class SlotReturn {
   public:
    SlotReturn(ProcessPredictor& predictor, int slot)
        : predictor_(predictor), slot_(slot), exceptions_(std::uncaught_exceptions()) {}
    ~SlotReturn();
    SlotReturn(const SlotReturn&) = delete;
    SlotReturn& operator=(const SlotReturn&) = delete;

   private:
    ProcessPredictor& predictor_;
    int slot_;
    int exceptions_;
  };

  absl::StatusOr<metrics::Prediction> PredictOnFreeWorker(const scene::SceneInput& input,
                                                          const predictor::PredictRequest& request);

  WorkerConfig config_;
  absl::Duration deadline_;
  int max_restarts_ = 0;
  predictor::PredictorInfo info_;
  // Declared before the workers: destroyed after them, so no worker outlives its spawn thread.
  SpawnThread spawner_;
  std::vector<std::unique_ptr<WorkerProcess>> workers_;  // null: to be restarted

  mutable std::mutex mutex_;
  std::condition_variable released_;
  std::vector<int> free_;  // indices into workers_
  int restarts_ = 0;
  bool unavailable_ = false;
};

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_SERVER_PLUGIN_HOST_PROCESS_PREDICTOR_H_
