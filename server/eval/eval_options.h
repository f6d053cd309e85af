// What an evaluation run (evaluator.h) is asked to do: the task and horizon to score, the mode
// and rollout counts requested from the predictor, the scene subset, the seed, the worker count,
// what to do when a scene fails, and the scoring switches.
//
// Names: FailurePolicy "fail" | "count"; SubsetKind "all" | "r20p" | "c500". The Parse functions
// return InvalidArgument naming the known names for anything else.
#ifndef TRAJBENCH_SERVER_EVAL_EVAL_OPTIONS_H_
#define TRAJBENCH_SERVER_EVAL_EVAL_OPTIONS_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "datasets/homogenize/task.h"

namespace trajbench::eval {

// kFail: the first failed scene stops the run with its error. kCountFailed: a failed scene is
// recorded and the run goes on (up to EvalOptions::max_failures).
enum class FailurePolicy { kFail, kCountFailed };
enum class SubsetKind { kAll, kR20P, kC500 };

absl::StatusOr<FailurePolicy> ParseFailurePolicy(std::string_view name);
std::string FailurePolicyName(FailurePolicy policy);
absl::StatusOr<SubsetKind> ParseSubsetKind(std::string_view name);
std::string SubsetKindName(SubsetKind subset);

// `progress(done, failed, total)`: scenes finished (scored or failed), of them failed, scenes to
// predict. Called from any worker thread.
using EvalProgress = std::function<void(int64_t done, int64_t failed, int64_t total)>;

struct EvalOptions {
  std::optional<homogenize::Task> task;  // default: the cache's task; must equal it
  // Default: the cache's horizon. Shorter: the truth is cut to its first horizon_steps future
  // steps (the final step of FDE-type metrics becomes step horizon_steps). Longer: refused.
  std::optional<int> horizon_steps;
  int num_modes = 6;      // requested for marginal / joint
  int num_rollouts = 32;  // requested for sim agents
  SubsetKind subset = SubsetKind::kAll;
  uint64_t seed = 0;  // subset choice (r20p), bootstrap intervals, request seeds
  int threads = 1;
  FailurePolicy policy = FailurePolicy::kFail;
  std::optional<int64_t> max_failures;  // kCountFailed: more failed scenes than this stop the run
  bool stationary_postprocess = true;   // thesis 5.3.8, applied to every prediction before scoring
  std::string realism_config = "2024";  // sim-agents scores and the c500 choice
  double miss_threshold = 2.0;          // metres, marginal and joint
  EvalProgress progress;
};

}  // namespace trajbench::eval

#endif  // TRAJBENCH_SERVER_EVAL_EVAL_OPTIONS_H_
