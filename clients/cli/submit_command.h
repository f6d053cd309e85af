// `trajbench submit`.
#ifndef TRAJBENCH_CLIENTS_CLI_SUBMIT_COMMAND_H_
#define TRAJBENCH_CLIENTS_CLI_SUBMIT_COMMAND_H_

#include <CLI/CLI.hpp>

namespace trajbench::cli {

void AddSubmitCommand(CLI::App& app, int& exit_code);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_SUBMIT_COMMAND_H_
