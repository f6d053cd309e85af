// `trajbench analyze`.
#ifndef TRAJBENCH_CLIENTS_CLI_ANALYZE_COMMAND_H_
#define TRAJBENCH_CLIENTS_CLI_ANALYZE_COMMAND_H_

#include <CLI/CLI.hpp>

namespace trajbench::cli {

void AddAnalyzeCommand(CLI::App& app, int& exit_code);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_ANALYZE_COMMAND_H_
