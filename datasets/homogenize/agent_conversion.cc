#include "datasets/homogenize/agent_conversion.h"

#include <cstdint>
#include <string>
#include <unordered_set>

#include "absl/strings/str_cat.h"

namespace trajbench::homogenize {
namespace {

bool HasValidHistory(const scene::RawTrack& track, const StepWindow& window) {
  for (int step = 0; step <= window.current_step; ++step) {
    if (track.states[step].valid) return true;
  }
  return false;
}

// Copies native steps first .. first + rows - 1 into the per-step arrays.
void CopySteps(const scene::RawTrack& track, int first, int rows, scene::StepPoints* positions,
               scene::StepPoints* velocities, Eigen::VectorXd* headings, scene::StepMask* valid) {
  positions->resize(rows, 2);
  velocities->resize(rows, 2);
  headings->resize(rows);
  valid->resize(rows);
  for (int row = 0; row < rows; ++row) {
    const scene::RawState& state = track.states[first + row];
    positions->row(row) << state.x, state.y;
    velocities->row(row) << state.vx, state.vy;
    (*headings)(row) = state.heading;
    (*valid)(row) = state.valid;
  }
}

}  // namespace

ConvertedAgents ConvertAgents(const scene::RawScene& raw, const StepWindow& window,
                              DecisionCounts* decisions) {
  ConvertedAgents agents;
  const int num_tracks = static_cast<int>(raw.tracks.size());
  agents.agent_of_track.assign(num_tracks, -1);
  std::unordered_set<int64_t> used_ids;
  for (const scene::RawTrack& track : raw.tracks) used_ids.insert(track.numeric_id);
  std::unordered_set<int64_t> assigned_ids;
  int64_t next_free_id = -1;
  for (int t = 0; t < num_tracks; ++t) {
    const scene::RawTrack& track = raw.tracks[t];
    if (!HasValidHistory(track, window)) {
      ++(*decisions)["agents.removed_no_valid_history"];
      continue;
    }
    agents.agent_of_track[t] = static_cast<int>(agents.histories.size());
    agents.tracks.push_back(t);
    scene::AgentHistory& history = agents.histories.emplace_back();
    history.id = track.numeric_id;
    if (!assigned_ids.insert(history.id).second) {
      while (used_ids.contains(next_free_id)) --next_free_id;
      history.id = next_free_id;
      used_ids.insert(history.id);
      assigned_ids.insert(history.id);
      ++(*decisions)["agents.id_reassigned"];
    }
    history.native_id = track.native_id;
    history.type = track.type;
    CopySteps(track, 0, window.num_history_steps, &history.positions, &history.velocities,
              &history.headings, &history.valid);
    scene::AgentFuture& future = agents.futures.emplace_back();
    CopySteps(track, window.current_step + 1, window.num_future_steps, &future.positions,
              &future.velocities, &future.headings, &future.valid);
    ++(*decisions)[absl::StrCat("agent_type.", track.native_type, "->",
                                std::string(scene::AgentTypeName(track.type)))];
  }
  return agents;
}

}  // namespace trajbench::homogenize
