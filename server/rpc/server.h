// BenchmarkServer: the benchmark service on a gRPC server, with the store, the suites, the
// progress board and the plugin scheduler it owns.
//
// Start loads the configuration (suites/suite_config.h), opens the store, records every suite,
// recovers from a previous crash (running plugin submissions re-queued, remote ones failed),
// enables health checking and server reflection, sets the message size limits and binds
// `options.address` (port 0: any free port; a failed bind is an error naming the address). The
// health status is SERVING once the server is ready.
//
// Shutdown (also run by the destructor) is graceful: the stopping flag is set and the health
// status NOT_SERVING, the scheduler stops claiming and gives running evaluations
// drain_timeout_ms before failing them, and the gRPC server ends every call within a deadline.
#ifndef TRAJBENCH_SERVER_RPC_SERVER_H_
#define TRAJBENCH_SERVER_RPC_SERVER_H_

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <memory>
#include <mutex>

#include "absl/status/statusor.h"
#include "server/rpc/plugin_scheduler.h"
#include "server/rpc/progress_board.h"
#include "server/rpc/server_state.h"
#include "server/rpc/service.h"
#include "server/store/store.h"
#include "server/suites/suite_config.h"

namespace trajbench::rpc {

class BenchmarkServer {
 public:
  static absl::StatusOr<std::unique_ptr<BenchmarkServer>> Start(ServerOptions options);
  ~BenchmarkServer();
  BenchmarkServer(const BenchmarkServer&) = delete;
  BenchmarkServer& operator=(const BenchmarkServer&) = delete;

  // The bound port.
  int port() const { return port_; }
  void Shutdown();

 private:
  BenchmarkServer() = default;

  ServerOptions options_;
  suites::ServerConfig config_;
  std::unique_ptr<store::Store> store_;
  ProgressBoard progress_;
  std::atomic<bool> stopping_{false};
  std::unique_ptr<PluginScheduler> scheduler_;
  std::unique_ptr<BenchmarkService> service_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  std::mutex shutdown_mutex_;
  bool shut_down_ = false;
};

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_SERVER_H_
