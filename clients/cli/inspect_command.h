// `trajbench inspect PATH... [--json]` and `trajbench inspect --dump-rows FILE.parquet`.
//
// PATH may be an A2 scenario directory or scenario parquet (its map JSON is read when it sits
// beside it), a directory holding A2 scenario directories and / or WO shards, a WO scenario
// TFRecord shard, a WO Sim-Agents or motion submission (*.binproto*), an A2 submission parquet, or
// a scene cache. The summary (scene_summary.h) is summed over all paths (cache drop counts
// included; a header field that differs between caches shows as "mixed"); --json prints it as one
// object. A directory is searched for A2 scenario directories and WO shards only. --dump-rows
// prints the canonical row dump of a parquet file (the text the parquet corpus' row_sha256 values
// are computed from).
#ifndef TRAJBENCH_CLIENTS_CLI_INSPECT_COMMAND_H_
#define TRAJBENCH_CLIENTS_CLI_INSPECT_COMMAND_H_

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "clients/cli/scene_summary.h"

namespace trajbench::cli {

// The summary of everything under `paths`; the first unreadable path fails it.
absl::StatusOr<SceneSummary> InspectPaths(const std::vector<std::string>& paths);

// Registers `inspect` under `app`; the callback stores its exit code in `exit_code`.
void AddInspectCommand(CLI::App& app, int& exit_code);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_INSPECT_COMMAND_H_
