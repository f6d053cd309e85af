#include "server/scoring/a2_score.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/a2_scenario_reader.h"
#include "datasets/argoverse2/a2_submission.h"
#include "datasets/homogenize/homogenizer.h"
#include "datasets/scene/raw_sources.h"
#include "datasets/scene/status_macros.h"
#include "server/eval/producer_workers.h"
#include "server/metrics/marginal/joint_metrics.h"
#include "server/metrics/marginal/marginal_metrics.h"
#include "server/metrics/stats/metric_accumulator.h"
#include "server/scoring/a2_forecast_prediction.h"
#include "server/scoring/cache_truth.h"

namespace trajbench::scoring {
namespace {

constexpr int kA2FutureSteps = 60;

struct ForecastItem {
  argoverse2::A2ScenarioForecast forecast;
  std::string source;
};

// The truth: A2 scenario directories by scenario id (native protocol), or scene caches.
struct A2Truth {
  std::map<std::string, std::string> dirs;
  std::optional<CacheTruth> cache;

  size_t size() const { return cache ? static_cast<size_t>(cache->size()) : dirs.size(); }
  bool Contains(const std::string& id) const {
    return cache ? cache->Contains(id) : dirs.count(id) > 0;
  }
  std::vector<std::string> ids() const {
    if (cache) return cache->ids();
    std::vector<std::string> ids;
    for (const auto& [id, dir] : dirs) ids.push_back(id);
    return ids;
  }
  int horizon_steps() const { return cache ? cache->horizon_steps() : kA2FutureSteps; }
};

absl::StatusOr<A2Truth> OpenTruth(const std::vector<std::string>& paths) {
  A2Truth truth;
  size_t caches = 0;
  for (const std::string& path : paths) caches += IsSceneCacheFile(path) ? 1 : 0;
  if (caches > 0) {
    if (caches != paths.size()) {
      return absl::InvalidArgumentError("the truth mixes scene caches with other paths");
    }
    TRAJBENCH_ASSIGN_OR_RETURN(truth.cache, CacheTruth::Open(paths));
    return truth;
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const scene::RawSources sources, scene::FindRawSources(paths));
  if (!sources.wo_shards.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(sources.wo_shards.front(),
                     ": a WO shard is no truth for a2 (A2 scenario directories or scene caches)"));
  }
  for (const std::string& dir : sources.a2_scenario_dirs) {
    const std::string id = std::filesystem::path(dir).filename().string();
    const auto [it, inserted] = truth.dirs.try_emplace(id, dir);
    if (!inserted) {
      return absl::InvalidArgumentError(absl::StrCat(
          "scenario '", id, "' has two truth directories: ", it->second, " and ", dir));
    }
  }
  if (truth.dirs.empty()) {
    return absl::NotFoundError("no A2 scenario directory among the truth paths");
  }
  return truth;
}

// The homogenized scene of one scenario: read from the cache, or read from its directory and
// homogenized for the forecast's task (nullopt when the protocol drops it).
absl::StatusOr<std::optional<scene::Scene>> TruthScene(
    const A2Truth& truth, const argoverse2::A2ScenarioForecast& forecast, bool joint) {
  if (truth.cache) return truth.cache->Read(forecast.scenario_id);
  const std::string& dir = truth.dirs.at(forecast.scenario_id);
  TRAJBENCH_ASSIGN_OR_RETURN(const scene::RawScene raw, argoverse2::ReadA2ScenarioDir(dir));
  if (raw.scenario_id != forecast.scenario_id) {
    return absl::InvalidArgumentError(absl::StrCat(dir, " holds scenario '", raw.scenario_id,
                                                   "', not '", forecast.scenario_id,
                                                   "' as its name says"));
  }
  homogenize::HomogenizeOptions protocol;
  protocol.task = joint ? homogenize::Task::kJoint : homogenize::Task::kMarginal;
  protocol.horizon_steps = kA2FutureSteps;
  protocol.fit_history_curves = false;
  protocol.fit_map_pieces = false;
  TRAJBENCH_ASSIGN_OR_RETURN(homogenize::HomogenizeOutcome outcome,
                             homogenize::Homogenize(raw, protocol));
  return std::move(outcome.scene);
}

// The metrics of one forecast; nullopt when the protocol drops the scene (e.g. a focal track that
// is not observed over all 110 steps).
absl::StatusOr<std::optional<metrics::SceneMetrics>> ScoreForecast(
    const argoverse2::A2ScenarioForecast& forecast, const A2Truth& truth) {
  const bool joint = forecast.tracks.size() > 1;
  TRAJBENCH_ASSIGN_OR_RETURN(const std::optional<scene::Scene> found,
                             TruthScene(truth, forecast, joint));
  if (!found) return std::nullopt;
  const scene::Scene& scene = *found;
  if (scene.input.target_agents.empty()) {
    return absl::FailedPreconditionError("the homogenized scene has no target");
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const metrics::Prediction prediction,
                             PredictionFromA2Forecast(scene, forecast));
  if (!joint) {
    const int target = scene.input.target_agents.front();
    if (prediction.agents.front() != target) {
      return absl::InvalidArgumentError(
          absl::StrCat("the forecast's only track ", forecast.tracks.front().track_id,
                       " is not the focal track ", scene.input.agents[target].native_id));
    }
    return metrics::ScoreMarginal(scene, prediction);
  }
  return metrics::ScoreJoint(scene, prediction);
}

}  // namespace

absl::Status ScoreA2Submissions(const ScoreOptions& options, const ScoreProgress& progress,
                                ScoreResult* result) {
  TRAJBENCH_ASSIGN_OR_RETURN(const A2Truth truth, OpenTruth(options.truth_paths));
  TRAJBENCH_ASSIGN_OR_RETURN(const std::set<std::string> subset,
                             SelectIdSubset(options.subset, truth.ids(), options.subset_seed));
  if (subset.empty()) {
    return absl::FailedPreconditionError(absl::StrCat("the subset ",
                                                      ScoreSubsetName(options.subset), " of the ",
                                                      truth.size(), " truth scenarios is empty"));
  }
  result->config = "a2-official";
  if (options.subset != ScoreSubset::kAll) result->subset_ids.assign(subset.begin(), subset.end());
  result->truth_scenarios = static_cast<int64_t>(truth.size());
  result->subset_scenarios = static_cast<int64_t>(subset.size());

  metrics::MetricAccumulator accumulator;
  std::mutex mutex;
  std::map<std::string, std::string> seen;  // scenario id -> submission file
  std::atomic<int64_t> done{0};
  if (progress) progress("score", 0, result->subset_scenarios);
  const auto produce = [&](const std::function<bool(ForecastItem)>& push) -> absl::Status {
    for (const std::string& path : options.submission_paths) {
      TRAJBENCH_ASSIGN_OR_RETURN(argoverse2::A2Submission submission,
                                 argoverse2::ReadA2Submission(path, truth.horizon_steps()));
      for (argoverse2::A2ScenarioForecast& forecast : submission.scenarios) {
        const std::string id = forecast.scenario_id;
        const auto [it, inserted] = seen.try_emplace(id, path);
        if (!inserted) {
          return absl::InvalidArgumentError(absl::StrCat(
              "scenario '", id, "' occurs twice in the submission: ", it->second, " and ", path));
        }
        if (!truth.Contains(id)) {
          return absl::NotFoundError(
              absl::StrCat("scenario '", id, "' of ", path, " is not in the truth"));
        }
        if (subset.count(id) == 0) {
          ++result->skipped_scenarios;
          continue;
        }
        if (!push(ForecastItem{std::move(forecast), path})) {
          return absl::CancelledError("scoring stopped");
        }
      }
    }
    return absl::OkStatus();
  };
  const auto work = [&](ForecastItem& item) -> absl::Status {
    const std::string& id = item.forecast.scenario_id;
    absl::StatusOr<std::optional<metrics::SceneMetrics>> row = ScoreForecast(item.forecast, truth);
    if (!row.ok()) {
      return absl::Status(row.status().code(),
                          absl::StrCat("scenario '", id, "' of ", item.source, ": ",
                                       std::string(row.status().message())));
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (row->has_value()) {
        (*row)->scene_id = id;
        TRAJBENCH_RETURN_IF_ERROR(accumulator.Add(**row));
      } else {
        ++result->dropped_scenarios;
      }
    }
    const int64_t count = ++done;
    if (progress) progress("score", count, result->subset_scenarios);
    return absl::OkStatus();
  };
  TRAJBENCH_RETURN_IF_ERROR(eval::RunProducerWorkers<ForecastItem>(
      options.threads, static_cast<size_t>(2 * std::max(options.threads, 1)), produce, work));

  const absl::Status missing = MissingScenariosError(subset, seen, &result->missing_scenarios);
  if (!missing.ok() && !options.allow_missing) return missing;
  result->scenarios = done.load() - result->dropped_scenarios;
  if (result->scenarios == 0) {
    return absl::FailedPreconditionError("no scenario of the submission was scored");
  }
  return SetAggregateMetrics(accumulator, options.subset_seed, result);
}

}  // namespace trajbench::scoring
