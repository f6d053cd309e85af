#include "server/eval/evaluator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "datasets/cache/scene_cache_reader.h"
#include "datasets/scene/status_macros.h"
#include "server/eval/aggregate_metrics.h"
#include "server/eval/producer_workers.h"
#include "server/eval/scene_request.h"
#include "server/eval/scene_scoring.h"
#include "server/metrics/realism/constant_velocity_rollouts.h"
#include "server/metrics/realism/scene_realism.h"
#include "server/metrics/realism/sim_agents_inputs.h"
#include "server/metrics/stats/scene_subsets.h"

namespace trajbench::eval {
namespace {

size_t QueueCapacity(int threads) { return static_cast<size_t>(std::max(threads, 1)) * 2; }

// `status` with its message prefixed by "scene '<id>': " unless it already starts so.
absl::Status SceneError(const std::string& scene_id, const absl::Status& status) {
  const std::string prefix = absl::StrCat("scene '", scene_id, "'");
  if (absl::StartsWith(status.message(), prefix)) return status;
  return absl::Status(status.code(), absl::StrCat(prefix, ": ", std::string(status.message())));
}

// Nearest-rank percentile (q in (0, 1]) of unsorted values; 0 for none.
double NearestRank(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

// The scene read and cut to the evaluated horizon.
absl::StatusOr<scene::Scene> ReadScene(const cache::SceneCacheReader& reader, int64_t index,
                                       int horizon_steps) {
  TRAJBENCH_ASSIGN_OR_RETURN(scene::Scene scene, reader.Read(index));
  TRAJBENCH_RETURN_IF_ERROR(TruncateHorizon(horizon_steps, &scene));
  return scene;
}

// The cache indices of the subset, in cache order.
absl::StatusOr<std::vector<int64_t>> ChooseScenes(const cache::SceneCacheReader& reader,
                                                  int horizon_steps, const EvalOptions& options,
                                                  const metrics::RealismConfig& realism) {
  std::vector<int64_t> indices;
  std::map<std::string, int64_t> index_of;
  for (int64_t i = 0; i < reader.size(); ++i) index_of[reader.scene_id(i)] = i;
  if (options.subset == SubsetKind::kAll) {
    for (int64_t i = 0; i < reader.size(); ++i) indices.push_back(i);
    return indices;
  }
  std::vector<std::string> chosen;
  if (options.subset == SubsetKind::kR20P) {
    std::vector<std::string> ids;
    for (const auto& [id, index] : index_of) ids.push_back(id);
    TRAJBENCH_ASSIGN_OR_RETURN(chosen, metrics::SelectR20P(std::move(ids), options.seed));
  } else {
    std::map<std::string, double> scores;
    std::mutex mutex;
    TRAJBENCH_RETURN_IF_ERROR(RunProducerWorkers<int64_t>(
        options.threads, QueueCapacity(options.threads),
        [&reader](const std::function<bool(int64_t)>& push) {
          for (int64_t i = 0; i < reader.size(); ++i) {
            if (!push(i)) break;
          }
          return absl::OkStatus();
        },
        [&](int64_t& index) -> absl::Status {
          TRAJBENCH_ASSIGN_OR_RETURN(const scene::Scene scene,
                                     ReadScene(reader, index, horizon_steps));
          absl::StatusOr<metrics::SimAgentsLog> log = metrics::SimAgentsLogFromScene(scene);
          if (!log.ok()) return absl::OkStatus();
          absl::StatusOr<metrics::SceneRealism> cv =
              metrics::ScoreSceneRealism(*log, metrics::ConstantVelocityRollouts(*log), realism);
          if (cv.ok() && std::isfinite(cv->metametric)) {
            std::lock_guard<std::mutex> lock(mutex);
            scores[scene.input.scene_id] = static_cast<double>(cv->metametric);
          }
          return absl::OkStatus();
        }));
    TRAJBENCH_ASSIGN_OR_RETURN(chosen, metrics::SelectC500(scores));
  }
  for (const std::string& id : chosen) indices.push_back(index_of.at(id));
  std::sort(indices.begin(), indices.end());
  return indices;
}

// The shared state of the workers of one run.
struct RunState {
  std::mutex mutex;
  metrics::MetricAccumulator accumulator;
  std::vector<SceneFailure> failures;
  std::map<std::string, double> predict_ms;
  int64_t done = 0;  // scenes finished, scored or failed
};

}  // namespace

absl::StatusOr<EvalResult> Evaluate(const std::string& cache_path, predictor::Predictor& predictor,
                                    const EvalOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  TRAJBENCH_ASSIGN_OR_RETURN(const std::unique_ptr<cache::SceneCacheReader> reader,
                             cache::SceneCacheReader::Open(cache_path));
  EvalResult result;
  result.data = reader->header();
  result.data_path = cache_path;
  TRAJBENCH_ASSIGN_OR_RETURN(const homogenize::Task cache_task,
                             homogenize::ParseTask(result.data.task));
  if (options.task && *options.task != cache_task) {
    return absl::InvalidArgumentError(absl::StrCat("task ", homogenize::TaskName(*options.task),
                                                   " does not match the task ", result.data.task,
                                                   " of the cache ", cache_path));
  }
  result.task = cache_task;
  result.horizon_steps = options.horizon_steps.value_or(result.data.horizon_steps);
  if (result.horizon_steps < 1 || result.horizon_steps > result.data.horizon_steps) {
    return absl::InvalidArgumentError(
        absl::StrCat("horizon ", result.horizon_steps, " steps is outside [1, ",
                     result.data.horizon_steps, "], the horizon of the cache ", cache_path));
  }
  result.predictor = predictor.info();
  if (!result.predictor.Supports(result.task)) {
    return absl::InvalidArgumentError(absl::StrCat("predictor '", result.predictor.name,
                                                   "' does not serve the task ", result.data.task,
                                                   " of the cache ", cache_path));
  }
  result.policy = options.policy;
  result.subset = options.subset;
  result.seed = options.seed;
  result.max_failures = options.max_failures;
  result.stationary_postprocess = options.stationary_postprocess;
  TRAJBENCH_ASSIGN_OR_RETURN(const metrics::RealismConfig realism,
                             metrics::RealismConfigByName(options.realism_config));
  result.realism_config = realism.name;
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<int64_t> indices,
                             ChooseScenes(*reader, result.horizon_steps, options, realism));
  result.scenes = static_cast<int64_t>(indices.size());

  SceneScoringOptions scoring;
  scoring.task = result.task;
  scoring.stationary_postprocess = options.stationary_postprocess;
  scoring.miss_threshold = options.miss_threshold;
  scoring.realism = &realism;
  const RequestCounts counts{options.num_modes, options.num_rollouts, options.seed};
  RunState state;
  // Counts and reports under the lock, so that successive calls never go backwards.
  const auto report_progress = [&] {
    std::lock_guard<std::mutex> lock(state.mutex);
    ++state.done;
    if (options.progress) {
      options.progress(state.done, static_cast<int64_t>(state.failures.size()), result.scenes);
    }
  };
  // A scene that failed: the run's error, or OK once recorded under kCountFailed.
  const auto fail_scene = [&](const std::string& scene_id, const absl::Status& status) {
    const absl::Status error = SceneError(scene_id, status);
    if (options.policy == FailurePolicy::kFail || status.code() == absl::StatusCode::kUnavailable) {
      return error;
    }
    std::lock_guard<std::mutex> lock(state.mutex);
    state.failures.push_back(SceneFailure{scene_id, std::string(error.message()), status.code()});
    const int64_t failed = static_cast<int64_t>(state.failures.size());
    if (options.max_failures && failed > *options.max_failures) {
      return absl::AbortedError(absl::StrCat(failed, " scenes failed, more than the allowed ",
                                             *options.max_failures,
                                             "; the last: ", std::string(error.message())));
    }
    return absl::OkStatus();
  };
  const auto work = [&](int64_t& index) -> absl::Status {
    TRAJBENCH_ASSIGN_OR_RETURN(const scene::Scene scene,
                               ReadScene(*reader, index, result.horizon_steps));
    const std::string& scene_id = scene.input.scene_id;
    absl::StatusOr<predictor::PredictRequest> request =
        BuildPredictRequest(scene, result.task, counts);
    if (!request.ok()) {
      TRAJBENCH_RETURN_IF_ERROR(fail_scene(scene_id, request.status()));
      report_progress();
      return absl::OkStatus();
    }
    const auto before = std::chrono::steady_clock::now();
    absl::StatusOr<metrics::Prediction> prediction = predictor.Predict(scene.input, *request);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - before)
            .count();
    {
      std::lock_guard<std::mutex> lock(state.mutex);
      state.predict_ms[scene_id] = ms;
    }
    absl::StatusOr<metrics::SceneMetrics> row =
        prediction.ok() ? ScoreScenePrediction(scene, *std::move(prediction), scoring)
                        : absl::StatusOr<metrics::SceneMetrics>(prediction.status());
    // A row the accumulator refuses (e.g. errors that overflow to inf) is a scene failure too.
    absl::Status scored = row.status();
    if (scored.ok()) {
      std::lock_guard<std::mutex> lock(state.mutex);
      scored = state.accumulator.Add(*row);
    }
    if (!scored.ok()) TRAJBENCH_RETURN_IF_ERROR(fail_scene(scene_id, scored));
    report_progress();
    return absl::OkStatus();
  };
  TRAJBENCH_RETURN_IF_ERROR(RunProducerWorkers<int64_t>(
      options.threads, QueueCapacity(options.threads),
      [&indices](const std::function<bool(int64_t)>& push) {
        for (const int64_t index : indices) {
          if (!push(index)) break;
        }
        return absl::OkStatus();
      },
      work));

  std::sort(state.failures.begin(), state.failures.end(),
            [](const SceneFailure& a, const SceneFailure& b) { return a.scene_id < b.scene_id; });
  result.failures = std::move(state.failures);
  result.failed_scenes = static_cast<int64_t>(result.failures.size());
  result.per_scene = std::move(state.accumulator);
  result.predict_ms = std::move(state.predict_ms);
  if (result.per_scene.size() == 0) {
    return absl::FailedPreconditionError(
        absl::StrCat("no scene of ", cache_path, " was scored: ", result.failed_scenes, " of ",
                     result.scenes, " failed", result.failures.empty() ? "" : "; the first: ",
                     result.failures.empty() ? "" : result.failures.front().reason));
  }
  TRAJBENCH_ASSIGN_OR_RETURN(AggregatedMetrics aggregated,
                             AggregateWithIntervals(result.per_scene, options.seed));
  result.metrics = std::move(aggregated.values);
  result.ci95 = std::move(aggregated.ci95);
  result.metrics["failed_fraction"] =
      static_cast<double>(result.failed_scenes) / static_cast<double>(result.scenes);
  std::vector<double> times;
  for (const auto& [id, ms] : result.predict_ms) times.push_back(ms);
  result.predict_ms_p50 = NearestRank(times, 0.50);
  result.predict_ms_p95 = NearestRank(times, 0.95);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

EvalComparison CompareRuns(EvalResult id, EvalResult ood) {
  EvalComparison comparison;
  comparison.delta = metrics::RobustnessDeltas(id.per_scene.Aggregate(), ood.per_scene.Aggregate());
  // failed_fraction is a run value, not a per-scene one: its delta comes from the run metrics.
  const auto failed_fraction = [](const EvalResult& run) {
    metrics::MetricAggregate aggregate;
    if (const auto it = run.metrics.find("failed_fraction"); it != run.metrics.end()) {
      aggregate.values["failed_fraction"].value = it->second;
    }
    return aggregate;
  };
  comparison.delta.merge(metrics::RobustnessDeltas(failed_fraction(id), failed_fraction(ood)));
  comparison.id = std::move(id);
  comparison.ood = std::move(ood);
  return comparison;
}

absl::StatusOr<EvalComparison> EvaluateIdOod(const std::string& id_cache_path,
                                             const std::string& ood_cache_path,
                                             predictor::Predictor& predictor,
                                             const EvalOptions& options) {
  TRAJBENCH_ASSIGN_OR_RETURN(EvalResult id, Evaluate(id_cache_path, predictor, options));
  EvalOptions ood_options = options;
  ood_options.task = id.task;
  ood_options.horizon_steps = id.horizon_steps;
  TRAJBENCH_ASSIGN_OR_RETURN(EvalResult ood, Evaluate(ood_cache_path, predictor, ood_options));
  return CompareRuns(std::move(id), std::move(ood));
}

}  // namespace trajbench::eval
