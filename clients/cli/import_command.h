// `trajbench import --dataset a2|wo --raw PATH... --task marginal|joint|sim-agents [--horizon N]
// [--threads N] [--split NAME] [--skip-invalid] --out FILE`: homogenizes raw dataset files into a
// scene cache (see import_pipeline.h), with a progress bar on a terminal and a JSON summary on
// stdout: {"scenes_in", "scenes_out", "dropped": {reason: n}, "decisions": {...}, "seconds",
// "scenes_per_second", "out"}.
#ifndef TRAJBENCH_CLIENTS_CLI_IMPORT_COMMAND_H_
#define TRAJBENCH_CLIENTS_CLI_IMPORT_COMMAND_H_

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "clients/cli/import_pipeline.h"

namespace trajbench::cli {

// The JSON summary printed by `import`.
nlohmann::json ImportSummaryToJson(const ImportSummary& summary, const std::string& out);

// Registers `import` under `app`; the callback stores its exit code in `exit_code`.
void AddImportCommand(CLI::App& app, int& exit_code);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_IMPORT_COMMAND_H_
