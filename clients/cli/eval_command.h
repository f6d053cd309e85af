// `trajbench eval --plugin LIB [--plugin-config JSON] --data CACHE [--data OOD_CACHE] [--task T]
// [--horizon N] [--subset all|r20p|c500] [--seed S] [--isolation process|inprocess]
// [--threads N] [--deadline-ms 10000] [--memory-limit-mb 8192] [--max-restarts 16]
// [--on-failure fail|count] [--max-failures N]
// [--no-postprocess] [--modes 6] [--rollouts 32] [--config 2024] [--out FILE]
// [--format json|markdown|junit] [--fail-if EXPR ...] [--per-scene FILE]`: evaluates a predictor
// plugin on a scene cache (server/eval/evaluator.h), or on an ID and an OoD cache with one plugin
// (opened with `threads` instances) and the deltas between them. A progress bar per cache
// ("eval <cache stem>", with failures) shows on a terminal. The report (eval_report.h) goes to
// stdout, or to --out FILE written atomically; --per-scene FILE gets the per-scene JSON lines.
// --horizon 0 (the default) is the cache's horizon. The JSON report records the requested host
// limits (isolation, deadline, memory limit, restarts) under "sandbox".
// Exit status: 0 ok; 1 a --fail-if threshold crossed (after the whole report is written); 2 a
// usage error; 3 the evaluation failed (plugin not loaded, policy fail, cache unreadable, ...):
// the error goes to stderr and, with --format junit, a JUnit document with one errored testcase
// carrying it goes to --out or stdout.
#ifndef TRAJBENCH_CLIENTS_CLI_EVAL_COMMAND_H_
#define TRAJBENCH_CLIENTS_CLI_EVAL_COMMAND_H_

#include <CLI/CLI.hpp>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "clients/cli/eval_report.h"
#include "server/eval/eval_options.h"
#include "server/predictor/predictor.h"

namespace trajbench::cli {

inline constexpr int kEvalExitOk = 0;
inline constexpr int kEvalExitThresholdCrossed = 1;
inline constexpr int kEvalExitUsage = 2;
inline constexpr int kEvalExitFailed = 3;

struct EvalRequest {
  std::string plugin;
  std::string plugin_config = "{}";
  std::vector<std::string> data;  // one cache, or the ID and the OoD cache
  std::string task;               // empty: the cache's
  int horizon = 0;                // 0: the cache's
  std::string subset = "all";
  uint64_t seed = 0;
  std::string isolation = "process";
  int threads = 1;
  int64_t deadline_ms = 10000;
  int64_t memory_limit_mb = 8192;  // address space of each worker (process isolation)
  int64_t max_restarts = 16;       // worker restarts before the plugin counts as unavailable
  std::string on_failure = "fail";
  int64_t max_failures = -1;  // < 0: unlimited
  bool no_postprocess = false;
  int modes = 6;
  int rollouts = 32;
  std::string config = "2024";
  std::string out;  // empty: stdout
  std::string format = "json";
  std::vector<std::string> fail_if;
  std::string per_scene;  // empty: not written
};

// The run options and parsed thresholds of a request; InvalidArgument (a usage error) naming the
// offending flag.
struct EvalPlan {
  eval::EvalOptions options;
  std::vector<FailIf> fail_if;
};
absl::StatusOr<EvalPlan> PlanEval(const EvalRequest& request);

// Evaluates with an opened predictor, writes the report and returns the exit status; `err` gets
// the error of a failed run or of an unwritable output.
int RunEvalWithPredictor(const EvalRequest& request, const EvalPlan& plan,
                         predictor::Predictor& predictor, std::ostream& out, std::ostream& err);

// Registers `eval` under `app`; the callback stores its exit code in `exit_code`.
void AddEvalCommand(CLI::App& app, int& exit_code);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_EVAL_COMMAND_H_
