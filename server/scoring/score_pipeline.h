// The scoring pipeline behind `trajbench score` and the server's ScoreSubmission: an official
// challenge submission against ground truth in the dataset's native files, streamed so that the WO
// validation set (44,102 scenarios, a ~30 GB submission archive) is never held in memory.
//
// The truth paths (WO shards or directories of them, datasets/scene/raw_sources.h) are indexed once
// (scenario_index.h) and the subset is chosen: all; r20p = SelectR20P of the truth ids with
// `subset_seed`; c500 = SelectC500 of the realism meta metric (config `config`) of
// constant-velocity rollouts, computed for every truth scenario first, scenarios whose meta
// metric is not finite being left out of the choice. Then the submission is streamed shard by
// shard (submission_shard_stream.h) and every scenario of the subset is scored by `threads`
// workers fed through a bounded queue (server/eval/producer_workers.h), its truth read at its index
// offset; scenarios of the submission outside the subset are skipped (counted). Both WO formats use
// the native protocol (current step 10, 80 future steps):
// - waymo-sim-agents: each shard parsed as a SimAgentsChallengeSubmission and checked with
//   ValidateSimAgentsSubmission; per scenario SimAgentsLogFromRawScene, RolloutsFromSubmission,
//   ScoreSceneRealism with the chosen config. Metrics: MetricAccumulator's aggregate of the
//   RealismToSceneMetrics rows, i.e. for each Waymo field the plain mean over the scored
//   scenarios where it is defined (a NaN field is left out).
// - waymo-motion: each shard parsed as a MotionChallengeSubmission and checked with
//   ValidateMotionSubmission; per scenario ScoreMotionScenario with the challenge config
//   (MotionMetricsConfig defaults). Metrics: MotionMetricsAccumulator::Values().
//
// Errors (the first one stops the run): a scenario in the submission without truth (NotFound
// naming the scenario and the shard), a scenario twice in the submission (InvalidArgument naming
// both shards), a truth scenario of the subset missing from the submission (FailedPrecondition
// with the count and the first ids: the challenge requires every scenario) unless
// `allow_missing` (then the count is reported and the others are scored), a scenario that does
// not match its truth (InvalidArgument naming the scenario and the shard), an empty subset or no
// scenario scored at all (FailedPrecondition), plus every reading error (naming the file / entry /
// record). The a2 format is scored by a2_score.h.
#ifndef TRAJBENCH_SERVER_SCORING_SCORE_PIPELINE_H_
#define TRAJBENCH_SERVER_SCORING_SCORE_PIPELINE_H_

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "server/metrics/stats/metric_accumulator.h"

namespace trajbench::scoring {

enum class ScoreFormat { kWaymoSimAgents, kWaymoMotion, kArgoverse2 };
enum class ScoreSubset { kAll, kR20P, kC500 };

// "waymo-sim-agents", "waymo-motion", "a2"; InvalidArgument naming the known ones otherwise.
absl::StatusOr<ScoreFormat> ParseScoreFormat(std::string_view name);
std::string ScoreFormatName(ScoreFormat format);
// "all", "r20p", "c500"; InvalidArgument naming the known ones otherwise.
absl::StatusOr<ScoreSubset> ParseScoreSubset(std::string_view name);
std::string ScoreSubsetName(ScoreSubset subset);

struct ScoreOptions {
  ScoreFormat format = ScoreFormat::kWaymoSimAgents;
  std::vector<std::string> truth_paths;
  std::vector<std::string> submission_paths;
  std::string config = "2025";  // realism_config.h name
  ScoreSubset subset = ScoreSubset::kAll;
  uint64_t subset_seed = 0;  // r20p only
  int threads = 1;
  bool allow_missing = false;
};

struct ScoreResult {
  ScoreFormat format = ScoreFormat::kWaymoSimAgents;
  std::string config;
  ScoreSubset subset = ScoreSubset::kAll;
  int64_t truth_scenarios = 0;            // in the truth index
  int64_t subset_scenarios = 0;           // chosen by the subset (all: every truth scenario)
  int64_t scenarios = 0;                  // scored
  int64_t missing_scenarios = 0;          // of the subset, absent from the submission
  int64_t skipped_scenarios = 0;          // in the submission, outside the subset
  int64_t dropped_scenarios = 0;          // a2: scenes the homogenization protocol drops
  std::map<std::string, double> metrics;  // key -> dataset value
  // key -> seeded bootstrap 95 % interval over the scored scenarios (formats whose metrics are
  // means over scenarios: waymo-sim-agents and a2; the motion mAP is a dataset-level value).
  std::map<std::string, std::pair<double, double>> intervals;
  std::vector<std::string> subset_ids;  // the chosen scenario ids (r20p, c500; empty for all)
  double seconds = 0.0;
};

// The scenarios of subset `all` (every id) or `r20p` (SelectR20P with `seed`) of `ids`;
// InvalidArgument for c500, which needs the constant-velocity scores.
absl::StatusOr<std::set<std::string>> SelectIdSubset(ScoreSubset subset,
                                                     std::vector<std::string> ids, uint64_t seed);

// Counts the scenarios of `subset` absent from `seen` (scenario id -> the file it came from) into
// `*missing`; FailedPrecondition with the count and the first ids when there is one.
absl::Status MissingScenariosError(const std::set<std::string>& subset,
                                   const std::map<std::string, std::string>& seen,
                                   int64_t* missing);

// Fills result->metrics with the accumulator's aggregate and result->intervals with its bootstrap
// intervals (1000 replicates, seed `seed`).
absl::Status SetAggregateMetrics(const metrics::MetricAccumulator& accumulator, uint64_t seed,
                                 ScoreResult* result);

// `progress(stage, done, total)` is called as work finishes, from any thread, with the stages
// "index" (truth shards), "constant velocity" (c500 only: scenarios) and "score" (scenarios of
// the subset).
using ScoreProgress = std::function<void(const std::string&, int64_t, int64_t)>;

absl::StatusOr<ScoreResult> RunScore(const ScoreOptions& options,
                                     const ScoreProgress& progress = {});

}  // namespace trajbench::scoring

#endif  // TRAJBENCH_SERVER_SCORING_SCORE_PIPELINE_H_
