#include "datasets/homogenize/homogenizer.h"

#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/homogenize/agent_conversion.h"
#include "datasets/homogenize/box_size.h"
#include "datasets/homogenize/evaluation_map.h"
#include "datasets/homogenize/history_curve.h"
#include "datasets/homogenize/protocol_map.h"
#include "datasets/homogenize/step_window.h"
#include "datasets/homogenize/target_selection.h"

namespace trajbench::homogenize {
namespace {

HomogenizeOutcome Dropped(std::string reason, DecisionCounts decisions) {
  HomogenizeOutcome outcome;
  outcome.drop_reason = std::move(reason);
  outcome.decisions = std::move(decisions);
  return outcome;
}

}  // namespace

absl::StatusOr<HomogenizeOutcome> Homogenize(const scene::RawScene& raw,
                                             const HomogenizeOptions& options) {
  if (absl::Status status = scene::ValidateRawScene(raw); !status.ok()) return status;
  const int horizon = options.horizon_steps.value_or(DefaultHorizonSteps(raw.dataset));
  if (options.num_history_steps < 1 || horizon < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("scenario '", raw.scenario_id, "': num_history_steps ",
                     options.num_history_steps, " and horizon_steps ", horizon, " must be >= 1"));
  }
  DecisionCounts decisions;
  StepWindowChoice window_choice = ChooseStepWindow(raw, options.num_history_steps, horizon);
  if (!window_choice.window.has_value()) {
    return Dropped(std::move(window_choice.drop_reason), std::move(decisions));
  }
  const StepWindow& window = *window_choice.window;
  TargetChoice targets = ChooseTargets(raw, options.task, window, &decisions);
  if (targets.tracks.empty()) return Dropped(std::move(targets.drop_reason), std::move(decisions));

  ConvertedAgents agents = ConvertAgents(raw, window, &decisions);
  const std::vector<double> history_times =
      options.fit_history_curves ? HistoryTimes(raw, window) : std::vector<double>();
  for (size_t a = 0; a < agents.tracks.size(); ++a) {
    const int track = agents.tracks[a];
    AssignBoxSize(raw, track, window, &agents.futures[a]);
    if (!options.fit_history_curves) continue;
    absl::StatusOr<scene::BernsteinPiece> curve = FitHistoryCurve(raw, track, history_times);
    if (!curve.ok()) return curve.status();
    agents.histories[a].history_curve = *std::move(curve);
  }

  HomogenizeOutcome outcome;
  if (raw.ego_track_index >= 0) outcome.ego_agent = agents.agent_of_track[raw.ego_track_index];
  scene::Scene& scene = outcome.scene.emplace();
  scene::SceneInput& input = scene.input;
  input.scene_id = raw.scenario_id;
  input.source = raw.dataset;
  input.dt = window.dt;
  input.current_step = window.current_step;
  input.num_history_steps = window.num_history_steps;
  input.agents = std::move(agents.histories);
  for (int track : targets.tracks) input.target_agents.push_back(agents.agent_of_track[track]);
  input.map =
      ConvertProtocolMap(raw.map, raw.dataset,
                         {options.fit_map_pieces, options.crosswalks_both_directions}, &decisions);

  scene::SceneTruth& truth = scene.truth;
  truth.num_future_steps = window.num_future_steps;
  truth.agents = std::move(agents.futures);
  truth.evaluated_agents = input.target_agents;
  truth.map = BuildEvaluationMap(raw, window, &decisions);
  outcome.decisions = std::move(decisions);
  return outcome;
}

}  // namespace trajbench::homogenize
