// The in-process isolation (plugin_host.h, Isolation::kInProcess): the plugin library loaded into
// this process. Calls are neither time-limited nor protected: a crash or abort of the plugin ends
// the host, a hang blocks the calling thread.
//
// Instances: one shared instance when the plugin reports thread_safe, else `instances` instances,
// each serving one call at a time; Predict waits (mutex + condition variable) for a free one and
// always returns it. The output is read from the host's own storage (only the shape fields come
// from the buffer the plugin saw). No exception leaves Predict (std::bad_alloc ->
// ResourceExhausted, any other -> Internal).
#ifndef TRAJBENCH_SERVER_PLUGIN_HOST_INPROCESS_PREDICTOR_H_
#define TRAJBENCH_SERVER_PLUGIN_HOST_INPROCESS_PREDICTOR_H_

#include <condition_variable>
#include <memory>
#include <mutex>
#include <vector>

#include "absl/status/statusor.h"
#include "server/plugin_host/plugin_host.h"
#include "server/plugin_host/plugin_library.h"

namespace trajbench::plugin_host {

class InProcessPredictor : public PluginPredictor {
 public:
  static absl::StatusOr<std::unique_ptr<InProcessPredictor>> Open(const PluginHostOptions& options);

  const predictor::PredictorInfo& info() const override { return info_; }
  absl::StatusOr<metrics::Prediction> Predict(const scene::SceneInput& input,
                                              const predictor::PredictRequest& request) override;
  PluginHostStats stats() const override { return {}; }

 private:
  InProcessPredictor() = default;

  // Puts `instance` back into free_ and wakes one waiting call when destroyed.
  class InstanceReturn {
   public:
    InstanceReturn(InProcessPredictor& predictor, PluginInstance* instance)
        : predictor_(predictor), instance_(instance) {}
    ~InstanceReturn();
    InstanceReturn(const InstanceReturn&) = delete;
    InstanceReturn& operator=(const InstanceReturn&) = delete;

   private:
    InProcessPredictor& predictor_;
    PluginInstance* instance_;
  };

  absl::StatusOr<metrics::Prediction> PredictOnFreeInstance(
      const scene::SceneInput& input, const predictor::PredictRequest& request);

  predictor::PredictorInfo info_;
  std::vector<std::unique_ptr<PluginInstance>> instances_;
  bool shared_ = false;  // one thread-safe instance used by every call
  std::mutex mutex_;
  std::condition_variable released_;
  std::vector<PluginInstance*> free_;
};

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_SERVER_PLUGIN_HOST_INPROCESS_PREDICTOR_H_
