#include "server/plugin_host/process_predictor.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/plugin_host/host_call_guard.h"

namespace trajbench::plugin_host {
namespace {

// Loading a large model may take longer than one scene's deadline.
absl::Duration StartupTimeout(absl::Duration deadline) {
  return std::max(deadline, absl::Seconds(60));
}

}  // namespace

absl::StatusOr<std::unique_ptr<ProcessPredictor>> ProcessPredictor::Open(
    const PluginHostOptions& options, const std::string& worker_path) {
  std::unique_ptr<ProcessPredictor> predictor(new ProcessPredictor());
  predictor->config_.worker_path = worker_path;
  predictor->config_.library_path = options.library_path;
  predictor->config_.config_json = options.config_json;
  predictor->config_.address_space_bytes = options.address_space_bytes;
  predictor->config_.cpu_seconds = options.cpu_seconds;
  predictor->deadline_ = options.deadline;
  predictor->max_restarts_ = options.max_restarts;
  const int instances = std::max(1, options.instances);
  for (int i = 0; i < instances; ++i) {
    TRAJBENCH_ASSIGN_OR_RETURN(std::unique_ptr<WorkerProcess> worker,
                               WorkerProcess::Start(predictor->config_, predictor->spawner_,
                                                    StartupTimeout(options.deadline)));
    if (i == 0) predictor->info_ = worker->info();
    predictor->workers_.push_back(std::move(worker));
    predictor->free_.push_back(i);
  }
  return predictor;
}

PluginHostStats ProcessPredictor::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  PluginHostStats stats;
  stats.restarts = restarts_;
  return stats;
}

absl::StatusOr<metrics::Prediction> ProcessPredictor::Predict(
    const scene::SceneInput& input, const predictor::PredictRequest& request) {
  return GuardHostCall(input.scene_id, [&] { return PredictOnFreeWorker(input, request); });
}

absl::StatusOr<metrics::Prediction> ProcessPredictor::PredictOnFreeWorker(
    const scene::SceneInput& input, const predictor::PredictRequest& request) {
  const std::string label = absl::StrCat("scene '", input.scene_id, "'");
  int slot = -1;
  bool restart = false;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    released_.wait(lock, [&] { return unavailable_ || !free_.empty(); });
    if (unavailable_) {
      return absl::UnavailableError(absl::StrCat(label, ": plugin '", config_.library_path,
                                                 "' is no longer served (", restarts_,
                                                 " worker restarts, the maximum)"));
    }
    slot = free_.back();
    free_.pop_back();
    restart = workers_[slot] == nullptr || !workers_[slot]->alive();
    if (restart) {
      if (restarts_ >= max_restarts_) {
        unavailable_ = true;
        free_.push_back(slot);
        released_.notify_all();
        return absl::UnavailableError(absl::StrCat(label, ": plugin '", config_.library_path,
                                                   "' is no longer served (", restarts_,
                                                   " worker restarts, the maximum)"));
      }
      ++restarts_;
    }
  }
  // Returns the slot however this call ends, an exception included.
  const SlotReturn slot_return(*this, slot);
  if (restart) {
    workers_[slot].reset();
    absl::StatusOr<std::unique_ptr<WorkerProcess>> started =
        WorkerProcess::Start(config_, spawner_, StartupTimeout(deadline_));
    if (!started.ok()) {
      // This scene fails; the next call tries again, until max_restarts is reached.
      return absl::AbortedError(
          absl::StrCat(label, ": cannot restart the worker: ", started.status().message()));
    }
    workers_[slot] = std::move(*started);
  }
  return workers_[slot]->Predict(input, request, deadline_);
}

ProcessPredictor::SlotReturn::~SlotReturn() {
  // The slot is still this call's own: no lock is needed to end its worker.
  if (std::uncaught_exceptions() > exceptions_) predictor_.workers_[slot_].reset();
  {
    std::lock_guard<std::mutex> lock(predictor_.mutex_);
    predictor_.free_.push_back(slot_);
  }
  predictor_.released_.notify_one();
}

}  // namespace trajbench::plugin_host
