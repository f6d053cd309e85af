// The homogenization protocol (thesis 4.3 and 5.4.1): RawScene -> Scene for one task, the same way
// for A2 and WO so that a model trained on one dataset can be tested on the other.
//
// Homogenize, in order:
// 1. ValidateRawScene; its failure is returned as the error. Options out of range
//    (num_history_steps or horizon_steps < 1) are an InvalidArgumentError too; the only other
//    error would be a tracker failure on validated input (not expected; the message names the
//    track). A protocol drop is never an error.
// 2. Time split (step_window.h): history native steps 0 .. 49, current step 49 (in general
//    0 .. num_history_steps - 1), future the next horizon steps (A2 60, WO 41 by default); dt is
//    the mean step of the window. Drops: "too_few_steps", "not_10hz".
// 3. Targets (target_selection.h); drops "no_valid_<task>_target".
// 4. Agents (agent_conversion.h): every track with a valid history step, the ego included
//    (HomogenizeOutcome::ego_agent); box sizes (box_size.h); history curves (history_curve.h)
//    when fit_history_curves.
// 5. Protocol map (protocol_map.h) with pieces when fit_map_pieces; evaluation map
//    (evaluation_map.h).
// SceneInput::target_agents and SceneTruth::evaluated_agents both hold the targets (agent
// indices, in the order of step 3). Every drop and mapping decision is counted in the outcome.
// Each call is independent: Homogenize may run on many threads at once (sum the outcomes with
// HomogenizeReport, included here for that purpose).
#ifndef TRAJBENCH_DATASETS_HOMOGENIZE_HOMOGENIZER_H_
#define TRAJBENCH_DATASETS_HOMOGENIZE_HOMOGENIZER_H_

#include <optional>

#include "absl/status/statusor.h"
#include "datasets/homogenize/homogenize_outcome.h"
#include "datasets/homogenize/homogenize_report.h"
#include "datasets/homogenize/task.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::homogenize {

struct HomogenizeOptions {
  Task task = Task::kMarginal;
  int num_history_steps = 50;              // both datasets (current step = index 49)
  std::optional<int> horizon_steps;        // default: A2 60, WO 41; must be <= what the scene has
  bool fit_history_curves = true;          // control-point tracker, degree 5
  bool fit_map_pieces = true;              // TLS, degree 3
  bool crosswalks_both_directions = true;  // the public code's choice
};

absl::StatusOr<HomogenizeOutcome> Homogenize(const scene::RawScene& raw,
                                             const HomogenizeOptions& options);

}  // namespace trajbench::homogenize

#endif  // TRAJBENCH_DATASETS_HOMOGENIZE_HOMOGENIZER_H_
