// The SubmitPlugin call: a client-streamed shared library becomes a queued plugin submission.
//
// Order of the checks, cheapest and least wasteful first:
// 1. the bearer token (auth.h) and the server not shutting down (UNAVAILABLE);
// 2. the header (plugin_upload.h) and its suite (INVALID_ARGUMENT "header.suite" when unknown);
// 3. the user's limits (store CheckSubmissionLimits): RESOURCE_EXHAUSTED before a byte of the
//    library is read or written;
// 4. the library, streamed to a private temporary file, hashed as it arrives and renamed to
//    `<data_dir>/plugins/<sha256>.so` (ReceivePluginFile);
// 5. a probe in the sandboxed plugin host (INVALID_ARGUMENT "plugin: ..." when it does not open)
//    and the suite's task (FAILED_PRECONDITION when the plugin does not serve it);
// 6. the submission row (CreateSubmission checks the limits again in its transaction); then
//    `on_queued` runs and the response carries the id and status queued.
// When a step after 4 fails, the stored library is removed unless a submission references its
// sha256 or another upload of the same library is in progress in this process.
#ifndef TRAJBENCH_SERVER_RPC_PLUGIN_SUBMISSION_H_
#define TRAJBENCH_SERVER_RPC_PLUGIN_SUBMISSION_H_

#include <grpcpp/grpcpp.h>

#include <functional>

#include "server/rpc/plugin_upload.h"
#include "server/rpc/server_state.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::rpc {

grpc::Status HandleSubmitPlugin(const ServerState& state, grpc::ServerContext& context,
                                PluginUploadReader& reader,
                                trajbench::v1::SubmitPluginResponse& response,
                                const std::function<void()>& on_queued);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_PLUGIN_SUBMISSION_H_
