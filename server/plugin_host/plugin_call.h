// One predict call, the part shared by the in-process and the process isolation: checking the
// request against the scene, laying out the host-allocated output buffer, and turning what the
// plugin wrote into a checked metrics::Prediction.
//
// Output storage (doubles): trajectories (mode_capacity * agent_capacity * step_capacity * 3)
// then probabilities (mode_capacity), with mode_capacity = request.num_modes, agent_capacity =
// output agents, step_capacity = horizon steps.
//
// ReadPluginOutput maps a non-OK plugin code to a Status carrying the plugin's message
// (OUT_OF_MEMORY -> ResourceExhausted, UNSUPPORTED -> Unimplemented, INVALID_ARGUMENT / INTERNAL ->
// Internal, anything else Unknown), then checks the shape fields (num_agents, num_steps equal to
// the request; num_modes in [1, capacity], exactly the rollouts for sim agents) and runs
// metrics::ValidatePrediction (sim agents: the host sets equal probabilities first). Bad output is
// an InvalidArgument; every message names the scene id.
#ifndef TRAJBENCH_SERVER_PLUGIN_HOST_PLUGIN_CALL_H_
#define TRAJBENCH_SERVER_PLUGIN_HOST_PLUGIN_CALL_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/scene/scene.h"
#include "server/metrics/core/prediction.h"
#include "server/predictor/predictor.h"
#include "trajbench/plugin.h"

namespace trajbench::plugin_host {

// Upper bounds of a request, shared with the worker's check of a PredictMessage: horizon_steps,
// num_modes and output agents each at most kMaxRequestCount, modes x agents at most
// kMaxRequestCount, modes x agents x steps at most kMaxRequestValues.
inline constexpr int64_t kMaxRequestCount = int64_t{1} << 20;
inline constexpr int64_t kMaxRequestValues = kMaxRequestCount * 64;

// horizon_steps, num_modes and output agents in [1, kMaxRequestCount] with the products bounded
// as above; each output agent an agent index of `input`, none twice. InvalidArgument naming the
// field otherwise.
absl::Status CheckRequest(const scene::SceneInput& input, const predictor::PredictRequest& request);

uint32_t TaskBit(homogenize::Task task);

// Number of doubles of the output storage.
size_t OutputStorageDoubles(const predictor::PredictRequest& request);

// A C request over `output_agents` (request.output_agents as int32, kept alive by the caller).
trajbench_predict_request MakePluginRequest(const predictor::PredictRequest& request,
                                            const int32_t* output_agents);

// A buffer over `storage` (OutputStorageDoubles doubles) with the capacities set and the shape
// fields zero.
trajbench_prediction_buffer MakeOutputBuffer(const predictor::PredictRequest& request,
                                             double* storage);

absl::StatusOr<metrics::Prediction> ReadPluginOutput(const scene::SceneInput& input,
                                                     const predictor::PredictRequest& request,
                                                     trajbench_status code, const char* message,
                                                     const trajbench_prediction_buffer& output);

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_SERVER_PLUGIN_HOST_PLUGIN_CALL_H_
