// Test helper: `trajbench serve` (TRAJBENCH_BINARY_PATH) as a child process on 127.0.0.1 port 0,
// its port read from --port-file, stopped with a signal, and waited for with a timeout.
#ifndef TRAJBENCH_TESTS_UNIT_RPC_SERVER_PROCESS_H_
#define TRAJBENCH_TESTS_UNIT_RPC_SERVER_PROCESS_H_

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tests/unit/rpc/rpc_test_bench.h"

namespace trajbench::rpc::testing {

class ServerProcess {
 public:
  // Starts the server on `bench` and waits up to 60 s for its port file; port() is 0 on failure.
  explicit ServerProcess(const Bench& bench, double drain_timeout_s = 30.0) {
    port_file_ = bench.dir + "/port";
    std::filesystem::remove(port_file_);
    const std::vector<std::string> args = {TRAJBENCH_BINARY_PATH,
                                           "serve",
                                           "--config",
                                           bench.config_path,
                                           "--db",
                                           bench.db_path,
                                           "--data-dir",
                                           bench.data_dir,
                                           "--address",
                                           "127.0.0.1:0",
                                           "--port-file",
                                           port_file_,
                                           "--max-concurrent",
                                           "50",
                                           "--drain-timeout-s",
                                           std::to_string(drain_timeout_s)};
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setenv("TRAJBENCH_PLUGIN_WORKER", TRAJBENCH_PLUGIN_WORKER_PATH, 1);
      std::vector<char*> argv;
      for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      std::ifstream in(port_file_);
      int port = 0;
      if (in >> port && port > 0) {
        port_ = port;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  ~ServerProcess() {
    if (pid_ > 0 && !exit_status_.has_value()) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }

  int port() const { return port_; }
  void Signal(int signal) { ::kill(pid_, signal); }

  // The wait status once the process ended within `timeout`; none otherwise.
  std::optional<int> WaitForExit(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!exit_status_.has_value() && std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exit_status_ = status;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return exit_status_;
  }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  std::string port_file_;
  std::optional<int> exit_status_;
};

}  // namespace trajbench::rpc::testing

#endif  // TRAJBENCH_TESTS_UNIT_RPC_SERVER_PROCESS_H_
