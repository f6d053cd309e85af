// `trajbench score-remote --server ADDR --token T --format F --truth NAME --submission FILE...
// [--config C] [--subset all|r20p|c500] [--seed N] [--allow-missing] [--format-out table|json]`:
// uploads official challenge submission files to a trajbench server, which scores them against
// its truth set NAME (ScoreSubmission), and prints the result as `trajbench score` does (the
// table, or the JSON object of score_command.h; "seconds" is the call's wall time as the client
// sees it and "subset_ids" is empty: the server does not send them).
// Each file is sent as a `file` message (its base name, size and sha256) followed by chunks of at
// most kScoreUploadChunkBytes; a file is read whole before it is sent (to hash it).
// Exit code 1 when the call fails (the status on stderr), 2 on a usage error.
#ifndef TRAJBENCH_CLIENTS_CLI_SCORE_REMOTE_COMMAND_H_
#define TRAJBENCH_CLIENTS_CLI_SCORE_REMOTE_COMMAND_H_

#include <grpcpp/grpcpp.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "server/scoring/score_pipeline.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::cli {

inline constexpr size_t kScoreUploadChunkBytes = 1 << 20;

struct ScoreRemoteRequest {
  std::string token;
  trajbench::v1::ScoreSubmissionHeader header;
  std::vector<std::string> submission_paths;  // regular files
};

// The server's answer, or the call's status (code and message as the server gave them) or a
// local reading error naming the file.
absl::StatusOr<trajbench::v1::ScoreSubmissionResponse> ScoreRemotely(
    trajbench::v1::Benchmark::StubInterface& stub, const ScoreRemoteRequest& request);

// The response as the local pipeline's result (unknown format or subset names: InvalidArgument).
absl::StatusOr<scoring::ScoreResult> ScoreResultFromResponse(
    const trajbench::v1::ScoreSubmissionResponse& response);

void AddScoreRemoteCommand(CLI::App& app, int& exit_code);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_SCORE_REMOTE_COMMAND_H_
