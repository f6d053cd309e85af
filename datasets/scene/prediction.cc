#include "datasets/scene/prediction.h"

#include <cmath>
#include <string>
#include <unordered_set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace trajbench::scene {
namespace {

absl::Status Invalid(absl::string_view kind, absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat(kind, ": ", what));
}

std::string SlotName(std::span<const int> agents, int slot) {
  return absl::StrCat("agent slot ", slot, " (scene agent ", agents[slot], ")");
}

// The agent list against the tensor and against the expected set (any order, no repeats).
absl::Status ValidateAgents(absl::string_view kind, const std::vector<int>& agents,
                            const TrajectoryTensor& trajectories,
                            std::span<const int> expected_agents) {
  if (static_cast<int>(agents.size()) != trajectories.num_agents()) {
    return Invalid(kind,
                   absl::StrCat("agents lists ", agents.size(), " slots but the trajectories hold ",
                                trajectories.num_agents(), " agents"));
  }
  const std::unordered_set<int> expected(expected_agents.begin(), expected_agents.end());
  std::unordered_set<int> seen;
  for (int slot = 0; slot < static_cast<int>(agents.size()); ++slot) {
    if (!seen.insert(agents[slot]).second) {
      return Invalid(kind, absl::StrCat(SlotName(agents, slot), " repeats an earlier slot"));
    }
    if (!expected.contains(agents[slot])) {
      return Invalid(kind, absl::StrCat(SlotName(agents, slot), " is not an expected agent"));
    }
  }
  for (const int agent : expected_agents) {
    if (!seen.contains(agent)) {
      return Invalid(kind, absl::StrCat("scene agent ", agent, " is expected but missing"));
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateSteps(absl::string_view kind, const TrajectoryTensor& trajectories,
                           int expected_steps) {
  if (trajectories.num_steps() != expected_steps) {
    return Invalid(kind,
                   absl::StrCat(trajectories.num_steps(), " steps, expected ", expected_steps));
  }
  return absl::OkStatus();
}

absl::Status ValidateModeCount(absl::string_view kind, absl::string_view mode_word,
                               const TrajectoryTensor& trajectories, int max_modes) {
  if (trajectories.num_modes() < 1 || trajectories.num_modes() > max_modes) {
    return Invalid(kind, absl::StrCat(trajectories.num_modes(), " ", mode_word, "s, expected 1 to ",
                                      max_modes));
  }
  return absl::OkStatus();
}

absl::Status ValidateValues(absl::string_view kind, absl::string_view mode_word,
                            const std::vector<int>& agents, const TrajectoryTensor& trajectories) {
  constexpr absl::string_view kValueNames[] = {"x", "y", "heading"};
  for (int k = 0; k < trajectories.num_modes(); ++k) {
    for (int a = 0; a < trajectories.num_agents(); ++a) {
      for (int t = 0; t < trajectories.num_steps(); ++t) {
        for (int v = 0; v < trajectories.values_per_step(); ++v) {
          const double value = trajectories.at(k, a, t, v);
          if (!std::isfinite(value)) {
            return Invalid(kind, absl::StrCat(mode_word, " ", k, ", ", SlotName(agents, a),
                                              ", step ", t, ": ", kValueNames[v], " is ", value));
          }
        }
      }
    }
  }
  return absl::OkStatus();
}

// probabilities[first .. first + count) are finite, >= 0 and sum to 1; `owner` names their set.
absl::Status ValidateDistribution(absl::string_view kind, absl::string_view mode_word,
                                  absl::string_view owner, const std::vector<double>& probabilities,
                                  size_t first, int count) {
  double sum = 0.0;
  for (int k = 0; k < count; ++k) {
    const double p = probabilities[first + k];
    if (!std::isfinite(p) || p < 0.0) {
      return Invalid(kind, absl::StrCat("probability of ", mode_word, " ", k, owner, " is ", p,
                                        " (must be finite and >= 0)"));
    }
    sum += p;
  }
  if (std::abs(sum - 1.0) > kProbabilitySumTolerance) {
    return Invalid(kind, absl::StrCat("probabilities", owner, " sum to ", sum, ", expected 1"));
  }
  return absl::OkStatus();
}

}  // namespace

TrajectoryTensor::TrajectoryTensor(int num_modes, int num_agents, int num_steps,
                                   TrajectoryLayout layout, std::vector<double> values)
    : num_modes_(num_modes),
      num_agents_(num_agents),
      num_steps_(num_steps),
      layout_(layout),
      values_(std::move(values)) {}

absl::StatusOr<TrajectoryTensor> TrajectoryTensor::Create(int num_modes, int num_agents,
                                                          int num_steps, TrajectoryLayout layout) {
  if (num_modes < 0 || num_agents < 0 || num_steps < 0) {
    return absl::InvalidArgumentError(absl::StrCat("TrajectoryTensor: negative shape ", num_modes,
                                                   " x ", num_agents, " x ", num_steps));
  }
  if (layout != TrajectoryLayout::kXy && layout != TrajectoryLayout::kXyHeading) {
    return absl::InvalidArgumentError(
        absl::StrCat("TrajectoryTensor: layout ", static_cast<int>(layout), " is not 2 or 3"));
  }
  // Checked factor by factor so that the product cannot overflow.
  int64_t total = static_cast<int>(layout);
  for (const int factor : {num_modes, num_agents, num_steps}) {
    total *= factor;
    if (total > kMaxValues) {
      return absl::InvalidArgumentError(
          absl::StrCat("TrajectoryTensor: shape ", num_modes, " x ", num_agents, " x ", num_steps,
                       " x ", static_cast<int>(layout), " exceeds ", kMaxValues, " values"));
    }
  }
  return TrajectoryTensor(num_modes, num_agents, num_steps, layout,
                          std::vector<double>(static_cast<size_t>(total), 0.0));
}

absl::StatusOr<TrajectoryTensor> TrajectoryTensor::FromValues(int num_modes, int num_agents,
                                                              int num_steps,
                                                              TrajectoryLayout layout,
                                                              std::vector<double> values) {
  absl::StatusOr<TrajectoryTensor> tensor = Create(num_modes, num_agents, num_steps, layout);
  if (!tensor.ok()) return tensor.status();
  if (values.size() != tensor->values_.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat("TrajectoryTensor: ", values.size(), " values for shape ", num_modes, " x ",
                     num_agents, " x ", num_steps, " x ", static_cast<int>(layout), " (",
                     tensor->values_.size(), " expected)"));
  }
  tensor->values_ = std::move(values);
  return tensor;
}

absl::Status ValidateMarginalPrediction(const MarginalPrediction& prediction,
                                        std::span<const int> expected_agents, int expected_steps,
                                        int max_modes) {
  constexpr absl::string_view kKind = "marginal prediction";
  const TrajectoryTensor& trajectories = prediction.trajectories;
  if (absl::Status s = ValidateAgents(kKind, prediction.agents, trajectories, expected_agents);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = ValidateSteps(kKind, trajectories, expected_steps); !s.ok()) return s;
  if (absl::Status s = ValidateModeCount(kKind, "mode", trajectories, max_modes); !s.ok()) {
    return s;
  }
  if (absl::Status s = ValidateValues(kKind, "mode", prediction.agents, trajectories); !s.ok()) {
    return s;
  }
  const int num_modes = trajectories.num_modes();
  const size_t expected_count = static_cast<size_t>(trajectories.num_agents()) * num_modes;
  if (prediction.probabilities.size() != expected_count) {
    return Invalid(kKind, absl::StrCat("probabilities has ", prediction.probabilities.size(),
                                       " values, expected agents x modes = ", expected_count));
  }
  for (int a = 0; a < trajectories.num_agents(); ++a) {
    if (absl::Status s = ValidateDistribution(
            kKind, "mode", absl::StrCat(" of ", SlotName(prediction.agents, a)),
            prediction.probabilities, static_cast<size_t>(a) * num_modes, num_modes);
        !s.ok()) {
      return s;
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateJointPrediction(const JointPrediction& prediction,
                                     std::span<const int> expected_agents, int expected_steps,
                                     int max_modes) {
  constexpr absl::string_view kKind = "joint prediction";
  const TrajectoryTensor& trajectories = prediction.trajectories;
  if (absl::Status s = ValidateAgents(kKind, prediction.agents, trajectories, expected_agents);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = ValidateSteps(kKind, trajectories, expected_steps); !s.ok()) return s;
  if (absl::Status s = ValidateModeCount(kKind, "scene mode", trajectories, max_modes); !s.ok()) {
    return s;
  }
  if (absl::Status s = ValidateValues(kKind, "scene mode", prediction.agents, trajectories);
      !s.ok()) {
    return s;
  }
  if (static_cast<int>(prediction.probabilities.size()) != trajectories.num_modes()) {
    return Invalid(
        kKind, absl::StrCat("probabilities has ", prediction.probabilities.size(),
                            " values, expected one per scene mode = ", trajectories.num_modes()));
  }
  return ValidateDistribution(kKind, "scene mode", "", prediction.probabilities, 0,
                              trajectories.num_modes());
}

absl::Status ValidateSimAgentsRollouts(const SimAgentsRollouts& rollouts,
                                       std::span<const int> expected_agents, int expected_steps,
                                       int expected_rollouts) {
  constexpr absl::string_view kKind = "sim-agents rollouts";
  const TrajectoryTensor& trajectories = rollouts.trajectories;
  if (absl::Status s = ValidateAgents(kKind, rollouts.agents, trajectories, expected_agents);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = ValidateSteps(kKind, trajectories, expected_steps); !s.ok()) return s;
  if (trajectories.num_modes() != expected_rollouts) {
    return Invalid(
        kKind, absl::StrCat(trajectories.num_modes(), " rollouts, expected ", expected_rollouts));
  }
  if (trajectories.layout() != TrajectoryLayout::kXyHeading) {
    return Invalid(kKind, absl::StrCat(trajectories.values_per_step(),
                                       " values per step, expected 3 (x, y, heading)"));
  }
  return ValidateValues(kKind, "rollout", rollouts.agents, trajectories);
}

}  // namespace trajbench::scene
