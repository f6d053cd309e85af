#include "server/metrics/marginal/joint_metrics.h"

#include <algorithm>
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/metrics/marginal/displacement_errors.h"
#include "server/metrics/marginal/diversity.h"
#include "server/metrics/marginal/marginal_metrics.h"
#include "server/metrics/marginal/offroad.h"
#include "server/metrics/marginal/scene_consistency.h"
#include "server/metrics/marginal/top_modes.h"
#include "server/metrics/marginal/truth_checks.h"

namespace trajbench::metrics {
namespace {

// The errors of one scene mode.
struct WorldErrors {
  std::optional<double> scene_ade;  // pooled over agent-steps
  std::optional<double> scene_fde;  // mean over agents with a valid last step (= world FDE)
  double mean_actor_ade = 0.0;      // mean over the same agents of their own ADE
  int misses = 0;                   // of those agents, FDE > threshold
  int actors = 0;                   // agents with a valid last step
};

WorldErrors ErrorsOfMode(const scene::Scene& scene, const Prediction& prediction, int mode,
                         const std::vector<int>& agents, const std::vector<int>& slots,
                         double miss_threshold) {
  WorldErrors world;
  ErrorSum pooled;
  double fde_sum = 0.0;
  double actor_ade_sum = 0.0;
  for (size_t i = 0; i < agents.size(); ++i) {
    const scene::AgentFuture& truth = scene.truth.agents[agents[i]];
    const TrajectoryView trajectory = ModeTrajectory(prediction, mode, slots[i]);
    const ErrorSum agent_sum = ValidErrorSum(trajectory, truth.positions, truth.valid);
    pooled.sum += agent_sum.sum;
    pooled.count += agent_sum.count;
    const std::optional<double> fde =
        FinalDisplacementError(trajectory, truth.positions, truth.valid);
    if (!fde.has_value()) continue;
    // A valid last step implies at least one valid step, so the actor's ADE exists.
    fde_sum += *fde;
    actor_ade_sum += agent_sum.sum / agent_sum.count;
    if (*fde > miss_threshold) ++world.misses;
    ++world.actors;
  }
  if (pooled.count > 0) world.scene_ade = pooled.sum / pooled.count;
  if (world.actors > 0) {
    world.scene_fde = fde_sum / world.actors;
    world.mean_actor_ade = actor_ade_sum / world.actors;
  }
  return world;
}

}  // namespace

absl::StatusOr<SceneMetrics> ScoreJoint(const scene::Scene& scene, const Prediction& prediction,
                                        const JointOptions& options) {
  const std::vector<int>& agents = scene.truth.evaluated_agents;
  if (agents.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("scene ", scene.input.scene_id, ": no evaluated agent to score"));
  }
  TRAJBENCH_RETURN_IF_ERROR(CheckTruthShapes(scene, agents));
  PredictionRequirements requirements;
  requirements.num_steps = scene.truth.num_future_steps;
  requirements.agents = agents;
  TRAJBENCH_RETURN_IF_ERROR(ValidatePrediction(scene.input, prediction, requirements));
  std::vector<int> slots;
  slots.reserve(agents.size());
  for (int agent : agents) {
    TRAJBENCH_ASSIGN_OR_RETURN(const int slot, PredictionSlot(scene.input, prediction, agent));
    slots.push_back(slot);
  }

  std::array<int, kMultiModalK> top_storage{};
  const int num_top = SelectTopModes(prediction.probabilities, top_storage);
  const std::span<const int> top(top_storage.data(), static_cast<size_t>(num_top));
  std::array<double, kMultiModalK> renormalised{};
  RenormaliseSelected(prediction.probabilities, top, renormalised);

  SceneMetrics metrics;
  metrics.scene_id = scene.input.scene_id;
  std::array<WorldErrors, kMultiModalK> worlds;
  for (int i = 0; i < num_top; ++i) {
    worlds[i] = ErrorsOfMode(scene, prediction, top[i], agents, slots, options.miss_threshold);
  }
  if (worlds[0].scene_ade.has_value()) {
    double min_ade = *worlds[0].scene_ade;
    for (int i = 1; i < num_top; ++i) min_ade = std::min(min_ade, *worlds[i].scene_ade);
    metrics.Set("minSADE1", *worlds[0].scene_ade);
    metrics.Set("minSADE6", min_ade);
  }
  if (worlds[0].scene_fde.has_value()) {
    int best = 0;  // the first lowest world FDE in probability order
    for (int i = 1; i < num_top; ++i) {
      if (*worlds[i].scene_fde < *worlds[best].scene_fde) best = i;
    }
    const WorldErrors& world = worlds[best];
    metrics.Set("minSFDE1", *worlds[0].scene_fde);
    metrics.Set("minSFDE6", *world.scene_fde);
    metrics.Set("avgMinFDE6", *world.scene_fde);
    metrics.Set("avgMinADE6", world.mean_actor_ade);
    metrics.SetRatio("actorMR6", world.misses, world.actors);
    metrics.Set("avgBrierMinFDE6", BrierError(*world.scene_fde, renormalised[best]));
  }

  const PairCount collisions = CountCollisions(prediction, top, slots, options.collision_distance);
  metrics.SetRatio("collision_rate", collisions.hits, collisions.pairs);
  TRAJBENCH_ASSIGN_OR_RETURN(const std::optional<PairCount> offroad,
                             CountOffroad(scene, prediction, top, agents, slots));
  if (offroad.has_value()) metrics.SetRatio("offroad_rate", offroad->hits, offroad->pairs);
  if (const std::optional<double> diversity = FinalPositionDiversity(prediction, slots)) {
    metrics.Set("diversity", *diversity);
  }
  return metrics;
}

}  // namespace trajbench::metrics
