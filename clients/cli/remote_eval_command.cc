#include "clients/cli/remote_eval_command.h"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "clients/cli/eval_report.h"
#include "clients/cli/progress_bar.h"
#include "clients/cli/remote_eval_client.h"
#include "clients/cli/server_channel.h"
#include "clients/cli/submission_render.h"
#include "server/plugin_host/plugin_host.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::cli {
namespace {

// Exit status: 0 the evaluation finished, 2 usage, 3 the server refused or the evaluation failed.
constexpr int kRemoteEvalExitUsage = 2;
constexpr int kRemoteEvalExitFailed = 3;

struct RemoteEvalRequest {
  std::string server;
  std::string token;
  std::string suite;
  std::string plugin;
  std::string config = "{}";
  std::string isolation = "process";
  std::string trained_on;
  std::string metadata = "{}";
  int max_in_flight = 16;
  int threads = 4;
  std::string format = "table";
  std::string out;
};

int Fail(int exit_code, const std::string& message) {
  std::cerr << "trajbench remote-eval: " << message << "\n";
  return exit_code;
}

absl::Status CheckRequest(const RemoteEvalRequest& request) {
  if (request.format != "table" && request.format != "json") {
    return absl::InvalidArgumentError(
        absl::StrCat("--format '", request.format, "': table or json expected"));
  }
  if (request.max_in_flight < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("--max-in-flight ", request.max_in_flight, ": >= 1 expected"));
  }
  if (request.threads < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("--threads ", request.threads, ": >= 1 expected"));
  }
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

int RunRemoteEval(const RemoteEvalRequest& request) {
  if (absl::Status valid = CheckRequest(request); !valid.ok()) {
    return Fail(kRemoteEvalExitUsage, std::string(valid.message()));
  }
  absl::StatusOr<plugin_host::Isolation> isolation = plugin_host::ParseIsolation(request.isolation);
  if (!isolation.ok()) {
    return Fail(kRemoteEvalExitUsage,
                absl::StrCat("--isolation: ", std::string(isolation.status().message())));
  }
  plugin_host::PluginHostOptions host;
  host.library_path = request.plugin;
  host.config_json = request.config;
  host.isolation = *isolation;
  host.instances = request.threads;
  absl::StatusOr<std::unique_ptr<predictor::Predictor>> predictor = plugin_host::OpenPlugin(host);
  if (!predictor.ok()) {
    return Fail(kRemoteEvalExitFailed, absl::StrCat("cannot open the plugin ", request.plugin, ": ",
                                                    std::string(predictor.status().message())));
  }
  const predictor::PredictorInfo& info = (*predictor)->info();

  RemoteEvalSettings settings;
  settings.token = request.token;
  settings.threads = request.threads;
  settings.start.set_suite(request.suite);
  settings.start.set_name(info.name);
  settings.start.set_version(info.version);
  settings.start.set_trained_on(request.trained_on);
  settings.start.set_parameter_count(info.parameter_count);
  settings.start.set_metadata_json(request.metadata);
  settings.start.set_max_in_flight(request.max_in_flight);
  ProgressBar bar(absl::StrCat("remote-eval ", request.suite), 0);
  settings.on_progress = [&bar](const trajbench::v1::SubmissionProgress& progress) {
    bar.SetTotal(progress.scenes_total());
    bar.Update(progress.scenes_done(), progress.scenes_failed());
  };

  std::unique_ptr<trajbench::v1::Benchmark::Stub> stub =
      trajbench::v1::Benchmark::NewStub(OpenServerChannel(request.server));
  const RemoteEvalOutcome outcome = RunRemoteEvaluation(*stub, **predictor, settings);
  bar.Finish();
  if (!outcome.status.ok()) return Fail(kRemoteEvalExitFailed, GrpcStatusText(outcome.status));
  if (!outcome.result.has_value()) {
    return Fail(kRemoteEvalExitFailed, "the server ended the call without a result");
  }
  const std::string report = request.format == "json"
                                 ? DumpJson(SubmissionToJson(*outcome.result), 2) + "\n"
                                 : SubmissionToText(*outcome.result);
  if (request.out.empty()) {
    std::cout << report;
  } else if (absl::Status written = WriteFileAtomically(request.out, report); !written.ok()) {
    return Fail(kRemoteEvalExitFailed, std::string(written.message()));
  }
  return 0;
}

}  // namespace

void AddRemoteEvalCommand(CLI::App& app, int& exit_code) {
  auto request = std::make_shared<RemoteEvalRequest>();
  CLI::App* command = app.add_subcommand(
      "remote-eval", "Run a plugin on this machine and evaluate it on a server's suite");
  command->add_option("--server", request->server, "Server address, e.g. 127.0.0.1:50051")
      ->required();
  command->add_option("--token", request->token, "Bearer token (trajbench admin token create)")
      ->required();
  command->add_option("--suite", request->suite, "Suite to evaluate on")->required();
  command->add_option("--plugin", request->plugin, "Predictor plugin shared library")->required();
  command->add_option("--config", request->config, "Plugin config (JSON)");
  command->add_option("--isolation", request->isolation, "process or inprocess");
  command->add_option("--trained-on", request->trained_on, "What the model was trained on");
  command->add_option("--metadata", request->metadata, "Free-form JSON object (paper, code URL)");
  command->add_option("--max-in-flight", request->max_in_flight,
                      "Scene tasks accepted unanswered (the server caps it)");
  command->add_option("--threads", request->threads, "Parallel predictions (= plugin instances)");
  command->add_option("--format", request->format, "table or json");
  command->add_option("--out", request->out, "Write the result here instead of stdout");
  command->callback([request, &exit_code] { exit_code = RunRemoteEval(*request); });
}

}  // namespace trajbench::cli
