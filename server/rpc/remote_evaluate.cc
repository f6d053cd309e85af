#include "server/rpc/remote_evaluate.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <unordered_set>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "datasets/cache/scene_cache_reader.h"
#include "server/rpc/auth.h"
#include "server/rpc/grpc_status.h"
#include "server/rpc/plugin_scheduler.h"
#include "server/rpc/proto_enums.h"
#include "server/rpc/remote_predictor.h"
#include "server/rpc/request_validation.h"
#include "server/rpc/submission_failure.h"
#include "server/rpc/submission_message.h"
#include "server/rpc/suite_message.h"
#include "server/suites/suite_run.h"

namespace trajbench::rpc {
namespace {

using Stream = grpc::ServerReaderWriter<trajbench::v1::RemoteServerMessage,
                                        trajbench::v1::RemoteClientMessage>;

constexpr auto kProgressMessageInterval = std::chrono::milliseconds(500);
constexpr auto kStopPollInterval = std::chrono::milliseconds(50);
// After `result` the client half-closes its side; a client that does not is cut off after this.
constexpr auto kClientCloseGrace = std::chrono::seconds(10);

grpc::Status Invalid(const std::string& message) {
  return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, message);
}

absl::Status ValidateStart(const trajbench::v1::RemoteStart& start) {
  if (absl::Status s = ValidateName("start.suite", start.suite(), true); !s.ok()) return s;
  if (absl::Status s = ValidateName("start.name", start.name(), true); !s.ok()) return s;
  if (absl::Status s = ValidateName("start.version", start.version(), false); !s.ok()) return s;
  if (absl::Status s = ValidateName("start.trained_on", start.trained_on(), false); !s.ok()) {
    return s;
  }
  if (absl::Status s =
          ValidateJsonObject("start.metadata_json", start.metadata_json(), kMaxMetadataJsonBytes);
      !s.ok()) {
    return s;
  }
  if (start.parameter_count() < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("start.parameter_count: ", start.parameter_count(), ", >= 0 expected"));
  }
  if (start.max_in_flight() < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("start.max_in_flight: ", start.max_in_flight(), ", >= 1 expected"));
  }
  return absl::OkStatus();
}

// The scene ids of a split's cache (the ID split's, to label tasks) and their count.
absl::StatusOr<std::unordered_set<std::string>> SceneIds(const std::string& cache_path) {
  absl::StatusOr<std::unique_ptr<cache::SceneCacheReader>> reader =
      cache::SceneCacheReader::Open(cache_path);
  if (!reader.ok()) return reader.status();
  std::unordered_set<std::string> ids;
  for (int64_t i = 0; i < (*reader)->size(); ++i) ids.insert((*reader)->scene_id(i));
  return ids;
}

void FillProgressMessage(int64_t id, const ProgressSnapshot& snapshot,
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

// One accepted RemoteEvaluate call: the reader thread, the stop watcher, the suite run.
class RemoteSession {
 public:
  RemoteSession(const ServerState& state, grpc::ServerContext& context, Stream& stream,
                const suites::SuiteConfig& suite, int64_t submission_id,
                std::unordered_set<std::string> id_scenes, predictor::PredictorInfo info,
                int max_in_flight)
      : state_(state),
        context_(context),
        stream_(stream),
        suite_(suite),
        submission_id_(submission_id),
        id_scenes_(std::move(id_scenes)),
        max_in_flight_(max_in_flight),
        predictor_(
            std::move(info), max_in_flight, absl::Milliseconds(state.options->remote_deadline_ms),
            [this](const trajbench::v1::RemoteServerMessage& message) { return Write(message); },
            [this](const scene::SceneInput& input) { return SplitOf(input); }) {}

  // A write blocks while the client does not read (flow control); WatchStop cancels the call
  // when one has been blocked for longer than the per-scene deadline.
  bool Write(const trajbench::v1::RemoteServerMessage& message) {
    std::lock_guard<std::mutex> lock(write_mutex_);
    write_started_ns_.store(std::chrono::steady_clock::now().time_since_epoch().count());
    const bool written = stream_.Write(message);
    write_started_ns_.store(0);
    return written;
  }

  grpc::Status Run() {
    std::thread reader([this] { ReadLoop(); });
    std::thread watcher([this] { WatchStop(); });
    const grpc::Status status = Evaluate();
    {
      std::unique_lock<std::mutex> lock(session_mutex_);
      session_over_ = true;
      if (status.ok()) {
        reader_done_changed_.wait_for(lock, kClientCloseGrace, [this] { return reader_done_; });
      }
    }
    session_changed_.notify_all();
    bool reader_done = false;
    {
      std::lock_guard<std::mutex> lock(session_mutex_);
      reader_done = reader_done_;
    }
    if (!reader_done) context_.TryCancel();
    reader.join();
    watcher.join();
    return status;
  }

 private:
  void ReadLoop() {
    trajbench::v1::RemoteClientMessage message;
    std::string end_reason;
    while (true) {
      if (!stream_.Read(&message)) {
        const bool cancelled = context_.IsCancelled();
        end_reason = cancelled ? "the client cancelled the call"
                               : "the client's stream ended before the evaluation finished";
        std::lock_guard<std::mutex> lock(session_mutex_);
        client_half_closed_ = !cancelled;
        break;
      }
      if (message.has_prediction()) {
        predictor_.Deliver(message.prediction());
        continue;
      }
      std::lock_guard<std::mutex> lock(session_mutex_);
      protocol_error_ = message.has_start()
                            ? "message: a second start message (start is sent once, first)"
                            : "message: a client message with neither start nor prediction";
      end_reason = *protocol_error_;
      break;
    }
    predictor_.Close(end_reason);
    {
      std::lock_guard<std::mutex> lock(session_mutex_);
      reader_done_ = true;
    }
    reader_done_changed_.notify_all();
  }

  void WatchStop() {
    std::unique_lock<std::mutex> lock(session_mutex_);
    while (!session_over_) {
      if (state_.stopping != nullptr && state_.stopping->load()) {
        lock.unlock();
        predictor_.Close(kShutdownFailureReason);
        return;
      }
      const int64_t write_started = write_started_ns_.load();
      if (write_started != 0 &&
          std::chrono::steady_clock::now().time_since_epoch().count() - write_started >
              std::chrono::nanoseconds(
                  std::chrono::milliseconds(state_.options->remote_deadline_ms))
                  .count()) {
        lock.unlock();
        predictor_.Close(
            absl::StrCat("the client stopped reading: a message could not be sent "
                         "within ",
                         state_.options->remote_deadline_ms, " ms"));
        context_.TryCancel();
        return;
      }
      session_changed_.wait_for(lock, kStopPollInterval);
    }
  }

  std::string SplitOf(const scene::SceneInput& input) {
    const std::string scope = id_scenes_.count(input.scene_id) > 0 ? "id" : "ood";
    std::lock_guard<std::mutex> lock(progress_mutex_);
    if (absl::StartsWith(current_split_, absl::StrCat(scope, "."))) return current_split_;
    return scope;
  }

  void OnProgress(const std::string& split, int64_t done, int64_t failed, int64_t total) {
    ProgressSnapshot snapshot;
    {
      std::lock_guard<std::mutex> lock(progress_mutex_);
      current_split_ = split;
      if (done < last_.done) return;
      last_.status = store::SubmissionStatus::kRunning;
      last_.split = split;
      last_.done = done;
      last_.failed = failed;
      last_.total = total;
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
      if (seconds > 0.0 && done > 0) {
        last_.scenes_per_second = static_cast<double>(done) / seconds;
        last_.eta_seconds = static_cast<double>(total - done) / last_.scenes_per_second;
      }
      snapshot = last_;
    }
    state_.progress->Publish(submission_id_, snapshot);
    const auto now = std::chrono::steady_clock::now();
    {
      std::lock_guard<std::mutex> lock(progress_mutex_);
      if (done < total && now - last_progress_message_ < kProgressMessageInterval) return;
      last_progress_message_ = now;
    }
    trajbench::v1::RemoteServerMessage message;
    FillProgressMessage(submission_id_, snapshot, *message.mutable_progress());
    Write(message);
  }

  void Fail(const std::string& reason) {
    FailOrReport(*state_.store, submission_id_, reason, NowUnixMs());
    ProgressSnapshot snapshot;
    {
      std::lock_guard<std::mutex> lock(progress_mutex_);
      snapshot = last_;
    }
    snapshot.status = store::SubmissionStatus::kFailed;
    snapshot.failure_reason = reason;
    state_.progress->Publish(submission_id_, snapshot);
  }

  grpc::Status Evaluate() {
    started_ = std::chrono::steady_clock::now();
    ProgressSnapshot first;
    first.status = store::SubmissionStatus::kRunning;
    state_.progress->Publish(submission_id_, first);

    suites::SuiteRunOptions options;
    options.threads = max_in_flight_;
    options.progress = [this](const std::string& split, int64_t done, int64_t failed,
                              int64_t total) { OnProgress(split, done, failed, total); };
    absl::StatusOr<store::SubmissionResults> results =
        suites::RunSuite(suite_, predictor_, options);

    std::optional<std::string> protocol_error;
    {
      std::lock_guard<std::mutex> lock(session_mutex_);
      protocol_error = protocol_error_;
    }
    if (protocol_error.has_value()) {
      Fail(*protocol_error);
      return Invalid(*protocol_error);
    }
    const std::optional<std::string> closed = predictor_.closed_reason();
    if (!results.ok()) {
      const std::string reason =
          closed.has_value() ? *closed : std::string(results.status().message());
      Fail(reason);
      if (closed.has_value()) return grpc::Status(grpc::StatusCode::UNAVAILABLE, reason);
      return grpc::Status(grpc::StatusCode::INTERNAL, reason);
    }
    bool half_closed = false;
    {
      std::lock_guard<std::mutex> lock(session_mutex_);
      half_closed = client_half_closed_;
    }
    if (closed.has_value() && !half_closed) {
      // Every scene was answered but the client is gone or the server is stopping before the
      // result could be delivered: the submission is not one the client saw finish. A client
      // that half-closed after its last answer still receives the result.
      Fail(*closed);
      return grpc::Status(grpc::StatusCode::UNAVAILABLE, *closed);
    }
    if (absl::Status finished =
            state_.store->FinishSubmission(submission_id_, *results, NowUnixMs());
        !finished.ok()) {
      const std::string reason = absl::StrCat("storing the results failed: ", finished.message());
      Fail(reason);
      return grpc::Status(grpc::StatusCode::INTERNAL, reason);
    }
    ProgressSnapshot last;
    {
      std::lock_guard<std::mutex> lock(progress_mutex_);
      last = last_;
    }
    last.status = store::SubmissionStatus::kFinished;
    last.eta_seconds = 0.0;
    state_.progress->Publish(submission_id_, last);

    trajbench::v1::RemoteServerMessage message;
    if (absl::Status filled = FillSubmission(*state_.store, submission_id_, SceneRowsWindow{},
                                             *message.mutable_result());
        !filled.ok()) {
      return grpc::Status(grpc::StatusCode::INTERNAL,
                          absl::StrCat("reading the stored results failed: ", filled.message()));
    }
    if (!Write(message)) {
      return grpc::Status(grpc::StatusCode::UNAVAILABLE,
                          "the stream broke while sending the result (the submission is stored)");
    }
    return grpc::Status::OK;
  }

  const ServerState& state_;
  grpc::ServerContext& context_;
  Stream& stream_;
  const suites::SuiteConfig& suite_;
  const int64_t submission_id_;
  const std::unordered_set<std::string> id_scenes_;
  const int max_in_flight_;

  std::mutex write_mutex_;

  std::mutex session_mutex_;
  std::condition_variable session_changed_;
  std::condition_variable reader_done_changed_;
  bool session_over_ = false;
  bool reader_done_ = false;
  bool client_half_closed_ = false;           // the client ended its side cleanly (not a cancel)
  std::atomic<int64_t> write_started_ns_{0};  // steady clock of the write in progress, 0: none
  std::optional<std::string> protocol_error_;

  std::mutex progress_mutex_;
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_progress_message_;
  std::string current_split_;
  ProgressSnapshot last_;

  RemotePredictor predictor_;
};

}  // namespace

grpc::Status HandleRemoteEvaluate(const ServerState& state, grpc::ServerContext& context,
                                  Stream& stream) {
  store::TokenInfo token;
  if (grpc::Status auth = AuthenticateCall(context, *state.store, token); !auth.ok()) return auth;

  trajbench::v1::RemoteClientMessage first;
  if (!stream.Read(&first)) return Invalid("message: the stream ended before a start message");
  if (!first.has_start()) return Invalid("message: the first message must be start");
  const trajbench::v1::RemoteStart& start = first.start();
  if (absl::Status valid = ValidateStart(start); !valid.ok()) return ToGrpcStatus(valid);
  const suites::SuiteConfig* suite = state.config->FindSuite(start.suite());
  if (suite == nullptr) {
    return Invalid(absl::StrCat("start.suite: unknown suite '", start.suite(), "'"));
  }
  absl::StatusOr<std::unordered_set<std::string>> id_scenes = SceneIds(suite->id.cache_path);
  absl::StatusOr<std::unordered_set<std::string>> ood_scenes =
      suite->has_ood() ? SceneIds(suite->ood.cache_path) : std::unordered_set<std::string>{};
  if (!id_scenes.ok() || !ood_scenes.ok()) {
    return grpc::Status(
        grpc::StatusCode::INTERNAL,
        absl::StrCat("suite ", suite->name, ": reading its caches failed: ",
                     (!id_scenes.ok() ? id_scenes.status() : ood_scenes.status()).message()));
  }
  const int max_in_flight = std::min(start.max_in_flight(), state.options->remote_max_in_flight);

  store::NewSubmission submission;
  submission.suite = suite->name;
  submission.user_id = token.user_id;
  submission.kind = store::SubmissionKind::kRemote;
  submission.name = start.name();
  submission.version = start.version();
  submission.trained_on = start.trained_on();
  submission.parameter_count = start.parameter_count();
  submission.metadata_json = start.metadata_json();
  submission.initial_status = store::SubmissionStatus::kRunning;
  absl::StatusOr<int64_t> id =
      state.store->CreateSubmission(submission, state.options->limits, NowUnixMs());
  if (!id.ok()) {
    if (id.status().code() == absl::StatusCode::kResourceExhausted ||
        id.status().code() == absl::StatusCode::kNotFound) {
      return ToGrpcStatus(id.status());
    }
    return grpc::Status(grpc::StatusCode::INTERNAL, std::string(id.status().message()));
  }

  trajbench::v1::RemoteServerMessage accepted_message;
  trajbench::v1::RemoteAccepted& accepted = *accepted_message.mutable_accepted();
  accepted.set_submission_id(*id);
  const int64_t scenes_id = static_cast<int64_t>(id_scenes->size());
  const int64_t scenes_ood = static_cast<int64_t>(ood_scenes->size());
  FillSuiteMessage(*suite, scenes_id, scenes_ood, *accepted.mutable_suite());
  accepted.set_scenes_total(scenes_id + scenes_ood);
  accepted.set_max_in_flight(max_in_flight);
  accepted.set_deadline_ms(state.options->remote_deadline_ms);
  if (!stream.Write(accepted_message)) {
    const std::string reason = "the client went away before the evaluation began";
    FailOrReport(*state.store, *id, reason, NowUnixMs());
    return grpc::Status(grpc::StatusCode::UNAVAILABLE, reason);
  }

  predictor::PredictorInfo info;
  info.name = start.name();
  info.version = start.version();
  info.parameter_count = start.parameter_count();
  info.marginal = suite->task == homogenize::Task::kMarginal;
  info.joint = suite->task == homogenize::Task::kJoint;
  info.sim_agents = suite->task == homogenize::Task::kSimAgents;
  info.num_modes = suite->num_modes;
  info.thread_safe = true;
  info.isolation = "remote";
  RemoteSession session(state, context, stream, *suite, *id, *std::move(id_scenes), std::move(info),
                        max_in_flight);
  return session.Run();
}

}  // namespace trajbench::rpc
