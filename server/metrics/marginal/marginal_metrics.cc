#include "server/metrics/marginal/marginal_metrics.h"

#include <array>
#include <span>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/metrics/marginal/displacement_errors.h"
#include "server/metrics/marginal/diversity.h"
#include "server/metrics/marginal/top_modes.h"
#include "server/metrics/marginal/truth_checks.h"

namespace trajbench::metrics {
namespace {

absl::StatusOr<int> MarginalTarget(const scene::Scene& scene) {
  if (!scene.input.target_agents.empty()) return scene.input.target_agents.front();
  if (!scene.truth.evaluated_agents.empty()) return scene.truth.evaluated_agents.front();
  return absl::InvalidArgumentError(absl::StrCat(
      "scene ", scene.input.scene_id, ": no target agent and no evaluated agent to score"));
}

void SetIfPresent(SceneMetrics& metrics, const char* key, const std::optional<double>& value) {
  if (value.has_value()) metrics.Set(key, *value);
}

}  // namespace

absl::StatusOr<MarginalScores> ComputeMarginalScores(const scene::Scene& scene,
                                                     const Prediction& prediction,
                                                     const MarginalOptions& options) {
  TRAJBENCH_ASSIGN_OR_RETURN(const int target, MarginalTarget(scene));
  const std::array<int, 1> targets = {target};
  TRAJBENCH_RETURN_IF_ERROR(CheckTruthShapes(scene, targets));
  PredictionRequirements requirements;
  requirements.num_steps = scene.truth.num_future_steps;
  requirements.agents = {target};
  TRAJBENCH_RETURN_IF_ERROR(ValidatePrediction(scene.input, prediction, requirements));
  TRAJBENCH_ASSIGN_OR_RETURN(const int slot, PredictionSlot(scene.input, prediction, target));

  const scene::AgentFuture& truth = scene.truth.agents[target];
  std::array<int, kMultiModalK> top{};
  const int num_top = SelectTopModes(prediction.probabilities, top);
  std::array<double, kMultiModalK> renormalised{};
  RenormaliseSelected(prediction.probabilities, std::span<const int>(top.data(), num_top),
                      renormalised);

  MarginalScores scores;
  std::array<std::optional<double>, kMultiModalK> ade{};
  std::array<std::optional<double>, kMultiModalK> fde{};
  for (int i = 0; i < num_top; ++i) {
    const TrajectoryView trajectory = ModeTrajectory(prediction, top[i], slot);
    ade[i] = AverageDisplacementError(trajectory, truth.positions, truth.valid);
    fde[i] = FinalDisplacementError(trajectory, truth.positions, truth.valid);
  }
  // Without a valid future step nothing applies (ADE absent implies FDE absent).
  if (!ade[0].has_value()) return scores;

  const auto is_miss = [&](double error) { return error > options.miss_threshold ? 1.0 : 0.0; };
  scores.top_mode = top[0];
  scores.min_ade1 = ade[0];
  scores.min_fde1 = fde[0];
  if (fde[0].has_value()) scores.mr1 = is_miss(*fde[0]);

  int min_ade = 0;
  int min_fde = 0;  // the first index of the smallest FDE in the sorted order (A2's k*)
  for (int i = 1; i < num_top; ++i) {
    if (*ade[i] < *ade[min_ade]) min_ade = i;
    if (fde[0].has_value() && *fde[i] < *fde[min_fde]) min_fde = i;
  }
  scores.min_ade6 = ade[min_ade];
  scores.min_ade6_mode = top[min_ade];
  if (fde[0].has_value()) {
    const double best_fde = *fde[min_fde];
    const double brier = BrierError(best_fde, renormalised[min_fde]);
    scores.min_fde6 = best_fde;
    scores.mr6 = is_miss(best_fde);
    scores.brier_min_fde6 = brier;
    scores.a2_min_ade6 = ade[min_fde];
    scores.a2_min_fde6 = best_fde;
    scores.a2_mr6 = is_miss(best_fde);
    scores.a2_brier_min_fde6 = brier;
  }
  const std::array<int, 1> slots = {slot};
  scores.diversity = FinalPositionDiversity(prediction, slots);
  return scores;
}

SceneMetrics ToSceneMetrics(const std::string& scene_id, const MarginalScores& scores) {
  SceneMetrics metrics;
  metrics.scene_id = scene_id;
  SetIfPresent(metrics, "minADE1", scores.min_ade1);
  SetIfPresent(metrics, "minFDE1", scores.min_fde1);
  SetIfPresent(metrics, "minADE6", scores.min_ade6);
  SetIfPresent(metrics, "minFDE6", scores.min_fde6);
  SetIfPresent(metrics, "MR1", scores.mr1);
  SetIfPresent(metrics, "MR6", scores.mr6);
  SetIfPresent(metrics, "brierMinFDE6", scores.brier_min_fde6);
  SetIfPresent(metrics, "a2.minADE6", scores.a2_min_ade6);
  SetIfPresent(metrics, "a2.minFDE6", scores.a2_min_fde6);
  SetIfPresent(metrics, "a2.MR6", scores.a2_mr6);
  SetIfPresent(metrics, "a2.brierMinFDE6", scores.a2_brier_min_fde6);
  SetIfPresent(metrics, "diversity", scores.diversity);
  return metrics;
}

absl::StatusOr<SceneMetrics> ScoreMarginal(const scene::Scene& scene, const Prediction& prediction,
                                           const MarginalOptions& options) {
  TRAJBENCH_ASSIGN_OR_RETURN(const MarginalScores scores,
                             ComputeMarginalScores(scene, prediction, options));
  SceneMetrics metrics = ToSceneMetrics(scene.input.scene_id, scores);
  if (scores.top_mode < 0) return metrics;
  TRAJBENCH_ASSIGN_OR_RETURN(const int target, MarginalTarget(scene));
  const scene::AgentFuture& truth = scene.truth.agents[target];
  if (!truth.valid.all()) return metrics;
  TRAJBENCH_ASSIGN_OR_RETURN(const int slot, PredictionSlot(scene.input, prediction, target));
  const auto curve = [&](int mode) {
    std::vector<double> errors(static_cast<size_t>(prediction.num_steps));
    StepErrors(ModeTrajectory(prediction, mode, slot), truth.positions, truth.valid, errors);
    return errors;
  };
  metrics.curves["error_per_step.minFDE1"] = curve(scores.top_mode);
  metrics.curves["error_per_step.minADE6"] = curve(scores.min_ade6_mode);
  return metrics;
}

}  // namespace trajbench::metrics
