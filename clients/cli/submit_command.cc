#include "clients/cli/submit_command.h"

#include <grpcpp/grpcpp.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "clients/cli/call_deadline.h"
#include "clients/cli/eval_report.h"
#include "clients/cli/plugin_upload.h"
#include "clients/cli/progress_bar.h"
#include "clients/cli/server_channel.h"
#include "clients/cli/submission_render.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::cli {
namespace {

// Exit status: 0 submitted (with --wait: finished), 2 usage, 3 the server refused, a call
// failed, or the submission failed.
constexpr int kSubmitExitUsage = 2;
constexpr int kSubmitExitFailed = 3;

struct SubmitRequest {
  std::string server;
  std::string token;
  std::string plugin;
  std::string config = "{}";
  std::string suite;
  std::string trained_on;
  std::string metadata = "{}";
  bool wait = false;
  bool json = false;
};

int Fail(int exit_code, const std::string& message) {
  std::cerr << "trajbench submit: " << message << "\n";
  return exit_code;
}

// Checks that --config is JSON and --metadata a JSON object; the error names the flag.
absl::Status CheckJsonFlags(const SubmitRequest& request) {
  if (!nlohmann::json::accept(request.config)) {
    return absl::InvalidArgumentError(absl::StrCat("--config '", request.config, "': not JSON"));
  }
  const nlohmann::json metadata = nlohmann::json::parse(request.metadata, nullptr, false);
  if (metadata.is_discarded() || !metadata.is_object()) {
    return absl::InvalidArgumentError(
        absl::StrCat("--metadata '", request.metadata, "': not a JSON object"));
  }
  return absl::OkStatus();
}

// Uploads the plugin; returns the server's reply or the failed call's text.
absl::StatusOr<v1::SubmitPluginResponse> Upload(v1::Benchmark::Stub& stub,
                                                const SubmitRequest& request,
                                                const PluginFile& file) {
  v1::SubmitPluginHeader header;
  header.set_suite(request.suite);
  header.set_trained_on(request.trained_on);
  header.set_config_json(request.config);
  header.set_metadata_json(request.metadata);
  header = UploadHeader(std::move(header), file);

  grpc::ClientContext context;
  AddBearerToken(context, request.token);
  v1::SubmitPluginResponse response;
  std::unique_ptr<grpc::ClientWriter<v1::SubmitPluginRequest>> writer =
      stub.SubmitPlugin(&context, &response);
  const absl::Status streamed = StreamUpload(
      header, file, [&writer](const v1::SubmitPluginRequest& part) { return writer->Write(part); });
  writer->WritesDone();
  // A server that refuses the upload closes the stream early: its status explains the broken
  // write better than the write does.
  const grpc::Status status = writer->Finish();
  if (!status.ok()) return absl::UnavailableError(GrpcStatusText(status));
  if (!streamed.ok()) return streamed;
  return response;
}

// Follows the submission's progress until the server ends the stream; a progress bar on a
// terminal, status changes on stderr.
grpc::Status Watch(v1::Benchmark::Stub& stub, const SubmitRequest& request, int64_t id) {
  grpc::ClientContext context;
  AddBearerToken(context, request.token);
  v1::WatchSubmissionRequest watch;
  watch.set_id(id);
  std::unique_ptr<grpc::ClientReader<v1::SubmissionProgress>> reader =
      stub.WatchSubmission(&context, watch);
  ProgressBar bar(absl::StrCat("submission ", id), 0);
  v1::SubmissionProgress progress;
  v1::SubmissionStatus last_status = v1::SUBMISSION_STATUS_UNSPECIFIED;
  std::string last_split;
  while (reader->Read(&progress)) {
    if (progress.scenes_total() > 0) bar.SetTotal(progress.scenes_total());
    bar.Update(progress.scenes_done(), progress.scenes_failed());
    if (progress.status() != last_status || progress.split() != last_split) {
      std::string line =
          absl::StrCat("submission ", id, ": ", SubmissionStatusName(progress.status()));
      if (progress.status() == v1::SUBMISSION_STATUS_QUEUED) {
        absl::StrAppend(&line, ", ", progress.queue_position(), " ahead");
      } else if (!progress.split().empty()) {
        absl::StrAppend(&line, ", split ", progress.split());
      }
      bar.Print(line);
      last_status = progress.status();
      last_split = progress.split();
    }
  }
  bar.Finish();
  return reader->Finish();
}

int RunSubmit(const SubmitRequest& request) {
  if (absl::Status flags = CheckJsonFlags(request); !flags.ok()) {
    return Fail(kSubmitExitUsage, std::string(flags.message()));
  }
  absl::StatusOr<PluginFile> file = ReadPluginFile(request.plugin);
  if (!file.ok()) return Fail(kSubmitExitUsage, std::string(file.status().message()));

  const std::unique_ptr<v1::Benchmark::Stub> stub =
      v1::Benchmark::NewStub(OpenServerChannel(request.server));
  absl::StatusOr<v1::SubmitPluginResponse> submitted = Upload(*stub, request, *file);
  if (!submitted.ok()) {
    return Fail(kSubmitExitFailed, absl::StrCat("upload to ", request.server, ": ",
                                                std::string(submitted.status().message())));
  }
  const int64_t id = submitted->submission_id();
  if (!request.wait) {
    if (request.json) {
      std::cout << DumpJson({{"submission_id", id},
                             {"status", SubmissionStatusName(submitted->status())}},
                            2)
                << "\n";
    } else {
      std::cout << id << "\n";
    }
    return 0;
  }
  if (!request.json) std::cout << id << std::endl;

  if (grpc::Status watched = Watch(*stub, request, id); !watched.ok()) {
    return Fail(kSubmitExitFailed,
                absl::StrCat("watching submission ", id, ": ", GrpcStatusText(watched)));
  }
  grpc::ClientContext context;
  SetUnaryDeadline(context);
  v1::GetSubmissionRequest get;
  get.set_id(id);
  v1::Submission submission;
  if (grpc::Status got = stub->GetSubmission(&context, get, &submission); !got.ok()) {
    return Fail(kSubmitExitFailed,
                absl::StrCat("reading submission ", id, ": ", GrpcStatusText(got)));
  }
  std::cout << (request.json ? DumpJson(SubmissionToJson(submission), 2) + "\n"
                             : SubmissionToText(submission));
  switch (submission.status()) {
    case v1::SUBMISSION_STATUS_FINISHED:
      return 0;
    case v1::SUBMISSION_STATUS_FAILED:
      return Fail(kSubmitExitFailed,
                  absl::StrCat("submission ", id, " failed: ", submission.failure_reason()));
    default:
      return Fail(kSubmitExitFailed,
                  absl::StrCat("the server ended the watch of submission ", id, " while it was ",
                               SubmissionStatusName(submission.status())));
  }
}

}  // namespace

void AddSubmitCommand(CLI::App& app, int& exit_code) {
  auto request = std::make_shared<SubmitRequest>();
  CLI::App* command = app.add_subcommand(
      "submit",
      "Upload a predictor plugin to a trajbench server for evaluation on a suite. Prints the "
      "submission id; with --wait follows it to the end and prints its results (--json: the "
      "document `trajbench status ID --json` prints). Exit 0 submitted / finished, 2 usage, 3 "
      "refused, unreachable or failed");
  command->add_option("--server", request->server, "Server address, e.g. 127.0.0.1:50051")
      ->required();
  command->add_option("--token", request->token, "Bearer token (trajbench admin token create)")
      ->required();
  command->add_option("--plugin", request->plugin, "Predictor plugin shared library")->required();
  command->add_option("--config", request->config, "Plugin config (JSON)");
  command->add_option("--suite", request->suite, "Suite to evaluate on")->required();
  command->add_option("--trained-on", request->trained_on,
                      "What the model was trained on, e.g. a2-train");
  command->add_option("--metadata", request->metadata,
                      "Free-form JSON object (paper, code URL, ...)");
  command->add_flag("--wait", request->wait,
                    "Follow the evaluation (progress bar on a terminal) until it ends");
  command->add_flag("--json", request->json, "Print JSON instead of text");
  command->callback([request, &exit_code] { exit_code = RunSubmit(*request); });
}

}  // namespace trajbench::cli
