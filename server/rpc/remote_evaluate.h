// The RemoteEvaluate call: a model on the client's machine evaluated on a suite without the
// client ever receiving a future.
//
// Protocol (service.proto): the first client message must be `start` (suite known, names within
// their limits, metadata a JSON object); the caller is authenticated and the submission created
// as running (kind remote) through the store's per-user limits (RESOURCE_EXHAUSTED); the server
// sends `accepted`, then runs the suite (suites/suite_run.h) with a predictor that sends each
// scene's SceneInput and request as a `task` and waits for the `prediction` with its sequence
// number. At most max_in_flight tasks are unanswered (the client's value capped by the server's):
// the server reads the split from its cache only as answers come back, so a slow client costs no
// memory. A task unanswered within the per-scene deadline, a prediction with an unknown sequence
// number, or one that fails validation (shape, NaN, probabilities; INVALID_ARGUMENT naming the
// field) is a failed scene; a client `error` is a failed scene with its text. When every split is
// scored the results are written (store FinishSubmission) and sent as `result`, and the call ends
// OK. A dropped stream, a cancelled call, a server shutdown, or a second `start` ends the
// submission as failed with the reason, never half-written.
#ifndef TRAJBENCH_SERVER_RPC_REMOTE_EVALUATE_H_
#define TRAJBENCH_SERVER_RPC_REMOTE_EVALUATE_H_

#include <grpcpp/grpcpp.h>

#include "server/rpc/server_state.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::rpc {

grpc::Status HandleRemoteEvaluate(
    const ServerState& state, grpc::ServerContext& context,
    grpc::ServerReaderWriter<trajbench::v1::RemoteServerMessage,
                             trajbench::v1::RemoteClientMessage>& stream);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_REMOTE_EVALUATE_H_
