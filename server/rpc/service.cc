#include "server/rpc/service.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "datasets/cache/scene_cache_reader.h"
#include "server/rpc/grpc_status.h"
#include "server/rpc/leaderboard_message.h"
#include "server/rpc/plugin_submission.h"
#include "server/rpc/proto_enums.h"
#include "server/rpc/remote_evaluate.h"
#include "server/rpc/request_validation.h"
#include "server/rpc/score_submission.h"
#include "server/rpc/submission_message.h"
#include "server/rpc/suite_message.h"

namespace trajbench::rpc {
namespace {

constexpr absl::Duration kWatchPollInterval = absl::Milliseconds(250);

int32_t CacheSize(const std::string& path) {
  absl::StatusOr<std::unique_ptr<cache::SceneCacheReader>> reader =
      cache::SceneCacheReader::Open(path);
  return reader.ok() ? static_cast<int32_t>((*reader)->size()) : 0;
}

void FillProgress(int64_t id, const ProgressSnapshot& snapshot,
                  trajbench::v1::SubmissionProgress& out) {
  out.set_submission_id(id);
  out.set_status(ToProtoStatus(snapshot.status));
  out.set_split(snapshot.split);
  out.set_scenes_done(snapshot.done);
  out.set_scenes_failed(snapshot.failed);
  out.set_scenes_total(snapshot.total);
  out.set_scenes_per_second(snapshot.scenes_per_second);
  out.set_eta_seconds(snapshot.eta_seconds);
  out.set_failure_reason(snapshot.failure_reason);
}

bool IsTerminal(store::SubmissionStatus status) {
  return status == store::SubmissionStatus::kFinished || status == store::SubmissionStatus::kFailed;
}

// A read error of the store as the service reports it: NotFound stays, the rest is INTERNAL.
grpc::Status StoreError(const absl::Status& status) {
  if (status.code() == absl::StatusCode::kNotFound) return ToGrpcStatus(status);
  return grpc::Status(grpc::StatusCode::INTERNAL, std::string(status.message()));
}

}  // namespace

BenchmarkService::BenchmarkService(ServerState state, PluginScheduler* scheduler)
    : state_(state), scheduler_(scheduler), score_limit_(state.options->max_concurrent_scores) {
  for (const suites::SuiteConfig& suite : state_.config->suites) {
    scene_counts_[suite.name] = {CacheSize(suite.id.cache_path),
                                 suite.has_ood() ? CacheSize(suite.ood.cache_path) : 0};
  }
}

grpc::Status BenchmarkService::ListSuites(grpc::ServerContext*,
                                          const trajbench::v1::ListSuitesRequest*,
                                          trajbench::v1::ListSuitesResponse* response) {
  for (const suites::SuiteConfig& suite : state_.config->suites) {
    const auto counts = scene_counts_.find(suite.name);
    const std::pair<int32_t, int32_t> scenes =
        counts == scene_counts_.end() ? std::pair<int32_t, int32_t>{0, 0} : counts->second;
    FillSuiteMessage(suite, scenes.first, scenes.second, *response->add_suites());
  }
  return grpc::Status::OK;
}

grpc::Status BenchmarkService::ListSubmissions(grpc::ServerContext*,
                                               const trajbench::v1::ListSubmissionsRequest* request,
                                               trajbench::v1::ListSubmissionsResponse* response) {
  if (absl::Status valid = ValidateListSubmissions(*request); !valid.ok()) {
    return ToGrpcStatus(valid);
  }
  store::SubmissionFilter filter;
  filter.suite = request->suite();
  filter.user = request->user();
  filter.status = FromProtoStatus(request->status());
  filter.limit = EffectivePageLimit(request->limit());
  filter.offset = request->offset();
  absl::StatusOr<store::SubmissionPage> page = state_.store->ListSubmissions(filter);
  if (!page.ok()) return StoreError(page.status());
  response->set_total(page->total);
  for (const store::Submission& submission : page->submissions) {
    absl::Status filled = FillSubmission(*state_.store, submission.id, SceneRowsWindow{},
                                         *response->add_submissions());
    if (!filled.ok()) return StoreError(filled);
  }
  return grpc::Status::OK;
}

grpc::Status BenchmarkService::GetSubmission(grpc::ServerContext*,
                                             const trajbench::v1::GetSubmissionRequest* request,
                                             trajbench::v1::Submission* response) {
  if (absl::Status valid = ValidateGetSubmission(*request); !valid.ok()) {
    return ToGrpcStatus(valid);
  }
  const SceneRowsWindow window{request->per_scene(), request->scene_limit(),
                               request->scene_offset()};
  absl::Status filled = FillSubmission(*state_.store, request->id(), window, *response);
  if (!filled.ok()) return StoreError(filled);
  return grpc::Status::OK;
}

grpc::Status BenchmarkService::GetLeaderboard(grpc::ServerContext*,
                                              const trajbench::v1::GetLeaderboardRequest* request,
                                              trajbench::v1::Leaderboard* response) {
  if (absl::Status valid = ValidateGetLeaderboard(*request); !valid.ok()) {
    return ToGrpcStatus(valid);
  }
  const suites::SuiteConfig* suite = state_.config->FindSuite(request->suite());
  if (suite == nullptr) {
    return grpc::Status(grpc::StatusCode::NOT_FOUND,
                        absl::StrCat("suite: unknown suite '", request->suite(), "'"));
  }
  absl::StatusOr<trajbench::v1::Leaderboard> board =
      BuildLeaderboard(*state_.store, *suite, *request);
  if (!board.ok()) {
    if (board.status().code() == absl::StatusCode::kInvalidArgument) {
      return ToGrpcStatus(board.status());
    }
    return StoreError(board.status());
  }
  *response = std::move(*board);
  return grpc::Status::OK;
}

grpc::Status BenchmarkService::SubmitPlugin(
    grpc::ServerContext* context, grpc::ServerReader<trajbench::v1::SubmitPluginRequest>* reader,
    trajbench::v1::SubmitPluginResponse* response) {
  return HandleSubmitPlugin(state_, *context, *reader, *response, [this] { scheduler_->Wake(); });
}

grpc::Status BenchmarkService::WatchSubmission(
    grpc::ServerContext* context, const trajbench::v1::WatchSubmissionRequest* request,
    grpc::ServerWriter<trajbench::v1::SubmissionProgress>* writer) {
  if (absl::Status valid = ValidateWatchSubmission(*request); !valid.ok()) {
    return ToGrpcStatus(valid);
  }
  const int64_t id = request->id();
  uint64_t version = 0;
  std::optional<ProgressSnapshot> last;
  while (!context->IsCancelled() && !state_.stopping->load()) {
    std::optional<ProgressSnapshot> snapshot =
        state_.progress->WaitNewer(id, version, kWatchPollInterval);
    if (snapshot.has_value() && snapshot->version > version) {
      version = snapshot->version;
      trajbench::v1::SubmissionProgress progress;
      FillProgress(id, *snapshot, progress);
      if (!writer->Write(progress)) return grpc::Status::OK;
      if (IsTerminal(snapshot->status)) return grpc::Status::OK;
      last = std::move(snapshot);
      continue;
    }
    absl::StatusOr<store::Submission> stored = state_.store->GetSubmission(id);
    if (!stored.ok()) return StoreError(stored.status());
    ProgressSnapshot current = last.value_or(ProgressSnapshot{});
    current.status = stored->status;
    current.failure_reason = stored->failure_reason;
    trajbench::v1::SubmissionProgress progress;
    FillProgress(id, current, progress);
    if (stored->status == store::SubmissionStatus::kQueued) {
      absl::StatusOr<int64_t> position = state_.store->QueuePosition(id);
      if (position.ok()) progress.set_queue_position(static_cast<int32_t>(*position));
    }
    if (IsTerminal(stored->status)) {
      if (stored->status == store::SubmissionStatus::kFinished) {
        // The stored splits count the scenes when the live progress is gone (or never seen).
        absl::StatusOr<std::vector<store::SplitSummary>> splits = state_.store->GetSplits(id);
        if (splits.ok() && !splits->empty()) {
          int64_t scenes = 0;
          int64_t failed = 0;
          for (const store::SplitSummary& split : *splits) {
            scenes += split.scenes;
            failed += split.failed_scenes;
          }
          progress.set_scenes_total(scenes);
          progress.set_scenes_done(scenes);
          progress.set_scenes_failed(failed);
        } else if (current.total > 0) {
          progress.set_scenes_done(current.total);
        }
      }
      writer->Write(progress);
      return grpc::Status::OK;
    }
    if (stored->status == store::SubmissionStatus::kQueued || !last.has_value()) {
      if (!writer->Write(progress)) return grpc::Status::OK;
    }
  }
  return grpc::Status::OK;
}

grpc::Status BenchmarkService::RemoteEvaluate(
    grpc::ServerContext* context,
    grpc::ServerReaderWriter<trajbench::v1::RemoteServerMessage,
                             trajbench::v1::RemoteClientMessage>* stream) {
  return HandleRemoteEvaluate(state_, *context, *stream);
}

grpc::Status BenchmarkService::ScoreSubmission(
    grpc::ServerContext* context, grpc::ServerReader<trajbench::v1::ScoreSubmissionRequest>* reader,
    trajbench::v1::ScoreSubmissionResponse* response) {
  return HandleScoreSubmission(state_, score_limit_, *context, *reader, *response);
}

}  // namespace trajbench::rpc
