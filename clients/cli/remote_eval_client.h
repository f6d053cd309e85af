// RunRemoteEvaluation: the client side of RemoteEvaluate for a local Predictor. Sends `start`,
// waits for `accepted`, then answers every `task` on a pool of `threads` worker threads
// (DecodeSceneInput, DecodePredictRequest, Predict, EncodePrediction; a scene that fails any step
// is answered with `error` and the step's message) while the calling thread reads the stream.
// After `result` it half-closes its side and returns the outcome with the call's status.
// `on_progress` (optional) is called for `accepted` (total known, nothing done) and for every
// `progress` message, from the reading thread.
#ifndef TRAJBENCH_CLIENTS_CLI_REMOTE_EVAL_CLIENT_H_
#define TRAJBENCH_CLIENTS_CLI_REMOTE_EVAL_CLIENT_H_

#include <grpcpp/grpcpp.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "server/predictor/predictor.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::cli {

struct RemoteEvalSettings {
  std::string token;
  trajbench::v1::RemoteStart start;  // suite, name, version, trained_on, max_in_flight, ...
  int threads = 4;
  std::function<void(const trajbench::v1::SubmissionProgress&)> on_progress;
};

struct RemoteEvalOutcome {
  grpc::Status status;  // the call's
  std::optional<trajbench::v1::RemoteAccepted> accepted;
  std::optional<trajbench::v1::Submission> result;
  int64_t tasks = 0;          // tasks received
  int64_t client_errors = 0;  // tasks answered with `error`
};

RemoteEvalOutcome RunRemoteEvaluation(trajbench::v1::Benchmark::Stub& stub,
                                      predictor::Predictor& predictor,
                                      const RemoteEvalSettings& settings);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_REMOTE_EVAL_CLIENT_H_
