// What an evaluation run (evaluator.h) produces: the run's description, the failed scenes, the
// per-scene rows and the dataset values with their bootstrap intervals, and the timing.
#ifndef TRAJBENCH_SERVER_EVAL_EVAL_RESULT_H_
#define TRAJBENCH_SERVER_EVAL_EVAL_RESULT_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "datasets/cache/cache_header.h"
#include "datasets/homogenize/task.h"
#include "server/eval/eval_options.h"
#include "server/metrics/stats/metric_accumulator.h"
#include "server/metrics/stats/robustness_delta.h"
#include "server/predictor/predictor.h"

namespace trajbench::eval {

struct SceneFailure {
  std::string scene_id;
  std::string reason;  // the error message
  absl::StatusCode code = absl::StatusCode::kUnknown;
};

struct EvalResult {
  predictor::PredictorInfo predictor;
  cache::CacheHeader data;
  std::string data_path;
  homogenize::Task task = homogenize::Task::kMarginal;
  int horizon_steps = 0;
  FailurePolicy policy = FailurePolicy::kFail;
  std::optional<int64_t> max_failures;  // kCountFailed: the allowed failed scenes; none: unlimited
  SubsetKind subset = SubsetKind::kAll;
  uint64_t seed = 0;
  bool stationary_postprocess = true;
  std::string realism_config;
  int64_t scenes = 0;                        // predicted: the scenes of the subset
  int64_t failed_scenes = 0;                 // of them, failed (kCountFailed only)
  std::vector<SceneFailure> failures;        // ordered by scene id
  metrics::MetricAccumulator per_scene;      // the scored scenes' rows
  std::map<std::string, double> predict_ms;  // scene id -> Predict wall time (every call made)
  // The aggregate of per_scene, plus `failed_fraction` = failed_scenes / scenes.
  std::map<std::string, double> metrics;
  std::map<std::string, std::pair<double, double>> ci95;  // bootstrap, the per_scene keys only
  double predict_ms_p50 = 0.0;                            // nearest-rank percentiles of predict_ms
  double predict_ms_p95 = 0.0;
  double wall_seconds = 0.0;
};

// An in-distribution and an out-of-distribution run of one predictor, and the change of every
// metric both aggregates have (RobustnessDeltas of the per-scene aggregates, plus failed_fraction
// from the two runs' metrics).
struct EvalComparison {
  EvalResult id;
  EvalResult ood;
  std::map<std::string, metrics::RobustnessDelta> delta;
};

}  // namespace trajbench::eval

#endif  // TRAJBENCH_SERVER_EVAL_EVAL_RESULT_H_
