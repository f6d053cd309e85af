#include "clients/cli/leaderboard_command.h"

#include <grpcpp/grpcpp.h>

#include <iostream>
#include <memory>
#include <string>

#include "clients/cli/call_deadline.h"
#include "clients/cli/eval_report.h"
#include "clients/cli/leaderboard_render.h"
#include "clients/cli/server_channel.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::cli {
namespace {

// Exit status: 0 printed, 2 usage, 3 the call failed.
constexpr int kLeaderboardExitUsage = 2;
constexpr int kLeaderboardExitFailed = 3;

struct LeaderboardRequest {
  std::string server;
  std::string suite;
  std::string metric;
  std::string order;
  int32_t limit = 0;
  int32_t offset = 0;
  bool json = false;
  bool markdown = false;
};

int RunLeaderboard(const LeaderboardRequest& request) {
  if (!request.order.empty() && request.order != "asc" && request.order != "desc") {
    std::cerr << "trajbench leaderboard: --order " << request.order << ": asc or desc\n";
    return kLeaderboardExitUsage;
  }
  if (request.limit < 0 || request.offset < 0) {
    std::cerr << "trajbench leaderboard: --limit and --offset must be >= 0\n";
    return kLeaderboardExitUsage;
  }
  const std::unique_ptr<v1::Benchmark::Stub> stub =
      v1::Benchmark::NewStub(OpenServerChannel(request.server));
  v1::GetLeaderboardRequest query;
  query.set_suite(request.suite);
  query.set_metric(request.metric);
  query.set_order(request.order);
  query.set_limit(request.limit);
  query.set_offset(request.offset);
  grpc::ClientContext context;
  SetUnaryDeadline(context);
  v1::Leaderboard board;
  if (grpc::Status status = stub->GetLeaderboard(&context, query, &board); !status.ok()) {
    std::cerr << "trajbench leaderboard: " << request.server << ": " << GrpcStatusText(status)
              << "\n";
    return kLeaderboardExitFailed;
  }
  if (request.json) {
    std::cout << DumpJson(LeaderboardToJson(board), 2) << "\n";
  } else if (request.markdown) {
    std::cout << LeaderboardToMarkdown(board);
  } else {
    std::cout << LeaderboardToTable(board);
  }
  return 0;
}

}  // namespace

void AddLeaderboardCommand(CLI::App& app, int& exit_code) {
  auto request = std::make_shared<LeaderboardRequest>();
  CLI::App* command = app.add_subcommand(
      "leaderboard",
      "Print a suite's leaderboard: rank, model, user, trained on, per metric ID / OoD / Delta / "
      "Delta %, params, inference ms p50 / p95. --json prints {suite, metric, order, total, "
      "rows: [{rank, submission_id, name, version, user, trained_on, kind, parameter_count, "
      "predict_ms_p50, predict_ms_p95, finished_unix_ms, ranked_value, metrics: {METRIC: {id, "
      "id_ci95, ood, ood_ci95, delta, delta_percent}}}]} (null for values that are not "
      "finite). Exit 0, 2 usage, 3 the call failed");
  command->add_option("--server", request->server, "Server address, e.g. 127.0.0.1:50051")
      ->required();
  command->add_option("--suite", request->suite, "Suite name")->required();
  command->add_option("--metric", request->metric,
                      "Ranking metric <id|ood|delta>.<metric> (default: the suite's headline)");
  command->add_option("--order", request->order, "asc or desc (default: the suite's)");
  command->add_option("--limit", request->limit, "Rows (0: the server's default, 50)");
  command->add_option("--offset", request->offset, "Rows to skip");
  CLI::Option* json = command->add_flag("--json", request->json, "Print JSON");
  CLI::Option* markdown = command->add_flag("--markdown", request->markdown,
                                            "Print a Markdown table with the 95 % intervals");
  json->excludes(markdown);
  command->callback([request, &exit_code] { exit_code = RunLeaderboard(*request); });
}

}  // namespace trajbench::cli
