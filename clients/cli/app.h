// The `trajbench` command line: one binary, one subcommand per job.
#ifndef TRAJBENCH_CLIENTS_CLI_APP_H_
#define TRAJBENCH_CLIENTS_CLI_APP_H_

namespace trajbench::cli {

// Parses argv, runs the chosen subcommand and returns the process exit code (0 on success, 1 on a
// failed job, 2 on a usage error). Writes results to stdout and errors to stderr.
int RunApp(int argc, char** argv);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_APP_H_
