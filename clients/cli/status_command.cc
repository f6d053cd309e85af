#include "clients/cli/status_command.h"

#include <grpcpp/grpcpp.h>

#include <iostream>
#include <memory>
#include <string>

#include "clients/cli/call_deadline.h"
#include "clients/cli/eval_report.h"
#include "clients/cli/server_channel.h"
#include "clients/cli/submission_render.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::cli {
namespace {

// Exit status: 0 printed, 2 usage, 3 the call failed (unknown id: NOT_FOUND).
constexpr int kStatusExitUsage = 2;
constexpr int kStatusExitFailed = 3;

struct StatusRequest {
  std::string server;
  int64_t id = 0;
  bool has_id = false;
  bool per_scene = false;
  std::string suite;
  int32_t limit = 0;
  bool json = false;
};

int CallFailed(const StatusRequest& request, const grpc::Status& status) {
  std::cerr << "trajbench status: " << request.server << ": " << GrpcStatusText(status) << "\n";
  return kStatusExitFailed;
}

int ShowSubmission(v1::Benchmark::Stub& stub, const StatusRequest& request) {
  v1::GetSubmissionRequest query;
  query.set_id(request.id);
  query.set_per_scene(request.per_scene);
  grpc::ClientContext context;
  SetUnaryDeadline(context);
  v1::Submission submission;
  if (grpc::Status status = stub.GetSubmission(&context, query, &submission); !status.ok()) {
    return CallFailed(request, status);
  }
  std::cout << (request.json ? DumpJson(SubmissionToJson(submission), 2) + "\n"
                             : SubmissionToText(submission));
  return 0;
}

int ListLatest(v1::Benchmark::Stub& stub, const StatusRequest& request) {
  v1::ListSubmissionsRequest query;
  query.set_suite(request.suite);
  query.set_limit(request.limit);
  grpc::ClientContext context;
  SetUnaryDeadline(context);
  v1::ListSubmissionsResponse list;
  if (grpc::Status status = stub.ListSubmissions(&context, query, &list); !status.ok()) {
    return CallFailed(request, status);
  }
  std::cout << (request.json ? DumpJson(SubmissionListToJson(list), 2) + "\n"
                             : SubmissionListToTable(list));
  return 0;
}

int RunStatus(const StatusRequest& request) {
  if (request.has_id && request.id < 1) {
    std::cerr << "trajbench status: submission id " << request.id << ": must be >= 1\n";
    return kStatusExitUsage;
  }
  if (request.limit < 0) {
    std::cerr << "trajbench status: --limit " << request.limit << ": must be >= 0\n";
    return kStatusExitUsage;
  }
  const std::unique_ptr<v1::Benchmark::Stub> stub =
      v1::Benchmark::NewStub(OpenServerChannel(request.server));
  return request.has_id ? ShowSubmission(*stub, request) : ListLatest(*stub, request);
}

}  // namespace

void AddStatusCommand(CLI::App& app, int& exit_code) {
  auto request = std::make_shared<StatusRequest>();
  CLI::App* command = app.add_subcommand(
      "status",
      "Show a submission (status, failure reason, per split metrics with 95 % intervals, "
      "deltas; --per-scene: the ID split's scenes), or without ID the latest submissions. "
      "--json: the submission document (keys as in clients/cli/submission_render.h) or "
      "{total, submissions: [...]}. Exit 0, 2 usage, 3 the call failed");
  command->add_option("--server", request->server, "Server address, e.g. 127.0.0.1:50051")
      ->required();
  CLI::Option* id = command->add_option("id", request->id, "Submission id");
  CLI::Option* per_scene = command->add_flag("--per-scene", request->per_scene,
                                             "Include the ID split's per-scene results");
  per_scene->needs(id);
  CLI::Option* suite =
      command->add_option("--suite", request->suite, "Without ID: only this suite's");
  CLI::Option* limit =
      command->add_option("--limit", request->limit, "Without ID: at most this many (0: 50)");
  suite->excludes(id);
  limit->excludes(id);
  command->add_flag("--json", request->json, "Print JSON");
  command->callback([request, id, &exit_code] {
    request->has_id = id->count() > 0;
    exit_code = RunStatus(*request);
  });
}

}  // namespace trajbench::cli
