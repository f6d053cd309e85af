// Joint (scene-level) metrics of a prediction whose modes are scene modes: every agent moves
// together in a mode, with one probability per mode.
//
// Agents: truth.evaluated_agents (all must be in the prediction). Top K, errors and validity as in
// marginal_metrics.h (K = 6 unless said otherwise; with fewer modes, all of them).
//
// Thesis convention (thesis 2.1.3; scene ADE as in the thesis' public code, thesis-notes.md):
//   scene ADE of a mode = sum of the errors over agents x valid steps / number of valid
//   agent-steps; scene FDE of a mode = mean over the agents with a valid last step of their final
//   error. minSADE_K / minSFDE_K = min over the top K modes of each, chosen independently;
//   K = 1 is the most probable mode. Keys minSADE1, minSFDE1, minSADE6, minSFDE6.
// A2 multi-world convention (reference/argoverse2.md section 3): actors = the evaluated agents
//   with a valid last step; world FDE = mean actor FDE; the best world is the first of the top 6
//   (in probability order) with the lowest world FDE. avgMinFDE6 = its world FDE, avgMinADE6 = the
//   mean over actors of each actor's ADE in it, actorMR6 = SetRatio(actors with FDE > threshold,
//   actors) (a pooled ratio), avgBrierMinFDE6 = avgMinFDE6 + (1 - p)^2 with p renormalised over
//   the top 6 (a no-op for the usual <= 6 worlds summing to 1).
// Consistency over the top 6 modes (scene_consistency.h), as pooled ratios over (mode, evaluated
//   agent) pairs: `collision_rate` (centres closer than collision_distance to any other predicted
//   agent at the same step) and `offroad_rate` (a box corner beyond a road edge at some step;
//   absent when the scene's evaluation map has no usable road edge).
// `diversity` (diversity.h) over all modes and the evaluated agents, when there are >= 2 modes.
// Accuracy values have weight 1 and are absent when they do not apply (no valid step, no valid
// last step).
//
// Errors: InvalidArgument when there is no evaluated agent, the truth shapes are wrong, or
// ValidatePrediction fails (required agents = the evaluated ones, num_steps =
// truth.num_future_steps), with the scene, mode, agent and step named.
#ifndef TRAJBENCH_SERVER_METRICS_MARGINAL_JOINT_METRICS_H_
#define TRAJBENCH_SERVER_METRICS_MARGINAL_JOINT_METRICS_H_

#include "absl/status/statusor.h"
#include "datasets/scene/scene.h"
#include "server/metrics/core/prediction.h"
#include "server/metrics/core/scene_metrics.h"

namespace trajbench::metrics {

struct JointOptions {
  double miss_threshold = 2.0;      // metres; a final error strictly above it is a miss
  double collision_distance = 1.0;  // metres between centres; strictly below it is a collision
};

absl::StatusOr<SceneMetrics> ScoreJoint(const scene::Scene& scene, const Prediction& prediction,
                                        const JointOptions& options = {});

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_MARGINAL_JOINT_METRICS_H_
