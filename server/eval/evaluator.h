// The evaluation runner: every scene of a scene cache (or of a subset of it) through a Predictor,
// each prediction scored against the scene's truth, the rows aggregated.
//
// Evaluate(cache_path, predictor, options):
// - The task is the cache's (options.task must equal it), the horizon the cache's or a shorter
//   options.horizon_steps (truth cut, scene_request.h); a longer horizon, a task mismatch or a
//   predictor that does not serve the task is InvalidArgument naming both sides.
// - Subset: all; r20p = SelectR20P of the cache's ids with options.seed; c500 = SelectC500 of the
//   constant-velocity realism meta metric of every scene (its sim-agents log from the cut scene,
//   ConstantVelocityRollouts, ScoreSceneRealism with options.realism_config), computed before any
//   prediction; scenes whose meta metric fails or is not finite are left out of the choice. Only
//   the subset is predicted.
// - Per scene, on options.threads workers fed in cache order through a bounded queue: read, cut,
//   BuildPredictRequest, predictor.Predict(scene.input, request) timed with the steady clock,
//   ScoreScenePrediction, the row added to the accumulator. A failure of the request, the
//   prediction, its scoring or the accumulator (a row it refuses, e.g. a finite prediction whose
//   errors overflow to inf) is a scene failure: kFail stops the run with it; kCountFailed records
//   it (SceneFailure) and goes on, stopping with Aborted once more than options.max_failures scenes
//   failed; kUnavailable from the predictor always stops. A stopping error keeps its code and its
//   message starts with "scene '<id>': ". Reading errors of the cache always stop. options.progress
//   is called once per finished scene, serialised, with counts that never decrease.
// - The rows are aggregated with their seeded bootstrap intervals (aggregate_metrics.h);
//   FailedPrecondition when no scene was scored. Rows are ordered by scene id, so the values do
//   not depend on the thread count.
//
// EvaluateIdOod runs the ID cache, then the OoD cache with the ID run's task and horizon, with one
// predictor, and adds the deltas.
#ifndef TRAJBENCH_SERVER_EVAL_EVALUATOR_H_
#define TRAJBENCH_SERVER_EVAL_EVALUATOR_H_

#include <string>

#include "absl/status/statusor.h"
#include "server/eval/eval_options.h"
#include "server/eval/eval_result.h"
#include "server/predictor/predictor.h"

namespace trajbench::eval {

absl::StatusOr<EvalResult> Evaluate(const std::string& cache_path, predictor::Predictor& predictor,
                                    const EvalOptions& options);

// RobustnessDeltas of the two runs' per-scene aggregates, plus the delta of their failed_fraction
// (a run value, taken from id.metrics and ood.metrics).
EvalComparison CompareRuns(EvalResult id, EvalResult ood);

absl::StatusOr<EvalComparison> EvaluateIdOod(const std::string& id_cache_path,
                                             const std::string& ood_cache_path,
                                             predictor::Predictor& predictor,
                                             const EvalOptions& options);

}  // namespace trajbench::eval

#endif  // TRAJBENCH_SERVER_EVAL_EVALUATOR_H_
