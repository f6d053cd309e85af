#include "server/metrics/marginal/truth_checks.h"

#include <string>

#include "absl/strings/str_cat.h"

namespace trajbench::metrics {

absl::Status CheckTruthShapes(const scene::Scene& scene, std::span<const int> agents) {
  const scene::SceneTruth& truth = scene.truth;
  const std::string& scene_id = scene.input.scene_id;
  if (truth.agents.size() != scene.input.agents.size()) {
    return absl::InvalidArgumentError(absl::StrCat("scene ", scene_id, ": truth has ",
                                                   truth.agents.size(), " agents, input has ",
                                                   scene.input.agents.size()));
  }
  if (truth.num_future_steps < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("scene ", scene_id, ": num_future_steps = ", truth.num_future_steps));
  }
  const int num_agents = static_cast<int>(truth.agents.size());
  for (int agent : agents) {
    if (agent < 0 || agent >= num_agents) {
      return absl::InvalidArgumentError(absl::StrCat("scene ", scene_id, ": agent index ", agent,
                                                     " out of range (", num_agents, " agents)"));
    }
    const scene::AgentFuture& future = truth.agents[agent];
    if (future.positions.rows() != truth.num_future_steps ||
        future.valid.size() != truth.num_future_steps) {
      return absl::InvalidArgumentError(
          absl::StrCat("scene ", scene_id, ": agent ", agent, " (id ", scene.input.agents[agent].id,
                       ") future has ", future.positions.rows(), " positions and ",
                       future.valid.size(), " valid flags, expected ", truth.num_future_steps));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<int> PredictionSlot(const scene::SceneInput& input, const Prediction& prediction,
                                   int agent) {
  for (size_t slot = 0; slot < prediction.agents.size(); ++slot) {
    if (prediction.agents[slot] == agent) return static_cast<int>(slot);
  }
  const std::string id = agent >= 0 && agent < static_cast<int>(input.agents.size())
                             ? absl::StrCat(" (id ", input.agents[agent].id, ")")
                             : std::string();
  return absl::InvalidArgumentError(
      absl::StrCat("scene ", input.scene_id, ": prediction is missing agent ", agent, id));
}

}  // namespace trajbench::metrics
