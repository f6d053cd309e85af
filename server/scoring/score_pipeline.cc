#include "server/scoring/score_pipeline.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "datasets/scene/raw_sources.h"
#include "datasets/scene/status_macros.h"
#include "datasets/waymo/motion_submission.h"
#include "datasets/waymo/scenario_index.h"
#include "datasets/waymo/sim_agents_submission.h"
#include "server/eval/aggregate_metrics.h"
#include "server/eval/producer_workers.h"
#include "server/metrics/realism/constant_velocity_rollouts.h"
#include "server/metrics/realism/realism_config.h"
#include "server/metrics/realism/scene_realism.h"
#include "server/metrics/realism/sim_agents_inputs.h"
#include "server/metrics/stats/metric_accumulator.h"
#include "server/metrics/stats/scene_subsets.h"
#include "server/metrics/waymo_motion/motion_metrics_accumulator.h"
#include "server/metrics/waymo_motion/motion_metrics_config.h"
#include "server/metrics/waymo_motion/motion_scenario_score.h"
#include "server/scoring/a2_score.h"
#include "server/scoring/cache_truth.h"
#include "server/scoring/submission_shard_stream.h"

namespace trajbench::scoring {
namespace {

// The WO Sim Agents native protocol: 1.1 s of history (current step 10) and 8 s simulated.
constexpr int kWoCurrentStep = 10;
constexpr int kWoFutureSteps = 80;
// Missing scenario ids named in the error.
constexpr size_t kMissingIdsShown = 5;

size_t QueueCapacity(int threads) { return static_cast<size_t>(2 * std::max(threads, 1)); }

absl::Status Prefixed(const absl::Status& status, const std::string& prefix) {
  return absl::Status(status.code(), absl::StrCat(prefix, ": ", std::string(status.message())));
}

// Progress of one stage, counted from several threads.
class StageCounter {
 public:
  StageCounter(const ScoreProgress& progress, std::string stage, int64_t total)
      : progress_(progress), stage_(std::move(stage)), total_(total) {
    if (progress_) progress_(stage_, 0, total_);
  }
  void Done() {
    const int64_t done = ++done_;
    if (progress_) progress_(stage_, done, total_);
  }

 private:
  const ScoreProgress& progress_;
  std::string stage_;
  int64_t total_;
  std::atomic<int64_t> done_{0};
};

// The truth: WO scenario shards (native protocol) or scene caches (homogenized protocol), the ids
// of its scenarios and the chosen subset of them.
struct Truth {
  std::optional<waymo::ScenarioIndex> index;
  std::optional<CacheTruth> cache;
  std::set<std::string> ids;
  std::set<std::string> subset;
};

// The Sim Agents log of one truth scenario: native (current step 10, 80 steps) from a shard, or
// the homogenized scene of a cache.
absl::StatusOr<metrics::SimAgentsLog> TruthLog(const Truth& truth, const std::string& scenario_id) {
  if (truth.cache) {
    TRAJBENCH_ASSIGN_OR_RETURN(const scene::Scene scene, truth.cache->Read(scenario_id));
    return metrics::SimAgentsLogFromScene(scene);
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const scene::RawScene raw, truth.index->Read(scenario_id));
  return metrics::SimAgentsLogFromRawScene(raw, kWoCurrentStep, kWoFutureSteps);
}

// The meta metric of constant-velocity rollouts for every truth scenario (finite ones only).
absl::StatusOr<std::map<std::string, double>> ConstantVelocityMetaMetrics(
    const Truth& truth, const metrics::RealismConfig& config, int threads,
    const ScoreProgress& progress) {
  std::map<std::string, double> scores;
  std::mutex mutex;
  StageCounter counter(progress, "constant velocity", static_cast<int64_t>(truth.ids.size()));
  const absl::Status status = eval::RunProducerWorkers<std::string>(
      threads, QueueCapacity(threads),
      [&truth](const std::function<bool(std::string)>& push) {
        for (const std::string& scenario_id : truth.ids) {
          if (!push(scenario_id)) break;
        }
        return absl::OkStatus();
      },
      [&](std::string& scenario_id) -> absl::Status {
        const std::string where =
            absl::StrCat("constant-velocity rollouts of scenario '", scenario_id, "'");
        absl::StatusOr<metrics::SimAgentsLog> log = TruthLog(truth, scenario_id);
        if (!log.ok()) return Prefixed(log.status(), where);
        absl::StatusOr<metrics::SceneRealism> realism =
            metrics::ScoreSceneRealism(*log, metrics::ConstantVelocityRollouts(*log), config);
        if (!realism.ok()) return Prefixed(realism.status(), where);
        if (std::isfinite(realism->metametric)) {
          std::lock_guard<std::mutex> lock(mutex);
          scores[scenario_id] = static_cast<double>(realism->metametric);
        }
        counter.Done();
        return absl::OkStatus();
      });
  if (!status.ok()) return status;
  return scores;
}

absl::StatusOr<std::set<std::string>> SelectSubset(const ScoreOptions& options, const Truth& truth,
                                                   const metrics::RealismConfig& config,
                                                   const ScoreProgress& progress) {
  if (options.subset != ScoreSubset::kC500) {
    return SelectIdSubset(options.subset,
                          std::vector<std::string>(truth.ids.begin(), truth.ids.end()),
                          options.subset_seed);
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const auto scores,
                             ConstantVelocityMetaMetrics(truth, config, options.threads, progress));
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<std::string> chosen, metrics::SelectC500(scores));
  return std::set<std::string>(chosen.begin(), chosen.end());
}

// The truth paths when they are all scene caches; none when none is; InvalidArgument for a mix.
absl::StatusOr<std::vector<std::string>> TruthCaches(const std::vector<std::string>& paths) {
  std::vector<std::string> caches;
  for (const std::string& path : paths) {
    if (IsSceneCacheFile(path)) caches.push_back(path);
  }
  if (!caches.empty() && caches.size() != paths.size()) {
    return absl::InvalidArgumentError(absl::StrCat("the truth mixes scene caches (", caches.front(),
                                                   ") with other files: give one kind"));
  }
  return caches;
}

absl::StatusOr<Truth> PrepareTruth(const ScoreOptions& options, const ScoreProgress& progress) {
  Truth truth;
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<std::string> caches,
                             TruthCaches(options.truth_paths));
  if (!caches.empty()) {
    TRAJBENCH_ASSIGN_OR_RETURN(truth.cache, CacheTruth::Open(caches));
    for (const std::string& id : truth.cache->ids()) truth.ids.insert(id);
  } else {
    TRAJBENCH_ASSIGN_OR_RETURN(const scene::RawSources sources,
                               scene::FindRawSources(options.truth_paths));
    if (!sources.a2_scenario_dirs.empty()) {
      return absl::InvalidArgumentError(absl::StrCat(
          sources.a2_scenario_dirs.front(), ": an A2 scenario directory is no truth for ",
          ScoreFormatName(options.format), " (WO scenario shards or scene caches)"));
    }
    TRAJBENCH_ASSIGN_OR_RETURN(
        truth.index,
        waymo::ScenarioIndex::Build(sources.wo_shards, [&progress](int64_t done, int64_t total) {
          if (progress) progress("index", done, total);
        }));
    for (const auto& [id, location] : truth.index->locations()) truth.ids.insert(id);
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const metrics::RealismConfig config,
                             metrics::RealismConfigByName(options.config));
  TRAJBENCH_ASSIGN_OR_RETURN(truth.subset, SelectSubset(options, truth, config, progress));
  if (truth.subset.empty()) {
    return absl::FailedPreconditionError(
        absl::StrCat("the subset ", ScoreSubsetName(options.subset), " of the ", truth.ids.size(),
                     " truth scenarios is empty"));
  }
  return truth;
}

template <typename Scenario>
struct ScenarioItem {
  Scenario scenario;
  std::string source;
};

// Streams the submission, checks which scenarios it covers and scores those of the subset with
// `score` on the worker threads. Fills the counts of `result`.
template <typename Scenario>
absl::Status StreamAndScore(
    const ScoreOptions& options, const Truth& truth,
    const std::function<absl::StatusOr<std::vector<Scenario>>(std::string&, const std::string&)>&
        parse_shard,
    const std::function<absl::Status(ScenarioItem<Scenario>&)>& score,
    const ScoreProgress& progress, ScoreResult* result) {
  result->truth_scenarios = static_cast<int64_t>(truth.ids.size());
  result->subset_scenarios = static_cast<int64_t>(truth.subset.size());
  std::map<std::string, std::string> seen;  // scenario id -> the shard it came from
  StageCounter counter(progress, "score", result->subset_scenarios);
  std::atomic<int64_t> scored{0};
  const auto produce =
      [&](const std::function<bool(ScenarioItem<Scenario>)>& push) -> absl::Status {
    return StreamSubmissionShards(
        options.submission_paths, [&](std::string& bytes, const std::string& source) {
          absl::StatusOr<std::vector<Scenario>> scenarios = parse_shard(bytes, source);
          bytes = std::string();
          if (!scenarios.ok()) return scenarios.status();
          for (Scenario& scenario : *scenarios) {
            const std::string& scenario_id = scenario.scenario_id;
            const auto [it, inserted] = seen.try_emplace(scenario_id, source);
            if (!inserted) {
              return absl::InvalidArgumentError(
                  absl::StrCat("scenario '", scenario_id,
                               "' occurs twice in the submission: ", it->second, " and ", source));
            }
            if (truth.ids.count(scenario_id) == 0) {
              return absl::NotFoundError(
                  absl::StrCat("scenario '", scenario_id, "' of ", source, " is not in the truth"));
            }
            if (truth.subset.count(scenario_id) == 0) {
              ++result->skipped_scenarios;
              continue;
            }
            if (!push(ScenarioItem<Scenario>{std::move(scenario), source})) {
              // A worker failed: its error is the result; stop reading the submission.
              return absl::CancelledError("scoring stopped");
            }
          }
          return absl::OkStatus();
        });
  };
  const auto work = [&](ScenarioItem<Scenario>& item) -> absl::Status {
    const std::string where =
        absl::StrCat("scenario '", item.scenario.scenario_id, "' of ", item.source);
    if (absl::Status status = score(item); !status.ok()) return Prefixed(status, where);
    ++scored;
    counter.Done();
    return absl::OkStatus();
  };
  TRAJBENCH_RETURN_IF_ERROR(eval::RunProducerWorkers<ScenarioItem<Scenario>>(
      options.threads, QueueCapacity(options.threads), produce, work));
  const absl::Status missing =
      MissingScenariosError(truth.subset, seen, &result->missing_scenarios);
  if (!missing.ok() && !options.allow_missing) return missing;
  result->scenarios = scored.load();
  if (result->scenarios == 0) {
    return absl::FailedPreconditionError(
        "no scenario of the submission was scored (none is in the chosen subset)");
  }
  return absl::OkStatus();
}

absl::Status ScoreSimAgents(const ScoreOptions& options, const Truth& truth,
                            const ScoreProgress& progress, ScoreResult* result) {
  using Rollouts = waymo::SimAgentsScenarioRollouts;
  TRAJBENCH_ASSIGN_OR_RETURN(const metrics::RealismConfig config,
                             metrics::RealismConfigByName(options.config));
  result->config = config.name;
  metrics::MetricAccumulator accumulator;
  std::mutex mutex;
  // The challenge's checks (80 steps, ...) apply to native truth; against a cache the rollouts are
  // checked against each scene's own horizon by RolloutsFromSubmission.
  const bool native = !truth.cache.has_value();
  const auto parse = [native](std::string& bytes,
                              const std::string& source) -> absl::StatusOr<std::vector<Rollouts>> {
    TRAJBENCH_ASSIGN_OR_RETURN(waymo::SimAgentsSubmission submission,
                               waymo::ParseSimAgentsSubmission(bytes, source));
    const absl::Status valid =
        native ? waymo::ValidateSimAgentsSubmission(submission) : absl::OkStatus();
    if (!valid.ok()) return Prefixed(valid, source);
    return std::move(submission.scenario_rollouts);
  };
  const auto score = [&](ScenarioItem<Rollouts>& item) -> absl::Status {
    TRAJBENCH_ASSIGN_OR_RETURN(const metrics::SimAgentsLog log,
                               TruthLog(truth, item.scenario.scenario_id));
    TRAJBENCH_ASSIGN_OR_RETURN(const metrics::SimAgentsRollouts rollouts,
                               metrics::RolloutsFromSubmission(item.scenario, log));
    item.scenario = Rollouts();
    TRAJBENCH_ASSIGN_OR_RETURN(const metrics::SceneRealism realism,
                               metrics::ScoreSceneRealism(log, rollouts, config));
    metrics::SceneMetrics row = metrics::RealismToSceneMetrics(realism);
    row.scene_id = log.scenario_id;
    std::lock_guard<std::mutex> lock(mutex);
    return accumulator.Add(row);
  };
  TRAJBENCH_RETURN_IF_ERROR(
      StreamAndScore<Rollouts>(options, truth, parse, score, progress, result));
  return SetAggregateMetrics(accumulator, options.subset_seed, result);
}

absl::Status ScoreWaymoMotion(const ScoreOptions& options, const Truth& truth,
                              const ScoreProgress& progress, ScoreResult* result) {
  using Predictions = waymo::MotionScenarioPredictions;
  if (!truth.index) {
    return absl::InvalidArgumentError(
        "waymo-motion submissions are scored against WO scenario shards, not scene caches");
  }
  const metrics::MotionMetricsConfig config;
  result->config = "motion-challenge";
  TRAJBENCH_ASSIGN_OR_RETURN(metrics::MotionMetricsAccumulator accumulator,
                             metrics::MotionMetricsAccumulator::Create(config));
  std::mutex mutex;
  const auto parse = [](std::string& bytes,
                        const std::string& source) -> absl::StatusOr<std::vector<Predictions>> {
    TRAJBENCH_ASSIGN_OR_RETURN(waymo::MotionSubmission submission,
                               waymo::ParseMotionSubmission(bytes, source));
    if (absl::Status valid = waymo::ValidateMotionSubmission(submission); !valid.ok()) {
      return Prefixed(valid, source);
    }
    return std::move(submission.scenarios);
  };
  const auto score = [&](ScenarioItem<Predictions>& item) -> absl::Status {
    TRAJBENCH_ASSIGN_OR_RETURN(const scene::RawScene raw,
                               truth.index->Read(item.scenario.scenario_id));
    TRAJBENCH_ASSIGN_OR_RETURN(const metrics::MotionScenarioScore scenario_score,
                               metrics::ScoreMotionScenario(raw, item.scenario, config));
    std::lock_guard<std::mutex> lock(mutex);
    return accumulator.Add(scenario_score);
  };
  TRAJBENCH_RETURN_IF_ERROR(
      StreamAndScore<Predictions>(options, truth, parse, score, progress, result));
  result->metrics = accumulator.Values();
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::set<std::string>> SelectIdSubset(ScoreSubset subset,
                                                     std::vector<std::string> ids, uint64_t seed) {
  switch (subset) {
    case ScoreSubset::kAll:
      return std::set<std::string>(ids.begin(), ids.end());
    case ScoreSubset::kR20P: {
      TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<std::string> chosen,
                                 metrics::SelectR20P(std::move(ids), seed));
      return std::set<std::string>(chosen.begin(), chosen.end());
    }
    case ScoreSubset::kC500:
      break;
  }
  return absl::InvalidArgumentError(
      "subset c500 is chosen by the Sim Agents realism of constant-velocity rollouts: "
      "waymo-sim-agents only");
}

absl::Status MissingScenariosError(const std::set<std::string>& subset,
                                   const std::map<std::string, std::string>& seen,
                                   int64_t* missing) {
  std::vector<std::string> examples;
  *missing = 0;
  for (const std::string& scenario_id : subset) {
    if (seen.count(scenario_id) > 0) continue;
    ++*missing;
    if (examples.size() < kMissingIdsShown) examples.push_back(absl::StrCat("'", scenario_id, "'"));
  }
  if (*missing == 0) return absl::OkStatus();
  return absl::FailedPreconditionError(absl::StrCat(
      *missing, " of ", subset.size(),
      " truth scenarios have no entry in the submission (first: ", absl::StrJoin(examples, ", "),
      "); the challenge requires every scenario (--allow-missing scores the others)"));
}

absl::Status SetAggregateMetrics(const metrics::MetricAccumulator& accumulator, uint64_t seed,
                                 ScoreResult* result) {
  TRAJBENCH_ASSIGN_OR_RETURN(eval::AggregatedMetrics aggregated,
                             eval::AggregateWithIntervals(accumulator, seed));
  for (const auto& [key, value] : aggregated.values) result->metrics[key] = value;
  for (const auto& [key, interval] : aggregated.ci95) result->intervals[key] = interval;
  return absl::OkStatus();
}

absl::StatusOr<ScoreFormat> ParseScoreFormat(std::string_view name) {
  if (name == "waymo-sim-agents") return ScoreFormat::kWaymoSimAgents;
  if (name == "waymo-motion") return ScoreFormat::kWaymoMotion;
  if (name == "a2") return ScoreFormat::kArgoverse2;
  return absl::InvalidArgumentError(absl::StrCat("unknown submission format '", std::string(name),
                                                 "' (waymo-sim-agents, waymo-motion, a2)"));
}

std::string ScoreFormatName(ScoreFormat format) {
  switch (format) {
    case ScoreFormat::kWaymoSimAgents:
      return "waymo-sim-agents";
    case ScoreFormat::kWaymoMotion:
      return "waymo-motion";
    case ScoreFormat::kArgoverse2:
      return "a2";
  }
  return "unknown";
}

absl::StatusOr<ScoreSubset> ParseScoreSubset(std::string_view name) {
  if (name == "all") return ScoreSubset::kAll;
  if (name == "r20p") return ScoreSubset::kR20P;
  if (name == "c500") return ScoreSubset::kC500;
  return absl::InvalidArgumentError(
      absl::StrCat("unknown subset '", std::string(name), "' (all, r20p, c500)"));
}

std::string ScoreSubsetName(ScoreSubset subset) {
  switch (subset) {
    case ScoreSubset::kAll:
      return "all";
    case ScoreSubset::kR20P:
      return "r20p";
    case ScoreSubset::kC500:
      return "c500";
  }
  return "unknown";
}

absl::StatusOr<ScoreResult> RunScore(const ScoreOptions& options, const ScoreProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  ScoreResult result;
  result.format = options.format;
  result.subset = options.subset;
  if (options.format == ScoreFormat::kArgoverse2) {
    TRAJBENCH_RETURN_IF_ERROR(ScoreA2Submissions(options, progress, &result));
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const Truth truth, PrepareTruth(options, progress));
  if (options.subset != ScoreSubset::kAll) {
    result.subset_ids.assign(truth.subset.begin(), truth.subset.end());
  }
  if (options.format == ScoreFormat::kWaymoSimAgents) {
    TRAJBENCH_RETURN_IF_ERROR(ScoreSimAgents(options, truth, progress, &result));
  } else {
    TRAJBENCH_RETURN_IF_ERROR(ScoreWaymoMotion(options, truth, progress, &result));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace trajbench::scoring
