// The ScoreSubmission call: an official challenge submission (Waymo sim agents or motion protos,
// an A2 forecasting parquet) uploaded in files and chunks and scored against one of the server's
// truth sets (suite_config.h) with the scoring pipeline of `trajbench score`.
//
// The caller must be authenticated. The header names the format, the truth set and the options
// (INVALID_ARGUMENT naming the field for anything unknown); each file's size is checked against
// its announced size and the server's limit and its sha256 against the announced one; files are
// spooled to a private temporary directory that is removed when the call ends, whatever happens.
// The response carries the counts and the metrics (with intervals where the pipeline computes
// them); a scoring error keeps its code and message.
#ifndef TRAJBENCH_SERVER_RPC_SCORE_SUBMISSION_H_
#define TRAJBENCH_SERVER_RPC_SCORE_SUBMISSION_H_

#include <grpcpp/grpcpp.h>

#include "server/rpc/server_state.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::rpc {

grpc::Status HandleScoreSubmission(
    const ServerState& state, grpc::ServerContext& context,
    grpc::ServerReader<trajbench::v1::ScoreSubmissionRequest>& reader,
    trajbench::v1::ScoreSubmissionResponse& response);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_SCORE_SUBMISSION_H_
