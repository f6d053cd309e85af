// `trajbench score --truth PATH... --submission FILE... --format waymo-sim-agents|waymo-motion|a2
// [--config 2024|2025] [--subset all|r20p|c500] [--seed S] [--threads N] [--allow-missing]
// [--json]`: scores an official challenge submission against the ground truth (score_pipeline.h),
// with a progress bar on a terminal. Output: a table of (key, value) lines, or with --json one
// object {"format", "config", "subset", "scenarios", "truth_scenarios", "subset_scenarios",
// "missing_scenarios", "skipped_scenarios", "seconds", "metrics": {key: value}} where the keys are
// the Waymo field names (metametric, kinematic_metrics, ...) for Sim Agents and the
// MotionMetricsAccumulator keys (waymo.minADE, ...) for motion. --config applies to the realism
// scores (Sim Agents, and the c500 choice).
// Exit code 1 when scoring fails (the error on stderr), 2 on a usage error.
#ifndef TRAJBENCH_CLIENTS_CLI_SCORE_COMMAND_H_
#define TRAJBENCH_CLIENTS_CLI_SCORE_COMMAND_H_

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "server/scoring/score_pipeline.h"

namespace trajbench::cli {

nlohmann::json ScoreResultToJson(const scoring::ScoreResult& result);

// One "key value" line per entry: the run description, then the metrics: the Sim Agents fields in
// the order of SceneRealism, other keys (e.g. the motion metrics) after them in name order.
std::string FormatScoreTable(const scoring::ScoreResult& result);

// Registers `score` under `app`; the callback stores its exit code in `exit_code`.
void AddScoreCommand(CLI::App& app, int& exit_code);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_SCORE_COMMAND_H_
