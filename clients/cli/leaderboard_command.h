// `trajbench leaderboard`.
#ifndef TRAJBENCH_CLIENTS_CLI_LEADERBOARD_COMMAND_H_
#define TRAJBENCH_CLIENTS_CLI_LEADERBOARD_COMMAND_H_

#include <CLI/CLI.hpp>

namespace trajbench::cli {

void AddLeaderboardCommand(CLI::App& app, int& exit_code);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_LEADERBOARD_COMMAND_H_
