// What every RPC handler of the benchmark service shares: the options the server was started with,
// the store, the suites, the live progress of running submissions and the stop flag. The server
// (server.h) owns all of it; handlers get a ServerState of pointers that outlive every call.
#ifndef TRAJBENCH_SERVER_RPC_SERVER_STATE_H_
#define TRAJBENCH_SERVER_RPC_SERVER_STATE_H_

#include <atomic>
#include <cstdint>
#include <string>

#include "server/rpc/progress_board.h"
#include "server/store/store.h"
#include "server/suites/suite_config.h"

namespace trajbench::rpc {

struct ServerOptions {
  std::string address = "127.0.0.1:0";  // loopback unless told otherwise; port 0: any free port
  std::string db_path;
  std::string config_path;
  std::string data_dir;  // uploaded plugins are kept here, named by their sha256
  store::SubmissionLimits limits;
  int evaluation_workers = 1;  // plugin submissions evaluated at once
  int64_t max_plugin_bytes = 256LL << 20;
  int64_t max_score_upload_bytes = 8LL << 30;  // ScoreSubmission: every file together
  int score_threads = 2;
  int max_concurrent_scores = 2;     // ScoreSubmission calls at once; more are RESOURCE_EXHAUSTED
  int max_message_bytes = 64 << 20;  // every gRPC message, both directions
  int remote_max_in_flight = 64;     // RemoteEvaluate: unanswered scene tasks at most
  int remote_deadline_ms = 10000;    // RemoteEvaluate: per scene, task sent -> answer received
  int drain_timeout_ms = 30000;      // graceful shutdown: running evaluations get this long
  std::string plugin_worker_path;    // empty: the plugin host's default lookup
};

struct ServerState {
  const ServerOptions* options = nullptr;
  const suites::ServerConfig* config = nullptr;
  store::Store* store = nullptr;
  ProgressBoard* progress = nullptr;
  const std::atomic<bool>* stopping = nullptr;  // set when a graceful shutdown begins
};

int64_t NowUnixMs();

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_SERVER_STATE_H_
