#include "server/plugin_host/inprocess_predictor.h"

#include <algorithm>
#include <cstdint>
#include <optional>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/plugin_host/host_call_guard.h"
#include "server/plugin_host/plugin_call.h"
#include "server/plugin_host/scene_view.h"

namespace trajbench::plugin_host {

absl::StatusOr<std::unique_ptr<InProcessPredictor>> InProcessPredictor::Open(
    const PluginHostOptions& options) {
  TRAJBENCH_ASSIGN_OR_RETURN(std::shared_ptr<const PluginLibrary> library,
                             PluginLibrary::Open(options.library_path));
  std::unique_ptr<InProcessPredictor> predictor(new InProcessPredictor());
  TRAJBENCH_ASSIGN_OR_RETURN(std::unique_ptr<PluginInstance> first,
                             PluginInstance::Create(library, options.config_json));
  predictor->info_ = first->info();
  predictor->info_.isolation = "inprocess";
  predictor->shared_ = predictor->info_.thread_safe;
  predictor->instances_.push_back(std::move(first));
  const int wanted = predictor->shared_ ? 1 : std::max(1, options.instances);
  while (static_cast<int>(predictor->instances_.size()) < wanted) {
    TRAJBENCH_ASSIGN_OR_RETURN(std::unique_ptr<PluginInstance> instance,
                               PluginInstance::Create(library, options.config_json));
    predictor->instances_.push_back(std::move(instance));
  }
  for (const auto& instance : predictor->instances_) predictor->free_.push_back(instance.get());
  return predictor;
}

absl::StatusOr<metrics::Prediction> InProcessPredictor::Predict(
    const scene::SceneInput& input, const predictor::PredictRequest& request) {
  return GuardHostCall(input.scene_id, [&] { return PredictOnFreeInstance(input, request); });
}

absl::StatusOr<metrics::Prediction> InProcessPredictor::PredictOnFreeInstance(
    const scene::SceneInput& input, const predictor::PredictRequest& request) {
  TRAJBENCH_RETURN_IF_ERROR(CheckRequest(input, request));
  std::vector<uint8_t> flat;
  TRAJBENCH_RETURN_IF_ERROR(FlattenScene(input, &flat));
  trajbench_scene_input scene;
  TRAJBENCH_RETURN_IF_ERROR(ViewFlatScene(flat, &scene));
  const std::vector<int32_t> output_agents(request.output_agents.begin(),
                                           request.output_agents.end());
  const trajbench_predict_request plugin_request = MakePluginRequest(request, output_agents.data());
  std::vector<double> storage(OutputStorageDoubles(request), 0.0);
  trajbench_prediction_buffer output = MakeOutputBuffer(request, storage.data());

  std::optional<InstanceReturn> instance_return;
  PluginInstance* instance = nullptr;
  if (shared_) {
    instance = instances_.front().get();
  } else {
    std::unique_lock<std::mutex> lock(mutex_);
    released_.wait(lock, [&] { return !free_.empty(); });
    instance = free_.back();
    free_.pop_back();
    instance_return.emplace(*this, instance);
  }
  const char* message = nullptr;
  const trajbench_status code =
      instance->api().predict(instance->handle(), &scene, &plugin_request, &output, &message);
  // Only the shape fields come from the plugin's buffer: its pointers may have been overwritten,
  // the values are read from the host's own storage.
  trajbench_prediction_buffer written = MakeOutputBuffer(request, storage.data());
  written.num_modes = output.num_modes;
  written.num_agents = output.num_agents;
  written.num_steps = output.num_steps;
  // The message stays valid until the next call on the instance: read it before releasing.
  return ReadPluginOutput(input, request, code, message, written);
}

InProcessPredictor::InstanceReturn::~InstanceReturn() {
  {
    std::lock_guard<std::mutex> lock(predictor_.mutex_);
    predictor_.free_.push_back(instance_);
  }
  predictor_.released_.notify_one();
}

}  // namespace trajbench::plugin_host
