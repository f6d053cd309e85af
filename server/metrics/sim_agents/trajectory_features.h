// The per-step Sim Agents features of the evaluated objects (reference/waymo.md section 4),
// computed over the history followed by the future and sliced to the future steps.
//
// ComputeLogFeatures scores the log itself (one "rollout", logged validity: invalid partners are
// ignored, invalid objects get the reference's sentinel values). ComputeSimulatedFeatures scores
// rollouts (every simulated object valid at every future step; the history keeps the logged
// validity). Interaction features consider every simulated object; rows exist for the evaluated
// objects only, in log order.
//
// Arrays of R x E x T values (R rollouts, E evaluated objects, T future steps) are indexed
// (r * E + e) * T + t; masks of E x T values e * T + t come from the log validity and say which
// cells the likelihoods score. All values float32 as in the reference.
#ifndef TRAJBENCH_SERVER_METRICS_SIM_AGENTS_TRAJECTORY_FEATURES_H_
#define TRAJBENCH_SERVER_METRICS_SIM_AGENTS_TRAJECTORY_FEATURES_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "server/metrics/sim_agents/feature_options.h"
#include "server/metrics/sim_agents/sim_agents_log.h"

namespace trajbench::metrics {

struct TrajectoryFeatures {
  int num_rollouts = 0;
  int num_evaluated = 0;
  int num_steps = 0;
  std::vector<int> evaluated;  // log object indices, in log order

  // R x E x T
  std::vector<float> linear_speed;
  std::vector<float> linear_acceleration;
  std::vector<float> angular_speed;
  std::vector<float> angular_acceleration;
  std::vector<float> distance_to_nearest_object;
  std::vector<float> time_to_collision;
  std::vector<float> distance_to_road_edge;
  std::vector<uint8_t> collision;                // distance_to_nearest_object < 0
  std::vector<uint8_t> offroad;                  // distance_to_road_edge > 0
  std::vector<uint8_t> traffic_light_violation;  // all 0 when the log has no signal states

  // E x T, from the log
  std::vector<uint8_t> log_valid;           // the object is valid in the log at that future step
  std::vector<uint8_t> speed_valid;         // central AND of the log validity (loses 2 cells)
  std::vector<uint8_t> acceleration_valid;  // loses 4 cells

  size_t Index(int rollout, int evaluated_object, int step) const {
    return (static_cast<size_t>(rollout) * static_cast<size_t>(num_evaluated) +
            static_cast<size_t>(evaluated_object)) *
               static_cast<size_t>(num_steps) +
           static_cast<size_t>(step);
  }
};

// InvalidArgument when the log's arrays do not have num_steps() entries, the log has no road edge
// with >= 2 points, or (simulated) the rollouts do not match the log's objects and future steps.
absl::StatusOr<TrajectoryFeatures> ComputeLogFeatures(const SimAgentsLog& log,
                                                      const FeatureOptions& options = {});
absl::StatusOr<TrajectoryFeatures> ComputeSimulatedFeatures(const SimAgentsLog& log,
                                                            const SimAgentsRollouts& rollouts,
                                                            const FeatureOptions& options = {});

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_SIM_AGENTS_TRAJECTORY_FEATURES_H_
