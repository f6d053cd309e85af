// `trajbench remote-eval`.
#ifndef TRAJBENCH_CLIENTS_CLI_REMOTE_EVAL_COMMAND_H_
#define TRAJBENCH_CLIENTS_CLI_REMOTE_EVAL_COMMAND_H_

#include <CLI/CLI.hpp>

namespace trajbench::cli {

void AddRemoteEvalCommand(CLI::App& app, int& exit_code);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_REMOTE_EVAL_COMMAND_H_
