#include "server/plugin_host/plugin_call.h"

#include <algorithm>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"

namespace trajbench::plugin_host {
namespace {

std::string SceneLabel(const scene::SceneInput& input) {
  return absl::StrCat("scene '", input.scene_id, "'");
}

}  // namespace

absl::Status CheckRequest(const scene::SceneInput& input,
                          const predictor::PredictRequest& request) {
  const auto out_of_range = [&](const char* field, int64_t value) {
    return absl::InvalidArgumentError(absl::StrCat(SceneLabel(input), ": request ", field, " = ",
                                                   value, " outside [1, ", kMaxRequestCount, "]"));
  };
  if (request.horizon_steps < 1 || request.horizon_steps > kMaxRequestCount) {
    return out_of_range("horizon_steps", request.horizon_steps);
  }
  if (request.num_modes < 1 || request.num_modes > kMaxRequestCount) {
    return out_of_range("num_modes", request.num_modes);
  }
  const int64_t num_agents = static_cast<int64_t>(request.output_agents.size());
  if (num_agents < 1 || num_agents > kMaxRequestCount) {
    return out_of_range("output_agents size", num_agents);
  }
  // Each factor is at most 2^20: the products below fit in 64 bits.
  const int64_t values = int64_t{request.num_modes} * num_agents;
  if (values > kMaxRequestCount || values * request.horizon_steps > kMaxRequestValues) {
    return absl::InvalidArgumentError(absl::StrCat(
        SceneLabel(input), ": request of ", request.num_modes, " modes x ", num_agents,
        " output_agents x ", request.horizon_steps, " horizon_steps is too large (at most ",
        kMaxRequestCount, " modes x agents and ", kMaxRequestValues, " values)"));
  }
  std::vector<bool> seen(input.agents.size(), false);
  for (size_t slot = 0; slot < request.output_agents.size(); ++slot) {
    const int a = request.output_agents[slot];
    if (a < 0 || a >= static_cast<int>(input.agents.size())) {
      return absl::InvalidArgumentError(absl::StrCat(SceneLabel(input), ": output agent index ", a,
                                                     " outside [0, ", input.agents.size(), ")"));
    }
    if (seen[a]) {
      return absl::InvalidArgumentError(
          absl::StrCat(SceneLabel(input), ": output_agents[", slot, "] = ", a, " is listed twice"));
    }
    seen[a] = true;
  }
  return absl::OkStatus();
}

uint32_t TaskBit(homogenize::Task task) {
  switch (task) {
    case homogenize::Task::kMarginal:
      return TRAJBENCH_TASK_MARGINAL;
    case homogenize::Task::kJoint:
      return TRAJBENCH_TASK_JOINT;
    case homogenize::Task::kSimAgents:
      return TRAJBENCH_TASK_SIM_AGENTS;
  }
  return 0;
}

size_t OutputStorageDoubles(const predictor::PredictRequest& request) {
  const size_t modes = static_cast<size_t>(request.num_modes);
  return modes * request.output_agents.size() * static_cast<size_t>(request.horizon_steps) *
             metrics::kPredictionChannels +
         modes;
}

trajbench_predict_request MakePluginRequest(const predictor::PredictRequest& request,
                                            const int32_t* output_agents) {
  trajbench_predict_request r{};
  r.struct_size = sizeof(r);
  r.task = TaskBit(request.task);
  r.horizon_steps = request.horizon_steps;
  r.dt = request.dt;
  r.num_modes = request.num_modes;
  r.num_output_agents = static_cast<int32_t>(request.output_agents.size());
  r.output_agents = output_agents;
  r.seed = request.seed;
  return r;
}

trajbench_prediction_buffer MakeOutputBuffer(const predictor::PredictRequest& request,
                                             double* storage) {
  trajbench_prediction_buffer b{};
  b.struct_size = sizeof(b);
  b.mode_capacity = request.num_modes;
  b.agent_capacity = static_cast<int32_t>(request.output_agents.size());
  b.step_capacity = request.horizon_steps;
  b.trajectories = storage;
  b.probabilities = storage + (OutputStorageDoubles(request) - request.num_modes);
  return b;
}

absl::StatusOr<metrics::Prediction> ReadPluginOutput(const scene::SceneInput& input,
                                                     const predictor::PredictRequest& request,
                                                     trajbench_status code, const char* message,
                                                     const trajbench_prediction_buffer& output) {
  if (code != TRAJBENCH_OK) {
    const std::string text =
        absl::StrCat(SceneLabel(input), ": plugin error: ",
                     message != nullptr ? std::string(message) : std::string("(no message)"));
    switch (code) {
      case TRAJBENCH_OUT_OF_MEMORY:
        return absl::ResourceExhaustedError(text);
      case TRAJBENCH_UNSUPPORTED:
        return absl::UnimplementedError(text);
      case TRAJBENCH_INVALID_ARGUMENT:
      case TRAJBENCH_INTERNAL:
        return absl::InternalError(text);
      default:
        return absl::UnknownError(absl::StrCat(text, " (unknown code ", code, ")"));
    }
  }
  const int agents = static_cast<int>(request.output_agents.size());
  if (output.num_agents != agents) {
    return absl::InvalidArgumentError(absl::StrCat(SceneLabel(input), ": plugin returned ",
                                                   output.num_agents, " agents, ", agents,
                                                   " requested"));
  }
  if (output.num_steps != request.horizon_steps) {
    return absl::InvalidArgumentError(absl::StrCat(SceneLabel(input), ": plugin returned ",
                                                   output.num_steps, " steps, ",
                                                   request.horizon_steps, " requested"));
  }
  const bool sim_agents = request.task == homogenize::Task::kSimAgents;
  if (sim_agents ? output.num_modes != request.num_modes
                 : (output.num_modes < 1 || output.num_modes > request.num_modes)) {
    return absl::InvalidArgumentError(
        absl::StrCat(SceneLabel(input), ": plugin returned ", output.num_modes,
                     sim_agents ? " rollouts, " : " modes, ",
                     sim_agents ? absl::StrCat("exactly ", request.num_modes)
                                : absl::StrCat("[1, ", request.num_modes, "]"),
                     " requested"));
  }
  metrics::Prediction prediction;
  prediction.agents = request.output_agents;
  prediction.num_modes = output.num_modes;
  prediction.num_steps = output.num_steps;
  prediction.values.resize(static_cast<size_t>(output.num_modes) * agents * output.num_steps *
                           metrics::kPredictionChannels);
  // Buffer and prediction share the layout (capacities equal the request), so the written modes
  // are one contiguous prefix of the trajectory storage.
  std::copy(output.trajectories, output.trajectories + prediction.values.size(),
            prediction.values.begin());
  if (sim_agents) {
    prediction.probabilities.assign(output.num_modes, 1.0 / output.num_modes);
  } else {
    prediction.probabilities.assign(output.probabilities, output.probabilities + output.num_modes);
  }
  metrics::PredictionRequirements requirements;
  requirements.num_steps = request.horizon_steps;
  requirements.min_modes = sim_agents ? request.num_modes : 1;
  requirements.max_modes = request.num_modes;
  requirements.agents = request.output_agents;
  requirements.probabilities_sum_to_one = true;
  if (absl::Status valid = metrics::ValidatePrediction(input, prediction, requirements);
      !valid.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("plugin output: ", valid.message()));
  }
  return prediction;
}

}  // namespace trajbench::plugin_host
