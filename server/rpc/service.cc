#include "server/rpc/service.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "datasets/cache/scene_cache_reader.h"
#include "server/plugin_host/plugin_host.h"
#include "server/rpc/auth.h"
#include "server/rpc/grpc_status.h"
#include "server/rpc/leaderboard_message.h"
#include "server/rpc/plugin_upload.h"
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
    : state_(state), scheduler_(scheduler) {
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
  store::TokenInfo token;
  if (grpc::Status auth = AuthenticateCall(*context, *state_.store, token); !auth.ok()) {
    return auth;
  }
  if (state_.stopping->load()) {
    return grpc::Status(grpc::StatusCode::UNAVAILABLE, "the server is shutting down");
  }
  absl::StatusOr<PluginUpload> upload =
      ReceivePluginUpload(*reader, state_.options->max_plugin_bytes);
  if (!upload.ok()) return ToGrpcStatus(upload.status());
  const trajbench::v1::SubmitPluginHeader& header = upload->header;
  const suites::SuiteConfig* suite = state_.config->FindSuite(header.suite());
  if (suite == nullptr) {
    return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                        absl::StrCat("header.suite: unknown suite '", header.suite(), "'"));
  }
  absl::StatusOr<std::string> path =
      StorePluginFile(state_.options->data_dir, header.sha256(), upload->bytes);
  if (!path.ok()) return ToGrpcStatus(path.status());

  const std::string config_json = header.config_json().empty() ? "{}" : header.config_json();
  plugin_host::PluginHostOptions host;
  host.library_path = *path;
  host.config_json = config_json;
  host.isolation = plugin_host::Isolation::kProcess;
  host.deadline = absl::Milliseconds(suite->deadline_ms);
  host.address_space_bytes = suite->memory_limit_mb << 20;
  host.worker_path = state_.options->plugin_worker_path;
  absl::StatusOr<std::unique_ptr<plugin_host::PluginPredictor>> probe =
      plugin_host::OpenPluginPredictor(host);
  if (!probe.ok()) {
    return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                        absl::StrCat("plugin: ", probe.status().message()));
  }
  const predictor::PredictorInfo info = (*probe)->info();
  probe->reset();
  if (!info.Supports(suite->task)) {
    return grpc::Status(
        grpc::StatusCode::FAILED_PRECONDITION,
        absl::StrCat("plugin: ", info.name, " does not serve the ",
                     homogenize::TaskName(suite->task), " task of suite ", suite->name));
  }

  store::NewSubmission submission;
  submission.suite = suite->name;
  submission.user_id = token.user_id;
  submission.kind = store::SubmissionKind::kPlugin;
  submission.name = info.name;
  submission.version = info.version;
  submission.trained_on = header.trained_on();
  submission.parameter_count = info.parameter_count;
  submission.plugin_sha256 = header.sha256();
  submission.plugin_path = *path;
  submission.config_json = config_json;
  submission.metadata_json = header.metadata_json().empty() ? "{}" : header.metadata_json();
  submission.initial_status = store::SubmissionStatus::kQueued;
  absl::StatusOr<int64_t> id =
      state_.store->CreateSubmission(submission, state_.options->limits, NowUnixMs());
  if (!id.ok()) return ToGrpcStatus(id.status());
  scheduler_->Wake();
  response->set_submission_id(*id);
  response->set_status(trajbench::v1::SUBMISSION_STATUS_QUEUED);
  return grpc::Status::OK;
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
      if (stored->status == store::SubmissionStatus::kFinished && current.total > 0) {
        progress.set_scenes_done(current.total);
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
  return HandleScoreSubmission(state_, *context, *reader, *response);
}

}  // namespace trajbench::rpc
