// BenchmarkService: the trajbench.v1.Benchmark service (service.proto).
//
// Reads are public: ListSuites (the server's configuration with the splits' scene counts),
// ListSubmissions, GetSubmission (per-scene rows of the ID split only) and GetLeaderboard (metric
// "<scope>.<metric>", split at the first '.', default the suite's headline; one cell per suite
// metric with the ID and OoD values, intervals and deltas; limit 0 -> 50, at most 1000). Every
// write authenticates the call first (auth.h). Every request is validated
// (request_validation.h): INVALID_ARGUMENT naming the field; an unknown suite in a read is
// NOT_FOUND, in a submission INVALID_ARGUMENT naming the field.
//
// SubmitPlugin: the header first; the library's chunks must add up to exactly header.size_bytes
// (reading stops past it) within max_plugin_bytes, with the SHA-256 the header announced. The
// library is kept as data_dir/plugins/<sha256>.so (temporary file, fsync, rename) and probed in
// a sandboxed worker process: a refused ABI or failed create is INVALID_ARGUMENT with the reason,
// a plugin that does not serve the suite's task FAILED_PRECONDITION. The submission is then
// queued (per-user limits: RESOURCE_EXHAUSTED) with the plugin's name, version and parameter
// count, and the scheduler woken.
//
// WatchSubmission streams SubmissionProgress (queue position while queued) until the submission
// is finished or failed (the last message carries the final status and reason), the client
// cancels or the server stops.
#ifndef TRAJBENCH_SERVER_RPC_SERVICE_H_
#define TRAJBENCH_SERVER_RPC_SERVICE_H_

#include <cstdint>
#include <map>
#include <string>

#include "server/rpc/concurrency_limit.h"
#include "server/rpc/plugin_scheduler.h"
#include "server/rpc/server_state.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::rpc {

class BenchmarkService : public trajbench::v1::Benchmark::Service {
 public:
  // `scheduler` is woken after every queued submission; both outlive the service.
  BenchmarkService(ServerState state, PluginScheduler* scheduler);

  grpc::Status ListSuites(grpc::ServerContext* context,
                          const trajbench::v1::ListSuitesRequest* request,
                          trajbench::v1::ListSuitesResponse* response) override;
  grpc::Status ListSubmissions(grpc::ServerContext* context,
                               const trajbench::v1::ListSubmissionsRequest* request,
                               trajbench::v1::ListSubmissionsResponse* response) override;
  grpc::Status GetSubmission(grpc::ServerContext* context,
                             const trajbench::v1::GetSubmissionRequest* request,
                             trajbench::v1::Submission* response) override;
  grpc::Status GetLeaderboard(grpc::ServerContext* context,
                              const trajbench::v1::GetLeaderboardRequest* request,
                              trajbench::v1::Leaderboard* response) override;
  grpc::Status SubmitPlugin(grpc::ServerContext* context,
                            grpc::ServerReader<trajbench::v1::SubmitPluginRequest>* reader,
                            trajbench::v1::SubmitPluginResponse* response) override;
  grpc::Status WatchSubmission(
      grpc::ServerContext* context, const trajbench::v1::WatchSubmissionRequest* request,
      grpc::ServerWriter<trajbench::v1::SubmissionProgress>* writer) override;
  grpc::Status RemoteEvaluate(
      grpc::ServerContext* context,
      grpc::ServerReaderWriter<trajbench::v1::RemoteServerMessage,
                               trajbench::v1::RemoteClientMessage>* stream) override;
  grpc::Status ScoreSubmission(grpc::ServerContext* context,
                               grpc::ServerReader<trajbench::v1::ScoreSubmissionRequest>* reader,
                               trajbench::v1::ScoreSubmissionResponse* response) override;

 private:
  ServerState state_;
  PluginScheduler* scheduler_;
  ConcurrencyLimit score_limit_;  // ScoreSubmission calls running at once
  std::map<std::string, std::pair<int32_t, int32_t>> scene_counts_;  // suite -> (id, ood)
};

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_SERVICE_H_
