// The prediction tasks the homogenization protocol prepares scenes for (thesis 4.3, 5.4.1):
// - kMarginal: one target agent per scene (A2 the focal track; WO the first fully observed non-ego
//   agent of tracks_to_predict).
// - kJoint: all annotated targets of the dataset that are valid at the current step.
// - kSimAgents: the same targets as kJoint; every agent of the scene is simulated.
#ifndef TRAJBENCH_DATASETS_HOMOGENIZE_TASK_H_
#define TRAJBENCH_DATASETS_HOMOGENIZE_TASK_H_

#include <string>

#include "absl/status/statusor.h"

namespace trajbench::homogenize {

enum class Task { kMarginal, kJoint, kSimAgents };

// "marginal", "joint" or "sim-agents".
std::string TaskName(Task task);

// Inverse of TaskName; InvalidArgumentError naming the string for anything else.
absl::StatusOr<Task> ParseTask(const std::string& name);

}  // namespace trajbench::homogenize

#endif  // TRAJBENCH_DATASETS_HOMOGENIZE_TASK_H_
