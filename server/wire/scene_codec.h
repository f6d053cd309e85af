// Conversions between the homogenized scene's input half, the predictor's request and its
// prediction, and their trajbench.v1 messages (scene.proto). Encoding cannot fail; decoding checks
// every count against the declared sizes (points interleaved: 2 values per step, 3 values per
// prediction step) and every value's finiteness where the model is promised finite values, and
// returns InvalidArgument naming the field, e.g. "agents[3].positions: 21 values, 22 expected
// (11 steps x 2)", "prediction.values[17]: not finite". DecodeSceneInput also runs
// scene::ValidateSceneInput. Decoding a prediction does not check it against a request (the
// predictor does that with metrics::ValidatePrediction).
#ifndef TRAJBENCH_SERVER_WIRE_SCENE_CODEC_H_
#define TRAJBENCH_SERVER_WIRE_SCENE_CODEC_H_

#include "absl/status/statusor.h"
#include "datasets/homogenize/task.h"
#include "datasets/scene/scene.h"
#include "server/metrics/core/prediction.h"
#include "server/predictor/predictor.h"
#include "trajbench/v1/scene.pb.h"

namespace trajbench::wire {

trajbench::v1::Task EncodeTask(homogenize::Task task);
absl::StatusOr<homogenize::Task> DecodeTask(trajbench::v1::Task task);

void EncodeSceneInput(const scene::SceneInput& input, trajbench::v1::SceneInput& out);
absl::StatusOr<scene::SceneInput> DecodeSceneInput(const trajbench::v1::SceneInput& message);

void EncodePredictRequest(const predictor::PredictRequest& request,
                          trajbench::v1::PredictRequest& out);
absl::StatusOr<predictor::PredictRequest> DecodePredictRequest(
    const trajbench::v1::PredictRequest& message);

void EncodePrediction(const metrics::Prediction& prediction, trajbench::v1::Prediction& out);
absl::StatusOr<metrics::Prediction> DecodePrediction(const trajbench::v1::Prediction& message);

}  // namespace trajbench::wire

#endif  // TRAJBENCH_SERVER_WIRE_SCENE_CODEC_H_
