// The protocol's agents (thesis 4.3, 5.4.1): every track with at least one valid history step is
// an agent of the scene, in track order, the ego vehicle included. History rows are native steps
// 0 .. current_step, future rows current_step + 1 .. current_step + num_future_steps (scene.h).
// AgentType is the reader's mapping to the shared taxonomy; the pairs (native type, shared type)
// are counted as "agent_type.<native>-><shared>" per agent. Tracks without a valid history step
// are counted as "agents.removed_no_valid_history".
//
// Ids: AgentHistory::id is RawTrack::numeric_id. An id already taken by an earlier agent (e.g. two
// A2 tracks whose track_id is not an integer, both -1) is replaced by the next free negative id
// (counting down from -1) that no track of the scene has, counted as "agents.id_reassigned".
//
// Box sizes and history curves are left to box_size.h and history_curve.h.
#ifndef TRAJBENCH_DATASETS_HOMOGENIZE_AGENT_CONVERSION_H_
#define TRAJBENCH_DATASETS_HOMOGENIZE_AGENT_CONVERSION_H_

#include <vector>

#include "datasets/homogenize/homogenize_outcome.h"
#include "datasets/homogenize/step_window.h"
#include "datasets/scene/raw_scene.h"
#include "datasets/scene/scene.h"

namespace trajbench::homogenize {

struct ConvertedAgents {
  std::vector<scene::AgentHistory> histories;
  std::vector<scene::AgentFuture> futures;  // parallel to histories, box sizes 0
  std::vector<int> tracks;                  // the track index of every agent
  std::vector<int> agent_of_track;          // per track: its agent index, -1 if not an agent
};

// For a scene that passed ValidateRawScene and a window that fits it.
ConvertedAgents ConvertAgents(const scene::RawScene& raw, const StepWindow& window,
                              DecisionCounts* decisions);

}  // namespace trajbench::homogenize

#endif  // TRAJBENCH_DATASETS_HOMOGENIZE_AGENT_CONVERSION_H_
