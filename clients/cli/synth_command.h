// `trajbench synth --domain a2|wo --scenes N --seed S --out DIR`: writes a synthetic dataset in the
// domain's native format (A2 scenario directories, WO TFRecord shards) with a progress bar, and
// prints a JSON summary on stdout. DIR must be new or empty.
#ifndef TRAJBENCH_CLIENTS_CLI_SYNTH_COMMAND_H_
#define TRAJBENCH_CLIENTS_CLI_SYNTH_COMMAND_H_

#include <CLI/CLI.hpp>

namespace trajbench::cli {

// Registers `synth` under `app`; the callback stores its exit code in `exit_code`.
void AddSynthCommand(CLI::App& app, int& exit_code);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_SYNTH_COMMAND_H_
