#include "clients/cli/serve_command.h"

#include <csignal>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "absl/strings/str_cat.h"
#include "clients/cli/eval_report.h"
#include "server/rpc/server.h"

namespace trajbench::cli {
namespace {

volatile std::sig_atomic_t stop_requested = 0;

void RequestStop(int) { stop_requested = 1; }

struct ServeRequest {
  rpc::ServerOptions options;
  std::string port_file;
  int64_t max_plugin_mb = 256;
  double drain_timeout_s = 30.0;
};

// The host part of ADDRESS ("127.0.0.1:0" -> "127.0.0.1"; "[::1]:0" -> "[::1]").
std::string HostOf(const std::string& address) {
  const size_t colon = address.rfind(':');
  return colon == std::string::npos ? address : address.substr(0, colon);
}

int RunServe(ServeRequest request) {
  request.options.max_plugin_bytes = request.max_plugin_mb << 20;
  request.options.drain_timeout_ms = static_cast<int>(request.drain_timeout_s * 1000.0);
  struct sigaction action = {};
  action.sa_handler = RequestStop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);

  absl::StatusOr<std::unique_ptr<rpc::BenchmarkServer>> server =
      rpc::BenchmarkServer::Start(request.options);
  if (!server.ok()) {
    std::cerr << "trajbench serve: " << server.status().message() << "\n";
    return 1;
  }
  const std::string listening =
      absl::StrCat(HostOf(request.options.address), ":", (*server)->port());
  std::cout << "trajbench serve: listening on " << listening << std::endl;
  if (!request.port_file.empty()) {
    const absl::Status written =
        WriteFileAtomically(request.port_file, absl::StrCat((*server)->port(), "\n"));
    if (!written.ok()) {
      std::cerr << "trajbench serve: " << written.message() << "\n";
      (*server)->Shutdown();
      return 1;
    }
  }
  while (stop_requested == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::cout << "trajbench serve: shutting down" << std::endl;
  (*server)->Shutdown();
  std::cout << "trajbench serve: stopped" << std::endl;
  return 0;
}

}  // namespace

void AddServeCommand(CLI::App& app, int& exit_code) {
  auto request = std::make_shared<ServeRequest>();
  CLI::App* serve = app.add_subcommand("serve", "Run the benchmark server (gRPC)");
  serve->add_option("--config", request->options.config_path, "Server configuration (suites) JSON")
      ->required();
  serve->add_option("--db", request->options.db_path, "SQLite database (created when absent)")
      ->required();
  serve
      ->add_option("--data-dir", request->options.data_dir,
                   "Directory for uploaded plugins (created when absent)")
      ->required();
  serve->add_option("--address", request->options.address, "Listening address, host:port")
      ->default_val("127.0.0.1:50051");
  serve->add_option("--port-file", request->port_file, "Write the bound port here once serving");
  serve
      ->add_option("--workers", request->options.evaluation_workers,
                   "Plugin submissions evaluated at once")
      ->default_val(1)
      ->check(CLI::Range(1, 64));
  serve
      ->add_option("--max-per-day", request->options.limits.max_per_day,
                   "Submissions per user in 24 h")
      ->default_val(20)
      ->check(CLI::Range(1, 1000000));
  serve
      ->add_option("--max-concurrent", request->options.limits.max_concurrent,
                   "Queued + running submissions per user")
      ->default_val(2)
      ->check(CLI::Range(1, 1000000));
  serve
      ->add_option("--max-concurrent-scores", request->options.max_concurrent_scores,
                   "ScoreSubmission calls scored at once (server-wide)")
      ->default_val(2)
      ->check(CLI::Range(1, 64));
  serve->add_option("--max-plugin-mb", request->max_plugin_mb, "Largest plugin upload, MiB")
      ->default_val(256)
      ->check(CLI::Range(1, 4096));
  serve
      ->add_option("--drain-timeout-s", request->drain_timeout_s,
                   "Graceful shutdown: seconds running evaluations get to finish")
      ->default_val(30.0)
      ->check(CLI::Range(0.0, 86400.0));
  serve
      ->add_option("--remote-deadline-ms", request->options.remote_deadline_ms,
                   "Remote evaluation: per-scene deadline")
      ->default_val(10000)
      ->check(CLI::Range(1, 3600000));
  serve->callback([request, &exit_code] { exit_code = RunServe(*request); });
}

}  // namespace trajbench::cli
