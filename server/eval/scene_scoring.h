// Scores one prediction of one scene for the evaluated task, the same way for every model:
// 1. when `stationary_postprocess` is on, ApplyStationaryPostprocess rewrites the prediction and
//    RecordPostprocess adds `postprocess.frozen_fraction` to the row;
// 2. marginal: ScoreMarginal; joint: ScoreJoint; sim agents: SimAgentsLogFromScene,
//    RolloutsFromPrediction, ScoreSceneRealism with `realism`, RealismToSceneMetrics (its
//    min_average_displacement_error is the minimum over rollouts of the mean displacement, so no
//    separate joint-style minSADE is computed), plus `diversity` (diversity.h) over the rollouts
//    and the evaluated agents when there are >= 2 rollouts.
// The row's scene id is the scene's. Errors (a prediction that does not fit the scene, NaN values,
// wrong probabilities) are the metrics' InvalidArgument messages, which name the scene.
#ifndef TRAJBENCH_SERVER_EVAL_SCENE_SCORING_H_
#define TRAJBENCH_SERVER_EVAL_SCENE_SCORING_H_

#include "absl/status/statusor.h"
#include "datasets/homogenize/task.h"
#include "datasets/scene/scene.h"
#include "server/metrics/core/prediction.h"
#include "server/metrics/core/scene_metrics.h"
#include "server/metrics/realism/realism_config.h"

namespace trajbench::eval {

struct SceneScoringOptions {
  homogenize::Task task = homogenize::Task::kMarginal;
  bool stationary_postprocess = true;
  double miss_threshold = 2.0;            // metres
  const metrics::RealismConfig* realism;  // sim agents only; must outlive the call
};

absl::StatusOr<metrics::SceneMetrics> ScoreScenePrediction(const scene::Scene& scene,
                                                           metrics::Prediction prediction,
                                                           const SceneScoringOptions& options);

}  // namespace trajbench::eval

#endif  // TRAJBENCH_SERVER_EVAL_SCENE_SCORING_H_
