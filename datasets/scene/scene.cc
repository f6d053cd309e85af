#include "datasets/scene/scene.h"

#include <cmath>
#include <unordered_set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace trajbench::scene {
namespace {

absl::Status Invalid(absl::string_view scene_id, absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat("scene '", scene_id, "': ", what));
}

// Shape and finiteness of one agent's per-step arrays. `where` names the agent and half.
absl::Status ValidateSteps(absl::string_view scene_id, absl::string_view where, int num_steps,
                           const StepPoints& positions, const StepPoints& velocities,
                           const Eigen::VectorXd& headings, const StepMask& valid) {
  const std::pair<absl::string_view, Eigen::Index> sizes[] = {
      {"positions", positions.rows()},
      {"velocities", velocities.rows()},
      {"headings", headings.size()},
      {"valid", valid.size()},
  };
  for (const auto& [name, rows] : sizes) {
    if (rows != num_steps) {
      return Invalid(scene_id,
                     absl::StrCat(where, ": ", name, " has ", rows, " rows, expected ", num_steps));
    }
  }
  for (int t = 0; t < num_steps; ++t) {
    if (!valid[t]) continue;
    if (!positions.row(t).allFinite() || !velocities.row(t).allFinite() ||
        !std::isfinite(headings[t])) {
      return Invalid(scene_id, absl::StrCat(where, " step ", t, ": valid step with a non-finite ",
                                            !positions.row(t).allFinite()    ? "position"
                                            : !velocities.row(t).allFinite() ? "velocity"
                                                                             : "heading"));
    }
  }
  return absl::OkStatus();
}

absl::Status ValidatePiece(absl::string_view scene_id, absl::string_view where,
                           const BernsteinPiece& piece) {
  if (piece.control_points.rows() == 0) {
    return Invalid(scene_id, absl::StrCat(where, ": no control points"));
  }
  if (!piece.control_points.allFinite()) {
    return Invalid(scene_id, absl::StrCat(where, ": non-finite control point"));
  }
  if (!std::isfinite(piece.s0) || !std::isfinite(piece.s1) || !(piece.s0 < piece.s1)) {
    return Invalid(scene_id, absl::StrCat(where, ": interval [", piece.s0, ", ", piece.s1,
                                          "] must be finite with s0 < s1"));
  }
  return absl::OkStatus();
}

// Indices in [0, count) and no repeats.
absl::Status ValidateIndices(absl::string_view scene_id, absl::string_view field,
                             const std::vector<int>& indices, int count) {
  std::unordered_set<int> seen;
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] < 0 || indices[i] >= count) {
      return Invalid(scene_id, absl::StrCat(field, "[", i, "] = ", indices[i],
                                            " is not an agent index (", count, " agents)"));
    }
    if (!seen.insert(indices[i]).second) {
      return Invalid(scene_id, absl::StrCat(field, "[", i, "] repeats agent ", indices[i]));
    }
  }
  return absl::OkStatus();
}

std::string AgentName(int index, const AgentHistory& agent) {
  return absl::StrCat("agent ", index, " (id '", agent.native_id, "')");
}

}  // namespace

absl::Status ValidateSceneInput(const SceneInput& input) {
  const absl::string_view id = input.scene_id;
  if (!std::isfinite(input.dt) || input.dt <= 0.0) {
    return Invalid(id, absl::StrCat("dt ", input.dt, " must be finite and > 0"));
  }
  if (input.num_history_steps < 1) {
    return Invalid(id, absl::StrCat("num_history_steps ", input.num_history_steps, " < 1"));
  }
  if (input.current_step < input.num_history_steps - 1) {
    return Invalid(id, absl::StrCat("current_step ", input.current_step, " leaves no room for ",
                                    input.num_history_steps, " history steps"));
  }
  std::unordered_set<int64_t> ids;
  for (int a = 0; a < static_cast<int>(input.agents.size()); ++a) {
    const AgentHistory& agent = input.agents[a];
    const std::string name = AgentName(a, agent);
    if (!ids.insert(agent.id).second) {
      return Invalid(id, absl::StrCat(name, " repeats the id ", agent.id));
    }
    if (absl::Status status =
            ValidateSteps(id, absl::StrCat(name, " history"), input.num_history_steps,
                          agent.positions, agent.velocities, agent.headings, agent.valid);
        !status.ok()) {
      return status;
    }
    if (agent.history_curve.control_points.rows() > 0) {
      if (absl::Status status =
              ValidatePiece(id, absl::StrCat(name, " history curve"), agent.history_curve);
          !status.ok()) {
        return status;
      }
    }
  }
  if (absl::Status status = ValidateIndices(id, "target_agents", input.target_agents,
                                            static_cast<int>(input.agents.size()));
      !status.ok()) {
    return status;
  }
  for (size_t m = 0; m < input.map.size(); ++m) {
    const MapElement& element = input.map[m];
    for (size_t p = 0; p < element.pieces.size(); ++p) {
      if (absl::Status status =
              ValidatePiece(id, absl::StrCat("map element ", m, " (id ", element.id, ") piece ", p),
                            element.pieces[p]);
          !status.ok()) {
        return status;
      }
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateScene(const Scene& scene) {
  if (absl::Status status = ValidateSceneInput(scene.input); !status.ok()) return status;
  const SceneInput& input = scene.input;
  const SceneTruth& truth = scene.truth;
  const absl::string_view id = input.scene_id;
  if (truth.agents.size() != input.agents.size()) {
    return Invalid(id, absl::StrCat("truth has ", truth.agents.size(), " agents, input has ",
                                    input.agents.size()));
  }
  if (truth.num_future_steps < 1) {
    return Invalid(id, absl::StrCat("num_future_steps ", truth.num_future_steps, " < 1"));
  }
  for (int a = 0; a < static_cast<int>(truth.agents.size()); ++a) {
    const AgentFuture& future = truth.agents[a];
    const std::string name = AgentName(a, input.agents[a]);
    if (absl::Status status =
            ValidateSteps(id, absl::StrCat(name, " future"), truth.num_future_steps,
                          future.positions, future.velocities, future.headings, future.valid);
        !status.ok()) {
      return status;
    }
    for (const auto& [size_name, size] :
         {std::pair<absl::string_view, double>{"length", future.length},
          {"width", future.width},
          {"height", future.height}}) {
      if (!std::isfinite(size) || size < 0.0) {
        return Invalid(
            id, absl::StrCat(name, ": box ", size_name, " ", size, " must be finite and >= 0"));
      }
    }
  }
  if (absl::Status status = ValidateIndices(id, "evaluated_agents", truth.evaluated_agents,
                                            static_cast<int>(input.agents.size()));
      !status.ok()) {
    return status;
  }
  const size_t num_steps =
      static_cast<size_t>(input.num_history_steps) + static_cast<size_t>(truth.num_future_steps);
  if (!truth.map.traffic_lights.empty() && truth.map.traffic_lights.size() != num_steps) {
    return Invalid(id, absl::StrCat("traffic_lights has ", truth.map.traffic_lights.size(),
                                    " steps, expected 0 or ", num_steps, " (history + future)"));
  }
  return absl::OkStatus();
}

}  // namespace trajbench::scene
