// What the homogenization of one RawScene produced: the scene, or the reason the protocol dropped
// it, and the mapping decisions taken on the way (counted by name). A drop is an outcome, not an
// error: errors are for invalid input only.
//
// Decision names are "<area>.<what>" (e.g. "map.road_line.removed", "agent_type.TYPE_OTHER->other",
// "target.skipped_ego"); each counts how often the decision was taken in the scene.
#ifndef TRAJBENCH_DATASETS_HOMOGENIZE_HOMOGENIZE_OUTCOME_H_
#define TRAJBENCH_DATASETS_HOMOGENIZE_HOMOGENIZE_OUTCOME_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "datasets/scene/scene.h"

namespace trajbench::homogenize {

using DecisionCounts = std::map<std::string, int64_t>;

// Adds n to the count of `decision`; a count of 0 adds no entry.
inline void CountDecision(DecisionCounts* decisions, const std::string& decision, int64_t n = 1) {
  if (n != 0) (*decisions)[decision] += n;
}

struct HomogenizeOutcome {
  std::optional<scene::Scene> scene;  // nullopt = dropped
  std::string drop_reason;            // empty when kept, e.g. "no_valid_marginal_target"
  DecisionCounts decisions;
  // Index into scene->input.agents of the ego vehicle (A2 "AV", WO sdc_track_index); -1 when the
  // scene has no ego track, the ego has no valid history step, or the scene was dropped.
  int ego_agent = -1;
};

}  // namespace trajbench::homogenize

#endif  // TRAJBENCH_DATASETS_HOMOGENIZE_HOMOGENIZE_OUTCOME_H_
