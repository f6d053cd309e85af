#include "server/eval/scene_request.h"

#include <algorithm>
#include <string>

#include "absl/strings/str_cat.h"

namespace trajbench::eval {

uint64_t SceneIdHash(std::string_view scene_id) {
  uint64_t hash = 14695981039346656037ULL;
  for (const char c : scene_id) {
    hash ^= static_cast<uint8_t>(c);
    hash *= 1099511628211ULL;
  }
  return hash;
}

absl::Status TruncateHorizon(int horizon_steps, scene::Scene* scene) {
  scene::SceneTruth& truth = scene->truth;
  if (horizon_steps < 1 || horizon_steps > truth.num_future_steps) {
    return absl::InvalidArgumentError(
        absl::StrCat("scene '", scene->input.scene_id, "': horizon ", horizon_steps,
                     " steps is outside [1, ", truth.num_future_steps, "] (the cached horizon)"));
  }
  if (horizon_steps == truth.num_future_steps) return absl::OkStatus();
  for (scene::AgentFuture& agent : truth.agents) {
    agent.positions = agent.positions.topRows(horizon_steps).eval();
    agent.velocities = agent.velocities.topRows(horizon_steps).eval();
    agent.headings = agent.headings.head(horizon_steps).eval();
    agent.valid = agent.valid.head(horizon_steps).eval();
  }
  if (!truth.map.traffic_lights.empty()) {
    truth.map.traffic_lights.resize(
        static_cast<size_t>(scene->input.num_history_steps + horizon_steps));
  }
  truth.num_future_steps = horizon_steps;
  return absl::OkStatus();
}

absl::StatusOr<predictor::PredictRequest> BuildPredictRequest(const scene::Scene& scene,
                                                              homogenize::Task task,
                                                              const RequestCounts& counts) {
  const scene::SceneInput& input = scene.input;
  const std::string where = absl::StrCat("scene '", input.scene_id, "'");
  predictor::PredictRequest request;
  request.task = task;
  request.horizon_steps = scene.truth.num_future_steps;
  request.dt = input.dt;
  request.num_modes = counts.num_modes;
  request.seed = counts.seed ^ SceneIdHash(input.scene_id);
  switch (task) {
    case homogenize::Task::kMarginal:
      if (!input.target_agents.empty()) {
        request.output_agents = {input.target_agents.front()};
      } else if (!scene.truth.evaluated_agents.empty()) {
        request.output_agents = {scene.truth.evaluated_agents.front()};
      } else {
        return absl::InvalidArgumentError(
            absl::StrCat(where, ": no target agent and no evaluated agent"));
      }
      break;
    case homogenize::Task::kJoint:
      request.output_agents = input.target_agents;
      for (const int evaluated : scene.truth.evaluated_agents) {
        if (std::find(input.target_agents.begin(), input.target_agents.end(), evaluated) ==
            input.target_agents.end()) {
          const bool in_range = evaluated >= 0 && evaluated < static_cast<int>(input.agents.size());
          return absl::InvalidArgumentError(absl::StrCat(
              where, ": evaluated agent ", evaluated,
              in_range ? absl::StrCat(" (id ", input.agents[static_cast<size_t>(evaluated)].id, ")")
                       : std::string(),
              " is not among the target agents the predictor is asked for"));
        }
      }
      if (request.output_agents.empty()) {
        return absl::InvalidArgumentError(absl::StrCat(where, ": no target agent"));
      }
      break;
    case homogenize::Task::kSimAgents: {
      request.num_modes = counts.num_rollouts;
      const int current = input.num_history_steps - 1;
      for (int i = 0; i < static_cast<int>(input.agents.size()); ++i) {
        const scene::StepMask& valid = input.agents[static_cast<size_t>(i)].valid;
        if (current >= 0 && current < valid.size() && valid[current]) {
          request.output_agents.push_back(i);
        }
      }
      if (request.output_agents.empty()) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, ": no agent is valid at the current step"));
      }
      break;
    }
  }
  return request;
}

}  // namespace trajbench::eval
