#include "server/metrics/realism/displacement_error.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "server/metrics/realism/rollouts_validation.h"

namespace trajbench::metrics {
namespace {

// ADE of one object in one rollout.
float ObjectAde(const SimAgentsLog& log, const SimAgentsRollouts& rollouts, int rollout,
                int object_index) {
  const SimAgentsObject& object = log.objects[static_cast<size_t>(object_index)];
  long valid_steps = 0;
  for (const uint8_t valid : object.valid) valid_steps += valid != 0 ? 1 : 0;
  double error_sum = 0.0;
  for (int t = 0; t < log.num_future_steps; ++t) {
    const size_t log_step = static_cast<size_t>(log.current_step + 1 + t);
    if (object.valid[log_step] == 0) continue;
    const size_t index = rollouts.Index(rollout, object_index, t);
    const float dx = rollouts.x[index] - object.x[log_step];
    const float dy = rollouts.y[index] - object.y[log_step];
    const float dz = rollouts.z[index] - object.z[log_step];
    error_sum += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return static_cast<float>(error_sum / static_cast<double>(valid_steps));
}

}  // namespace

absl::StatusOr<DisplacementErrors> ComputeDisplacementErrors(const SimAgentsLog& log,
                                                             const SimAgentsRollouts& rollouts) {
  if (absl::Status status = ValidateRolloutsMatchLog(log, rollouts); !status.ok()) return status;
  std::vector<int> evaluated;
  for (int o = 0; o < log.num_objects(); ++o) {
    if (log.objects[static_cast<size_t>(o)].evaluated) evaluated.push_back(o);
  }
  if (evaluated.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("scenario ", log.scenario_id, ": no evaluated object in the Sim Agents log"));
  }
  double total = 0.0;
  float min_average = std::numeric_limits<float>::infinity();
  for (int r = 0; r < rollouts.num_rollouts; ++r) {
    double rollout_sum = 0.0;
    for (const int o : evaluated) rollout_sum += ObjectAde(log, rollouts, r, o);
    total += rollout_sum;
    min_average = std::min(min_average,
                           static_cast<float>(rollout_sum / static_cast<double>(evaluated.size())));
  }
  DisplacementErrors errors;
  errors.average = static_cast<float>(
      total / (static_cast<double>(rollouts.num_rollouts) * static_cast<double>(evaluated.size())));
  errors.min_average = min_average;
  return errors;
}

}  // namespace trajbench::metrics
