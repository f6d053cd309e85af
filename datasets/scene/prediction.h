// What a predictor returns for one scene, and the checks the server applies before scoring.
//
// Every kind holds a TrajectoryTensor of shape modes x agents x steps x values, where values per
// step are (x, y) or (x, y, heading) (TrajectoryLayout), in the scene's map frame, and steps are
// the future steps of the task (step j at t = (j + 1) dt, as SceneTruth). `agents[a]` is the
// SceneInput agent index of agent slot a; slots may be in any order.
// - MarginalPrediction: per agent its own K modes with K probabilities (modes of different agents
//   are unrelated).
// - JointPrediction: K scene modes, each covering all agents, one probability per scene mode.
// - SimAgentsRollouts: R rollouts of (x, y, heading) for all agents, no probabilities.
#ifndef TRAJBENCH_DATASETS_SCENE_PREDICTION_H_
#define TRAJBENCH_DATASETS_SCENE_PREDICTION_H_

#include <Eigen/Core>
#include <cassert>
#include <cstdint>
#include <span>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace trajbench::scene {

// The value of each enumerator is the number of values per step.
enum class TrajectoryLayout { kXy = 2, kXyHeading = 3 };

// A dense [mode][agent][step][value] array of doubles, row-major (value fastest).
class TrajectoryTensor {
 public:
  // Rows = steps, columns = values of one (mode, agent) trajectory.
  using Trajectory = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  static constexpr int64_t kMaxValues = int64_t{1} << 27;  // 1 GiB of doubles

  // An empty tensor (0 modes, 0 agents, 0 steps, layout kXy).
  TrajectoryTensor() = default;

  // A zero-filled tensor. Fails on a negative count or more than kMaxValues values.
  static absl::StatusOr<TrajectoryTensor> Create(int num_modes, int num_agents, int num_steps,
                                                 TrajectoryLayout layout);
  // As Create, taking the values (in the order above); fails unless values.size() matches.
  static absl::StatusOr<TrajectoryTensor> FromValues(int num_modes, int num_agents, int num_steps,
                                                     TrajectoryLayout layout,
                                                     std::vector<double> values);

  int num_modes() const { return num_modes_; }
  int num_agents() const { return num_agents_; }
  int num_steps() const { return num_steps_; }
  TrajectoryLayout layout() const { return layout_; }
  int values_per_step() const { return static_cast<int>(layout_); }
  const std::vector<double>& values() const { return values_; }

  // Indices must be in range (checked by assert only).
  double& at(int mode, int agent, int step, int value) {
    return values_[Offset(mode, agent, step, value)];
  }
  double at(int mode, int agent, int step, int value) const {
    return values_[Offset(mode, agent, step, value)];
  }
  double x(int mode, int agent, int step) const { return at(mode, agent, step, 0); }
  double y(int mode, int agent, int step) const { return at(mode, agent, step, 1); }
  // Requires layout kXyHeading.
  double heading(int mode, int agent, int step) const { return at(mode, agent, step, 2); }

  // A steps x values view of one trajectory.
  Eigen::Map<Trajectory> TrajectoryOf(int mode, int agent) {
    return Eigen::Map<Trajectory>(values_.data() + TrajectoryOffset(mode, agent), num_steps_,
                                  values_per_step());
  }
  Eigen::Map<const Trajectory> TrajectoryOf(int mode, int agent) const {
    return Eigen::Map<const Trajectory>(values_.data() + TrajectoryOffset(mode, agent), num_steps_,
                                        values_per_step());
  }

 private:
  TrajectoryTensor(int num_modes, int num_agents, int num_steps, TrajectoryLayout layout,
                   std::vector<double> values);

  size_t TrajectoryOffset(int mode, int agent) const {
    assert(mode >= 0 && mode < num_modes_ && agent >= 0 && agent < num_agents_);
    return (static_cast<size_t>(mode) * num_agents_ + agent) * num_steps_ * values_per_step();
  }
  size_t Offset(int mode, int agent, int step, int value) const {
    assert(step >= 0 && step < num_steps_ && value >= 0 && value < values_per_step());
    return TrajectoryOffset(mode, agent) + static_cast<size_t>(step) * values_per_step() + value;
  }

  int num_modes_ = 0;
  int num_agents_ = 0;
  int num_steps_ = 0;
  TrajectoryLayout layout_ = TrajectoryLayout::kXy;
  std::vector<double> values_;
};

struct MarginalPrediction {
  std::vector<int> agents;            // one per agent slot
  TrajectoryTensor trajectories;      // K x agents x steps x values
  std::vector<double> probabilities;  // agents x K, row-major: slot a, mode k at a * K + k

  double probability(int agent_slot, int mode) const {
    return probabilities[static_cast<size_t>(agent_slot) * trajectories.num_modes() + mode];
  }
};

struct JointPrediction {
  std::vector<int> agents;
  TrajectoryTensor trajectories;      // K x agents x steps x values
  std::vector<double> probabilities;  // K, one per scene mode
};

struct SimAgentsRollouts {
  std::vector<int> agents;
  TrajectoryTensor trajectories;  // R x agents x steps x 3 (layout kXyHeading)
};

// Tolerance on |sum of probabilities - 1|.
inline constexpr double kProbabilitySumTolerance = 1e-6;

// Each check returns the first problem found, naming the agent (slot and scene index), mode and
// step: the agent set differs from expected_agents (a missing, extra or repeated agent, or
// `agents` not matching the tensor's agent count), the step count differs from expected_steps,
// the mode count is not in [1, max_modes], a value is not finite, a probability is negative or not
// finite, or the probabilities (per agent for marginal, per scene for joint) do not sum to 1 within
// kProbabilitySumTolerance. Either layout is accepted for marginal and joint predictions.
absl::Status ValidateMarginalPrediction(const MarginalPrediction& prediction,
                                        std::span<const int> expected_agents, int expected_steps,
                                        int max_modes);
absl::Status ValidateJointPrediction(const JointPrediction& prediction,
                                     std::span<const int> expected_agents, int expected_steps,
                                     int max_modes);
// Rollouts must have exactly expected_rollouts rollouts and layout kXyHeading.
absl::Status ValidateSimAgentsRollouts(const SimAgentsRollouts& rollouts,
                                       std::span<const int> expected_agents, int expected_steps,
                                       int expected_rollouts);

}  // namespace trajbench::scene

#endif  // TRAJBENCH_DATASETS_SCENE_PREDICTION_H_
