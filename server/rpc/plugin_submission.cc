#include "server/rpc/plugin_submission.h"

#include <unistd.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "server/plugin_host/plugin_host.h"
#include "server/rpc/auth.h"
#include "server/rpc/grpc_status.h"

namespace trajbench::rpc {
namespace {

// The uploads of each library (by sha256) in progress in this process, so that a failed upload
// does not remove a file that a concurrent upload of the same library is about to reference.
class PluginFileUsers {
 public:
  static PluginFileUsers& Instance() {
    static PluginFileUsers* const users = new PluginFileUsers;
    return *users;
  }

  void Enter(const std::string& sha256) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++uploads_[sha256];
  }

  // Ends an upload; when `failed`, removes `path` unless another upload of the library is in
  // progress or a submission references it (a store error keeps the file).
  void Leave(const std::string& sha256, const std::string& path, bool failed, store::Store& store) {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool last = --uploads_[sha256] == 0;
    if (last) uploads_.erase(sha256);
    if (!failed || !last) return;
    absl::StatusOr<int64_t> referenced = store.CountSubmissionsOfPlugin(sha256);
    if (referenced.ok() && *referenced == 0) ::unlink(path.c_str());
  }

 private:
  std::mutex mutex_;
  std::map<std::string, int> uploads_;
};

// Enters the upload of a library for its lifetime; the file counts as unused unless Keep ran.
class PluginFileUse {
 public:
  PluginFileUse(std::string sha256, std::string path, store::Store& store)
      : sha256_(std::move(sha256)), path_(std::move(path)), store_(store) {
    PluginFileUsers::Instance().Enter(sha256_);
  }
  PluginFileUse(const PluginFileUse&) = delete;
  PluginFileUse& operator=(const PluginFileUse&) = delete;
  ~PluginFileUse() { PluginFileUsers::Instance().Leave(sha256_, path_, !kept_, store_); }

  void Keep() { kept_ = true; }

 private:
  std::string sha256_;
  std::string path_;
  store::Store& store_;
  bool kept_ = false;
};

}  // namespace

grpc::Status HandleSubmitPlugin(const ServerState& state, grpc::ServerContext& context,
                                PluginUploadReader& reader,
                                trajbench::v1::SubmitPluginResponse& response,
                                const std::function<void()>& on_queued) {
  store::TokenInfo token;
  if (grpc::Status auth = AuthenticateCall(context, *state.store, token); !auth.ok()) {
    return auth;
  }
  if (state.stopping != nullptr && state.stopping->load()) {
    return grpc::Status(grpc::StatusCode::UNAVAILABLE, "the server is shutting down");
  }
  absl::StatusOr<trajbench::v1::SubmitPluginHeader> header =
      ReadPluginHeader(reader, state.options->max_plugin_bytes);
  if (!header.ok()) return ToGrpcStatus(header.status());
  const suites::SuiteConfig* suite = state.config->FindSuite(header->suite());
  if (suite == nullptr) {
    return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                        absl::StrCat("header.suite: unknown suite '", header->suite(), "'"));
  }
  if (absl::Status limits =
          state.store->CheckSubmissionLimits(token.user_id, state.options->limits, NowUnixMs());
      !limits.ok()) {
    return ToGrpcStatus(limits);
  }

  PluginFileUse use(header->sha256(), PluginFilePath(state.options->data_dir, header->sha256()),
                    *state.store);
  absl::StatusOr<std::string> path = ReceivePluginFile(reader, *header, state.options->data_dir);
  if (!path.ok()) return ToGrpcStatus(path.status());

  const std::string config_json = header->config_json().empty() ? "{}" : header->config_json();
  plugin_host::PluginHostOptions host;
  host.library_path = *path;
  host.config_json = config_json;
  host.isolation = plugin_host::Isolation::kProcess;
  host.deadline = absl::Milliseconds(suite->deadline_ms);
  host.address_space_bytes = suite->memory_limit_mb << 20;
  host.worker_path = state.options->plugin_worker_path;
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
  submission.trained_on = header->trained_on();
  submission.parameter_count = info.parameter_count;
  submission.plugin_sha256 = header->sha256();
  submission.plugin_path = *path;
  submission.config_json = config_json;
  submission.metadata_json = header->metadata_json().empty() ? "{}" : header->metadata_json();
  submission.initial_status = store::SubmissionStatus::kQueued;
  absl::StatusOr<int64_t> id =
      state.store->CreateSubmission(submission, state.options->limits, NowUnixMs());
  if (!id.ok()) return ToGrpcStatus(id.status());
  use.Keep();
  if (on_queued) on_queued();
  response.set_submission_id(*id);
  response.set_status(trajbench::v1::SUBMISSION_STATUS_QUEUED);
  return grpc::Status::OK;
}

}  // namespace trajbench::rpc
