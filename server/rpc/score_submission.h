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
//
// Scores run at most `limit.capacity()` at once on the server: a call beyond that is refused with
// RESOURCE_EXHAUSTED before its upload is read. A call whose client cancels is noticed between
// messages of the upload and before and after scoring and ends with CANCELLED (the spool is
// removed as always). The service's limit has ServerOptions::max_concurrent_scores places.
#ifndef TRAJBENCH_SERVER_RPC_SCORE_SUBMISSION_H_
#define TRAJBENCH_SERVER_RPC_SCORE_SUBMISSION_H_

#include <grpcpp/grpcpp.h>

#include "server/rpc/concurrency_limit.h"
#include "server/rpc/server_state.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::rpc {

grpc::Status HandleScoreSubmission(
    const ServerState& state, ConcurrencyLimit& limit, grpc::ServerContext& context,
    grpc::ServerReader<trajbench::v1::ScoreSubmissionRequest>& reader,
    trajbench::v1::ScoreSubmissionResponse& response);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_SCORE_SUBMISSION_H_
