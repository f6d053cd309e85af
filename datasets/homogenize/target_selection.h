// Which tracks of a RawScene the protocol predicts (thesis 4.3 and 5.4.1).
// - kMarginal: A2 the focal track; WO the first agent of tracks_to_predict that is not the ego
//   (sdc_track_index). Either must be valid at the current step and at every future step of the
//   window (A2 guarantees it for the focal track; the check holds A2 to the same rule). None ->
//   drop "no_valid_marginal_target".
// - kJoint / kSimAgents: every annotated target (scene::ScoredTrackIndices: A2 scored + focal
//   tracks, WO tracks_to_predict), once each, that is valid at the current step. None -> drop
//   "no_valid_joint_target" / "no_valid_sim_agents_target".
// Decisions counted: "target.skipped_ego", "target.skipped_not_fully_observed",
// "target.skipped_invalid_at_current", "target.skipped_repeated", "target.missing_focal_track".
#ifndef TRAJBENCH_DATASETS_HOMOGENIZE_TARGET_SELECTION_H_
#define TRAJBENCH_DATASETS_HOMOGENIZE_TARGET_SELECTION_H_

#include <string>
#include <vector>

#include "datasets/homogenize/homogenize_outcome.h"
#include "datasets/homogenize/step_window.h"
#include "datasets/homogenize/task.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::homogenize {

struct TargetChoice {
  std::vector<int> tracks;  // track indices, in the dataset's order; empty when dropped
  std::string drop_reason;  // set when tracks is empty
};

// For a scene that passed ValidateRawScene and a window that fits it.
TargetChoice ChooseTargets(const scene::RawScene& raw, Task task, const StepWindow& window,
                           DecisionCounts* decisions);

}  // namespace trajbench::homogenize

#endif  // TRAJBENCH_DATASETS_HOMOGENIZE_TARGET_SELECTION_H_
