// `trajbench demo`: the main job on the embedded defaults. At this stage it fits polynomial
// (Bernstein) representations to a few built-in example trajectories with every fitting method
// and prints them.
#ifndef TRAJBENCH_CLIENTS_CLI_DEMO_COMMAND_H_
#define TRAJBENCH_CLIENTS_CLI_DEMO_COMMAND_H_

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "clients/cli/csv_trajectory.h"

namespace trajbench::cli {

struct ExampleTrajectory {
  std::string name;
  CsvTrajectory samples;
};

// The built-in examples: 5 s at 10 Hz with positions and velocities, observation noise of a few
// centimetres from a fixed seed (deterministic).
std::vector<ExampleTrajectory> BuiltInExamples();

// Registers `demo` under `app`; the callback stores its exit code in `exit_code`.
void AddDemoCommand(CLI::App& app, int& exit_code);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_DEMO_COMMAND_H_
