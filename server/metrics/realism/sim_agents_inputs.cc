#include "server/metrics/realism/sim_agents_inputs.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/a2_box_sizes.h"
#include "datasets/argoverse2/a2_road_edges.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::metrics {
namespace {

Polyline3f ToPolyline3f(const scene::MapPoints& points) {
  Polyline3f polyline;
  polyline.reserve(points.size());
  for (const Eigen::Vector3d& point : points) polyline.push_back(point.cast<float>());
  return polyline;
}

Polyline3f ToPolyline3f(const scene::Polyline& polyline2d) {
  Polyline3f polyline;
  polyline.reserve(polyline2d.points().size());
  for (const Eigen::Vector2d& point : polyline2d.points()) {
    polyline.emplace_back(static_cast<float>(point.x()), static_cast<float>(point.y()), 0.0f);
  }
  return polyline;
}

bool HasRoadEdge(const std::vector<Polyline3f>& road_edges) {
  for (const Polyline3f& edge : road_edges) {
    if (edge.size() >= 2) return true;
  }
  return false;
}

// Rollouts of the log's objects and future steps, every value 0.
SimAgentsRollouts SizedRollouts(int num_rollouts, const SimAgentsLog& log) {
  SimAgentsRollouts rollouts;
  rollouts.num_rollouts = num_rollouts;
  rollouts.num_objects = log.num_objects();
  rollouts.num_future_steps = log.num_future_steps;
  const size_t values = static_cast<size_t>(num_rollouts) *
                        static_cast<size_t>(rollouts.num_objects) *
                        static_cast<size_t>(rollouts.num_future_steps);
  rollouts.x.assign(values, 0.0f);
  rollouts.y.assign(values, 0.0f);
  rollouts.z.assign(values, 0.0f);
  rollouts.heading.assign(values, 0.0f);
  return rollouts;
}

absl::Status CheckRoadEdges(const SimAgentsLog& log) {
  if (HasRoadEdge(log.road_edges)) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat(
      "scenario ", log.scenario_id, ": no road edge with >= 2 points for the Sim Agents log"));
}

// The step of the log: the reference's fixed 0.1 s when the timestamps are 10 Hz (WO timestamps
// carry rounding noise, which the reference ignores), else their mean spacing.
float LogStep(const std::vector<double>& timestamps, int num_steps) {
  constexpr double kTenHertz = 0.1;
  constexpr double kTenHertzTolerance = 1e-3;
  const double span = timestamps[static_cast<size_t>(num_steps - 1)] - timestamps.front();
  const double mean = span / static_cast<double>(num_steps - 1);
  if (std::abs(mean - kTenHertz) < kTenHertzTolerance) return static_cast<float>(kTenHertz);
  return static_cast<float>(mean);
}

std::vector<SignalState> SignalStatesOfStep(const scene::RawDynamicMapState& state) {
  std::vector<SignalState> signals;
  signals.reserve(state.lane_states.size());
  for (const scene::RawSignalState& lane_state : state.lane_states) {
    SignalState signal;
    signal.lane_id = lane_state.lane;
    signal.state = lane_state.state;
    // A state without a stop point keeps the proto default (0, 0, 0).
    if (lane_state.stop_point.has_value()) signal.stop_point = lane_state.stop_point->cast<float>();
    signals.push_back(signal);
  }
  return signals;
}

std::string SubmissionWhere(const waymo::SimAgentsScenarioRollouts& submission, size_t rollout) {
  return absl::StrCat("submission scenario ", submission.scenario_id, ", rollout ", rollout);
}

}  // namespace

absl::StatusOr<SimAgentsLog> SimAgentsLogFromRawScene(const scene::RawScene& raw, int current_step,
                                                      int num_future_steps) {
  TRAJBENCH_RETURN_IF_ERROR(scene::ValidateRawScene(raw));
  const int available = static_cast<int>(raw.timestamps_seconds.size());
  if (current_step < 0 || num_future_steps < 1 || current_step + 1 + num_future_steps > available) {
    return absl::InvalidArgumentError(absl::StrCat(
        "scenario ", raw.scenario_id, ": Sim Agents log needs current_step ", current_step,
        " + 1 + ", num_future_steps, " future steps = ", current_step + 1 + num_future_steps,
        " steps (current_step >= 0, future steps >= 1), the scene has ", available));
  }
  SimAgentsLog log;
  log.scenario_id = raw.scenario_id;
  log.current_step = current_step;
  log.num_future_steps = num_future_steps;
  const int num_steps = log.num_steps();
  log.dt = LogStep(raw.timestamps_seconds, num_steps);

  std::set<int> evaluated_tracks;
  if (raw.ego_track_index >= 0) evaluated_tracks.insert(raw.ego_track_index);
  for (const int index : scene::ScoredTrackIndices(raw)) evaluated_tracks.insert(index);

  const bool a2 = raw.dataset == scene::DatasetId::kArgoverse2;
  for (size_t i = 0; i < raw.tracks.size(); ++i) {
    const scene::RawTrack& track = raw.tracks[i];
    const scene::RawState& current = track.states[static_cast<size_t>(current_step)];
    if (!current.valid) continue;
    SimAgentsObject object;
    object.id = track.numeric_id;
    object.type = track.type;
    object.evaluated = evaluated_tracks.count(static_cast<int>(i)) > 0;
    object.x.reserve(static_cast<size_t>(num_steps));
    object.y.reserve(static_cast<size_t>(num_steps));
    object.z.reserve(static_cast<size_t>(num_steps));
    object.heading.reserve(static_cast<size_t>(num_steps));
    object.valid.reserve(static_cast<size_t>(num_steps));
    for (int t = 0; t < num_steps; ++t) {
      const scene::RawState& state = track.states[static_cast<size_t>(t)];
      object.x.push_back(static_cast<float>(state.x));
      object.y.push_back(static_cast<float>(state.y));
      object.z.push_back(static_cast<float>(state.z));
      object.heading.push_back(static_cast<float>(state.heading));
      object.valid.push_back(state.valid ? 1 : 0);
    }
    if (a2) {
      const argoverse2::BoxSize box = argoverse2::A2DefaultBoxSize(track.native_type);
      object.length = static_cast<float>(box.length);
      object.width = static_cast<float>(box.width);
      object.height = static_cast<float>(box.height);
    } else {
      object.length = static_cast<float>(current.length);
      object.width = static_cast<float>(current.width);
      object.height = static_cast<float>(current.height);
    }
    log.objects.push_back(std::move(object));
  }

  if (a2) {
    for (const scene::Polyline& edge :
         argoverse2::RoadEdgesFromDrivableAreas(raw.map.drivable_areas)) {
      log.road_edges.push_back(ToPolyline3f(edge));
    }
  } else {
    for (const scene::RawRoadEdge& edge : raw.map.road_edges) {
      log.road_edges.push_back(ToPolyline3f(edge.polyline));
    }
  }
  TRAJBENCH_RETURN_IF_ERROR(CheckRoadEdges(log));

  for (const scene::RawLane& lane : raw.map.lanes) {
    if (lane.wo_type != scene::WoLaneType::kSurfaceStreet) continue;
    log.signal_lanes.push_back(SignalLane{lane.id, ToPolyline3f(lane.centerline)});
  }
  if (!raw.dynamic_map_states.empty()) {
    log.signal_states.resize(static_cast<size_t>(num_steps));
    const size_t stored = std::min(raw.dynamic_map_states.size(), static_cast<size_t>(num_steps));
    for (size_t t = 0; t < stored; ++t) {
      log.signal_states[t] = SignalStatesOfStep(raw.dynamic_map_states[t]);
    }
  }
  return log;
}

absl::StatusOr<SimAgentsLog> SimAgentsLogFromScene(const scene::Scene& scene) {
  TRAJBENCH_RETURN_IF_ERROR(scene::ValidateScene(scene));
  const scene::SceneInput& input = scene.input;
  const scene::SceneTruth& truth = scene.truth;
  SimAgentsLog log;
  log.scenario_id = input.scene_id;
  log.dt = static_cast<float>(input.dt);
  log.current_step = input.num_history_steps - 1;
  log.num_future_steps = truth.num_future_steps;
  const int history = input.num_history_steps;
  const int num_steps = log.num_steps();

  std::set<int> evaluated(truth.evaluated_agents.begin(), truth.evaluated_agents.end());
  for (size_t i = 0; i < input.agents.size(); ++i) {
    const scene::AgentHistory& past = input.agents[i];
    const scene::AgentFuture& future = truth.agents[i];
    if (!past.valid(history - 1)) continue;
    SimAgentsObject object;
    object.id = past.id;
    object.type = past.type;
    object.evaluated = evaluated.count(static_cast<int>(i)) > 0;
    object.x.resize(static_cast<size_t>(num_steps));
    object.y.resize(static_cast<size_t>(num_steps));
    object.z.assign(static_cast<size_t>(num_steps), 0.0f);
    object.heading.resize(static_cast<size_t>(num_steps));
    object.valid.resize(static_cast<size_t>(num_steps));
    for (int t = 0; t < num_steps; ++t) {
      const bool in_history = t < history;
      const int row = in_history ? t : t - history;
      const scene::StepPoints& positions = in_history ? past.positions : future.positions;
      const Eigen::VectorXd& headings = in_history ? past.headings : future.headings;
      const scene::StepMask& valid = in_history ? past.valid : future.valid;
      object.x[static_cast<size_t>(t)] = static_cast<float>(positions(row, 0));
      object.y[static_cast<size_t>(t)] = static_cast<float>(positions(row, 1));
      object.heading[static_cast<size_t>(t)] = static_cast<float>(headings(row));
      object.valid[static_cast<size_t>(t)] = valid(row) ? 1 : 0;
    }
    object.length = static_cast<float>(future.length);
    object.width = static_cast<float>(future.width);
    object.height = static_cast<float>(future.height);
    log.objects.push_back(std::move(object));
  }

  for (const scene::MapElement& edge : truth.map.road_edges) {
    log.road_edges.push_back(ToPolyline3f(edge.polyline));
  }
  TRAJBENCH_RETURN_IF_ERROR(CheckRoadEdges(log));
  for (const scene::MapElement& lane : truth.map.signal_lanes) {
    log.signal_lanes.push_back(SignalLane{lane.id, ToPolyline3f(lane.polyline)});
  }
  log.signal_states.reserve(truth.map.traffic_lights.size());
  for (const std::vector<scene::TrafficLightState>& step : truth.map.traffic_lights) {
    std::vector<SignalState> signals;
    signals.reserve(step.size());
    for (const scene::TrafficLightState& light : step) {
      SignalState signal;
      signal.lane_id = light.lane_id;
      signal.state = light.state;
      if (light.stop_point.has_value()) {
        signal.stop_point = Eigen::Vector3f(static_cast<float>(light.stop_point->x()),
                                            static_cast<float>(light.stop_point->y()), 0.0f);
      }
      signals.push_back(signal);
    }
    log.signal_states.push_back(std::move(signals));
  }
  return log;
}

absl::StatusOr<SimAgentsRollouts> RolloutsFromSubmission(
    const waymo::SimAgentsScenarioRollouts& submission, const SimAgentsLog& log) {
  if (submission.scenario_id != log.scenario_id) {
    return absl::InvalidArgumentError(absl::StrCat("submission scenario ", submission.scenario_id,
                                                   " does not match the log's scenario ",
                                                   log.scenario_id));
  }
  if (submission.joint_scenes.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("submission scenario ", submission.scenario_id, ": no rollout"));
  }
  std::unordered_map<int64_t, int> object_of_id;
  for (int o = 0; o < log.num_objects(); ++o) {
    object_of_id[log.objects[static_cast<size_t>(o)].id] = o;
  }
  SimAgentsRollouts rollouts = SizedRollouts(static_cast<int>(submission.joint_scenes.size()), log);
  const size_t steps = static_cast<size_t>(log.num_future_steps);
  for (size_t r = 0; r < submission.joint_scenes.size(); ++r) {
    std::vector<uint8_t> seen(static_cast<size_t>(log.num_objects()), 0);
    for (const waymo::SimAgentsTrajectory& trajectory : submission.joint_scenes[r].trajectories) {
      const auto found = object_of_id.find(trajectory.object_id);
      if (found == object_of_id.end()) {
        return absl::InvalidArgumentError(
            absl::StrCat(SubmissionWhere(submission, r), ": object ", trajectory.object_id,
                         " is not simulated (not valid at the current step of the log)"));
      }
      const int o = found->second;
      if (seen[static_cast<size_t>(o)] != 0) {
        return absl::InvalidArgumentError(absl::StrCat(SubmissionWhere(submission, r), ": object ",
                                                       trajectory.object_id, " appears twice"));
      }
      seen[static_cast<size_t>(o)] = 1;
      if (trajectory.x.size() != steps || trajectory.y.size() != steps ||
          trajectory.z.size() != steps || trajectory.heading.size() != steps) {
        return absl::InvalidArgumentError(absl::StrCat(
            SubmissionWhere(submission, r), ": object ", trajectory.object_id, " needs ", steps,
            " steps of x, y, z and heading (got ", trajectory.x.size(), ", ", trajectory.y.size(),
            ", ", trajectory.z.size(), ", ", trajectory.heading.size(), ")"));
      }
      for (size_t t = 0; t < steps; ++t) {
        if (!std::isfinite(trajectory.x[t]) || !std::isfinite(trajectory.y[t]) ||
            !std::isfinite(trajectory.z[t]) || !std::isfinite(trajectory.heading[t])) {
          return absl::InvalidArgumentError(absl::StrCat(SubmissionWhere(submission, r),
                                                         ": object ", trajectory.object_id,
                                                         ", step ", t, ": value not finite"));
        }
        const size_t index = rollouts.Index(static_cast<int>(r), o, static_cast<int>(t));
        rollouts.x[index] = trajectory.x[t];
        rollouts.y[index] = trajectory.y[t];
        rollouts.z[index] = trajectory.z[t];
        rollouts.heading[index] = trajectory.heading[t];
      }
    }
    for (int o = 0; o < log.num_objects(); ++o) {
      if (seen[static_cast<size_t>(o)] == 0) {
        return absl::InvalidArgumentError(
            absl::StrCat(SubmissionWhere(submission, r), ": simulated object ",
                         log.objects[static_cast<size_t>(o)].id, " is missing"));
      }
    }
  }
  return rollouts;
}

absl::StatusOr<SimAgentsRollouts> RolloutsFromPrediction(const scene::SceneInput& input,
                                                         const Prediction& prediction,
                                                         const SimAgentsLog& log) {
  PredictionRequirements requirements;
  requirements.num_steps = log.num_future_steps;
  requirements.min_modes = 1;
  requirements.probabilities_sum_to_one = false;
  TRAJBENCH_RETURN_IF_ERROR(ValidatePrediction(input, prediction, requirements));
  std::unordered_map<int64_t, int> slot_of_id;
  for (size_t slot = 0; slot < prediction.agents.size(); ++slot) {
    slot_of_id[input.agents[static_cast<size_t>(prediction.agents[slot])].id] =
        static_cast<int>(slot);
  }
  SimAgentsRollouts rollouts = SizedRollouts(prediction.num_modes, log);
  for (int o = 0; o < log.num_objects(); ++o) {
    const int64_t id = log.objects[static_cast<size_t>(o)].id;
    const auto found = slot_of_id.find(id);
    if (found == slot_of_id.end()) {
      return absl::InvalidArgumentError(absl::StrCat("scene ", input.scene_id,
                                                     ": the prediction has no rollout of "
                                                     "simulated agent ",
                                                     id));
    }
    for (int r = 0; r < prediction.num_modes; ++r) {
      for (int t = 0; t < log.num_future_steps; ++t) {
        const size_t index = rollouts.Index(r, o, t);
        rollouts.x[index] = static_cast<float>(prediction.x(r, found->second, t));
        rollouts.y[index] = static_cast<float>(prediction.y(r, found->second, t));
        rollouts.heading[index] = static_cast<float>(prediction.heading(r, found->second, t));
      }
    }
  }
  return rollouts;
}

}  // namespace trajbench::metrics
