#include "server/metrics/realism/rollouts_validation.h"

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"

namespace trajbench::metrics {
namespace {

absl::Status CheckLog(const SimAgentsLog& log) {
  if (log.current_step < 0 || log.num_future_steps < 1 || !std::isfinite(log.dt) ||
      log.dt <= 0.0f) {
    return absl::InvalidArgumentError(
        absl::StrCat("scenario ", log.scenario_id, ": Sim Agents log needs current_step >= 0 (got ",
                     log.current_step, "), num_future_steps >= 1 (got ", log.num_future_steps,
                     ") and a finite dt > 0 (got ", log.dt, ")"));
  }
  const size_t steps = static_cast<size_t>(log.num_steps());
  for (const SimAgentsObject& object : log.objects) {
    if (object.x.size() != steps || object.y.size() != steps || object.z.size() != steps ||
        object.heading.size() != steps || object.valid.size() != steps) {
      return absl::InvalidArgumentError(absl::StrCat("scenario ", log.scenario_id, ": log object ",
                                                     object.id, " needs ", steps,
                                                     " entries in x, y, z, heading and valid"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ValidateRolloutsMatchLog(const SimAgentsLog& log, const SimAgentsRollouts& rollouts) {
  if (absl::Status status = CheckLog(log); !status.ok()) return status;
  if (rollouts.num_rollouts < 1 || rollouts.num_objects != log.num_objects() ||
      rollouts.num_future_steps != log.num_future_steps) {
    return absl::InvalidArgumentError(
        absl::StrCat("scenario ", log.scenario_id, ": rollouts have ", rollouts.num_rollouts,
                     " rollouts of ", rollouts.num_objects, " objects x ",
                     rollouts.num_future_steps, " steps; the log needs >= 1 rollout of ",
                     log.num_objects(), " objects x ", log.num_future_steps, " steps"));
  }
  const size_t values = static_cast<size_t>(rollouts.num_rollouts) *
                        static_cast<size_t>(rollouts.num_objects) *
                        static_cast<size_t>(rollouts.num_future_steps);
  if (rollouts.x.size() != values || rollouts.y.size() != values || rollouts.z.size() != values ||
      rollouts.heading.size() != values) {
    return absl::InvalidArgumentError(absl::StrCat("scenario ", log.scenario_id,
                                                   ": rollout arrays need ", values,
                                                   " values each in x, y, z and heading"));
  }
  const std::vector<const std::vector<float>*> channels = {&rollouts.x, &rollouts.y, &rollouts.z,
                                                           &rollouts.heading};
  const char* const names[] = {"x", "y", "z", "heading"};
  for (int r = 0; r < rollouts.num_rollouts; ++r) {
    for (int o = 0; o < rollouts.num_objects; ++o) {
      for (int t = 0; t < rollouts.num_future_steps; ++t) {
        const size_t index = rollouts.Index(r, o, t);
        for (size_t c = 0; c < channels.size(); ++c) {
          if (!std::isfinite((*channels[c])[index])) {
            return absl::InvalidArgumentError(
                absl::StrCat("scenario ", log.scenario_id, ": rollout ", r, ", object ",
                             log.objects[static_cast<size_t>(o)].id, ", future step ", t, ": ",
                             names[c], " is not finite"));
          }
        }
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace trajbench::metrics
