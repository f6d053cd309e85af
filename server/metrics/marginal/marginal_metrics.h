// Marginal (single-target) accuracy metrics in two conventions, over one scene.
//
// Target: input.target_agents[0], or truth.evaluated_agents[0] when there is no target; the
// prediction must contain it. Errors follow displacement_errors.h (ADE over the valid future
// steps, FDE at the last step, absent when that step is invalid). "Top K" is top_modes.h: the K
// most probable modes, stable order; with fewer than K modes, all of them.
//
// Thesis convention (thesis 2.1.3 and 4.6.2), keys minADE1, minFDE1, minADE6, minFDE6, MR1, MR6,
// brierMinFDE6:
//   minADE_K = min over the top K of ADE; minFDE_K = min over the top K of FDE, chosen
//   independently (the two minima may come from different modes); MR_K = [minFDE_K > threshold];
//   brierMinFDE6 follows A2: FDE + (1 - p)^2 of the first min-FDE mode of the top 6, p
//   renormalised over the top 6 (so it always equals a2.brierMinFDE6).
// Official A2 convention (reference/argoverse2.md section 3), keys a2.minADE6, a2.minFDE6, a2.MR6,
//   a2.brierMinFDE6: top 6 renormalised, k* = the first mode in that order with the smallest FDE,
//   minFDE = FDE_k*, minADE = ADE_k*, MR = [FDE_k* > threshold] (strict), brier = FDE_k* +
//   (1 - p_k*)^2.
// Also `diversity` (diversity.h) over all modes of the target, when there are at least 2.
// Every value has weight 1 (a per-scene mean). FDE-based values are absent when the target's last
// future step is invalid; everything is absent when no future step is valid.
// Curves (one value per future step, present only when the target is valid at every step):
//   error_per_step.minFDE1 — the error of the most probable mode;
//   error_per_step.minADE6 — the error of the min-ADE mode of the top 6.
//
// Errors: the prediction is checked with ValidatePrediction (required agent = the target, num_steps
// = truth.num_future_steps, probabilities summing to 1), so a missing target or a NaN / inf value
// gives InvalidArgument naming the scene, mode, agent and step; malformed truth shapes give
// InvalidArgument too.
#ifndef TRAJBENCH_SERVER_METRICS_MARGINAL_MARGINAL_METRICS_H_
#define TRAJBENCH_SERVER_METRICS_MARGINAL_MARGINAL_METRICS_H_

#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "datasets/scene/scene.h"
#include "server/metrics/core/prediction.h"
#include "server/metrics/core/scene_metrics.h"

namespace trajbench::metrics {

inline constexpr int kMultiModalK = 6;

struct MarginalOptions {
  // A final error strictly above this is a miss (metres); A2 uses 2.0.
  double miss_threshold = 2.0;
};

// The scalar results without the per-step curves: the allocation-free path (SceneMetrics holds
// std::map entries and vectors). Fields mirror the keys of the contract above.
struct MarginalScores {
  std::optional<double> min_ade1, min_fde1, min_ade6, min_fde6, mr1, mr6, brier_min_fde6;
  std::optional<double> a2_min_ade6, a2_min_fde6, a2_mr6, a2_brier_min_fde6;
  std::optional<double> diversity;
  // Modes behind the curves: the most probable one and the min-ADE one of the top 6 (-1 if none).
  int top_mode = -1;
  int min_ade6_mode = -1;
};

absl::StatusOr<MarginalScores> ComputeMarginalScores(const scene::Scene& scene,
                                                     const Prediction& prediction,
                                                     const MarginalOptions& options = {});

// The present values of `scores` as weight-1 entries of a SceneMetrics (no curves).
SceneMetrics ToSceneMetrics(const std::string& scene_id, const MarginalScores& scores);

// ComputeMarginalScores + ToSceneMetrics + the curves.
absl::StatusOr<SceneMetrics> ScoreMarginal(const scene::Scene& scene, const Prediction& prediction,
                                           const MarginalOptions& options = {});

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_MARGINAL_MARGINAL_METRICS_H_
