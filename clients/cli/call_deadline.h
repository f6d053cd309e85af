// The deadline of the client commands' unary calls (suites, submissions, leaderboards): long
// enough for a busy server, short enough that a stuck one does not hang a script.
#ifndef TRAJBENCH_CLIENTS_CLI_CALL_DEADLINE_H_
#define TRAJBENCH_CLIENTS_CLI_CALL_DEADLINE_H_

#include <grpcpp/grpcpp.h>

#include <chrono>

namespace trajbench::cli {

inline constexpr std::chrono::seconds kUnaryCallDeadline{60};

inline void SetUnaryDeadline(grpc::ClientContext& context) {
  context.set_deadline(std::chrono::system_clock::now() + kUnaryCallDeadline);
}

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_CALL_DEADLINE_H_
