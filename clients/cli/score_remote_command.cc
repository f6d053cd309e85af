#include "clients/cli/score_remote_command.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <utility>

#include "absl/strings/str_cat.h"
#include "clients/cli/score_command.h"
#include "clients/cli/server_channel.h"
#include "datasets/argoverse2/sha256.h"

namespace trajbench::cli {
namespace {

using trajbench::v1::ScoreSubmissionRequest;

struct ScoreRemoteArguments {
  std::string server;
  std::string token;
  std::string format;
  std::string truth;
  std::vector<std::string> submission;
  std::string config;
  std::string subset = "all";
  uint64_t seed = 0;
  bool allow_missing = false;
  std::string format_out = "table";
};

absl::StatusOr<std::string> ReadWholeFile(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    return absl::NotFoundError(absl::StrCat(path, ": not a regular file"));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot be opened"));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return absl::DataLossError(absl::StrCat(path, ": read error"));
  return bytes;
}

absl::Status SendFile(grpc::ClientWriterInterface<ScoreSubmissionRequest>& writer,
                      const std::string& path) {
  absl::StatusOr<std::string> bytes = ReadWholeFile(path);
  if (!bytes.ok()) return bytes.status();
  ScoreSubmissionRequest message;
  message.mutable_file()->set_name(std::filesystem::path(path).filename().string());
  message.mutable_file()->set_size_bytes(static_cast<int64_t>(bytes->size()));
  message.mutable_file()->set_sha256(argoverse2::Sha256Hex(*bytes));
  if (!writer.Write(message)) return absl::UnavailableError("the server closed the stream");
  for (size_t offset = 0; offset < bytes->size(); offset += kScoreUploadChunkBytes) {
    ScoreSubmissionRequest chunk;
    chunk.set_chunk(bytes->substr(offset, kScoreUploadChunkBytes));
    if (!writer.Write(chunk)) return absl::UnavailableError("the server closed the stream");
  }
  return absl::OkStatus();
}

int RunScoreRemoteCommand(const ScoreRemoteArguments& arguments) {
  ScoreRemoteRequest request;
  request.token = arguments.token;
  request.header.set_format(arguments.format);
  request.header.set_truth(arguments.truth);
  request.header.set_config(arguments.config);
  request.header.set_subset(arguments.subset);
  request.header.set_subset_seed(arguments.seed);
  request.header.set_allow_missing(arguments.allow_missing);
  request.submission_paths = arguments.submission;
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<trajbench::v1::Benchmark::Stub> stub =
      trajbench::v1::Benchmark::NewStub(OpenServerChannel(arguments.server));
  absl::StatusOr<trajbench::v1::ScoreSubmissionResponse> response = ScoreRemotely(*stub, request);
  absl::StatusOr<scoring::ScoreResult> result =
      response.ok() ? ScoreResultFromResponse(*response) : response.status();
  if (!result.ok()) {
    std::cerr << "trajbench score-remote: "
              << GrpcStatusText(grpc::Status(static_cast<grpc::StatusCode>(result.status().code()),
                                             std::string(result.status().message())))
              << "\n";
    return 1;
  }
  result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result->missing_scenarios > 0) {
    std::cerr << "trajbench score-remote: warning: " << result->missing_scenarios
              << " truth scenarios have no entry in the submission (--allow-missing)\n";
  }
  if (arguments.format_out == "json") {
    std::cout << ScoreResultToJson(*result).dump(2) << "\n";
  } else {
    std::cout << FormatScoreTable(*result);
  }
  return 0;
}

}  // namespace

absl::StatusOr<trajbench::v1::ScoreSubmissionResponse> ScoreRemotely(
    trajbench::v1::Benchmark::StubInterface& stub, const ScoreRemoteRequest& request) {
  grpc::ClientContext context;
  AddBearerToken(context, request.token);
  trajbench::v1::ScoreSubmissionResponse response;
  std::unique_ptr<grpc::ClientWriterInterface<ScoreSubmissionRequest>> writer =
      stub.ScoreSubmission(&context, &response);
  ScoreSubmissionRequest header;
  *header.mutable_header() = request.header;
  absl::Status sent = absl::OkStatus();
  if (writer->Write(header)) {
    for (const std::string& path : request.submission_paths) {
      sent = SendFile(*writer, path);
      if (!sent.ok()) break;
    }
  }
  writer->WritesDone();
  const grpc::Status status = writer->Finish();
  if (!status.ok()) {
    return absl::Status(static_cast<absl::StatusCode>(status.error_code()), status.error_message());
  }
  if (!sent.ok()) return sent;
  return response;
}

absl::StatusOr<scoring::ScoreResult> ScoreResultFromResponse(
    const trajbench::v1::ScoreSubmissionResponse& response) {
  scoring::ScoreResult result;
  absl::StatusOr<scoring::ScoreFormat> format = scoring::ParseScoreFormat(response.format());
  if (!format.ok()) return format.status();
  absl::StatusOr<scoring::ScoreSubset> subset = scoring::ParseScoreSubset(response.subset());
  if (!subset.ok()) return subset.status();
  result.format = *format;
  result.subset = *subset;
  result.config = response.config();
  result.truth_scenarios = response.truth_scenarios();
  result.subset_scenarios = response.subset_scenarios();
  result.scenarios = response.scenarios();
  result.missing_scenarios = response.missing_scenarios();
  result.skipped_scenarios = response.skipped_scenarios();
  result.dropped_scenarios = response.dropped_scenarios();
  for (const trajbench::v1::MetricValue& metric : response.metrics()) {
    result.metrics[metric.name()] = metric.value();
    if (metric.has_interval()) {
      result.intervals[metric.name()] = {metric.ci_low(), metric.ci_high()};
    }
  }
  return result;
}

void AddScoreRemoteCommand(CLI::App& app, int& exit_code) {
  auto arguments = std::make_shared<ScoreRemoteArguments>();
  CLI::App* command = app.add_subcommand(
      "score-remote", "Score an official challenge submission against a server's ground truth");
  command->add_option("--server", arguments->server, "Server address (host:port)")->required();
  command->add_option("--token", arguments->token, "Bearer token")->required();
  command->add_option("--format", arguments->format, "waymo-sim-agents, waymo-motion or a2")
      ->required()
      ->check(CLI::IsMember({"waymo-sim-agents", "waymo-motion", "a2"}));
  command->add_option("--truth", arguments->truth, "A truth set the server is configured with")
      ->required();
  command
      ->add_option("--submission", arguments->submission,
                   "Submission files: shards (*.binproto, *.binproto-N-of-M), archives "
                   "(*.tar.gz) or A2 parquet files")
      ->required()
      ->expected(1, -1)
      ->check(CLI::ExistingFile);
  command
      ->add_option("--config", arguments->config,
                   "Sim Agents realism config: 2023, 2024 or 2025 (default: the server's)")
      ->check(CLI::IsMember({"2023", "2024", "2025"}));
  command->add_option("--subset", arguments->subset, "all, r20p (random 20 %) or c500")
      ->default_val("all")
      ->check(CLI::IsMember({"all", "r20p", "c500"}));
  command->add_option("--seed", arguments->seed, "Seed of the r20p sample")->default_val(0);
  command->add_flag("--allow-missing", arguments->allow_missing,
                    "Score a submission that lacks some truth scenarios (reported) instead of "
                    "failing");
  command->add_option("--format-out", arguments->format_out, "table or json")
      ->default_val("table")
      ->check(CLI::IsMember({"table", "json"}));
  command->callback([arguments, &exit_code] { exit_code = RunScoreRemoteCommand(*arguments); });
}

}  // namespace trajbench::cli
