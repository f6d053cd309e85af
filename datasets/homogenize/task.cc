#include "datasets/homogenize/task.h"

#include "absl/strings/str_cat.h"

namespace trajbench::homogenize {

std::string TaskName(Task task) {
  switch (task) {
    case Task::kMarginal:
      return "marginal";
    case Task::kJoint:
      return "joint";
    case Task::kSimAgents:
      return "sim-agents";
  }
  return "invalid";
}

absl::StatusOr<Task> ParseTask(const std::string& name) {
  for (Task task : {Task::kMarginal, Task::kJoint, Task::kSimAgents}) {
    if (name == TaskName(task)) return task;
  }
  return absl::InvalidArgumentError(
      absl::StrCat("task '", name, "' is not one of marginal, joint, sim-agents"));
}

}  // namespace trajbench::homogenize
