// Prediction-task complexity (thesis 4.6.3) and constant-velocity Kalman difficulty.
//
// Normalised deviation: for a target agent at the current step t0 with heading gamma and velocity
// v, d = R(-gamma) (p(t0 + H) - p(t0)) / (|v| H), H the horizon (4.1 s). d = (1, 0) is constant
// velocity; d.x is the longitudinal and d.y the lateral part. Agents slower than min_speed at t0
// are skipped (d is undefined at rest) and counted.
//
// Kalman difficulty, as the peer framework UniTraj defines its easy / medium / hard split: a
// constant-velocity Kalman filter (white acceleration of intensity q per axis, position variance
// r) runs over the valid history steps 0..t0, starting at the first one with zero velocity and
// variance initial_velocity_variance; its forecast kalman_horizon = 6 s after t0 is compared with
// the observed position there. That final displacement error [m] buckets the agent: easy below
// 30 m, medium below 60 m, hard otherwise (UniTraj's thresholds, applied by it to the 6-s error of
// its own Kalman forecast; it gives no reason for them). An agent not observed 6 s after t0 is
// unrated (UniTraj marks it -1), and its kalman_error is -1.
#ifndef TRAJBENCH_DATASETS_ANALYSIS_TASK_COMPLEXITY_H_
#define TRAJBENCH_DATASETS_ANALYSIS_TASK_COMPLEXITY_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::analysis {

struct ComplexityOptions {
  double horizon = 4.1;                      // s, of the normalised deviation
  double kalman_horizon = 6.0;               // s, of the Kalman difficulty
  double min_speed = 1.0;                    // m/s
  double kalman_process_noise = 1.0;         // m^2 / s^3
  double kalman_position_variance = 0.01;    // m^2
  double initial_velocity_variance = 100.0;  // m^2 / s^2
  double easy_max = 30.0;                    // m
  double medium_max = 60.0;                  // m
};

enum class Difficulty { kEasy, kMedium, kHard, kUnrated };
// "easy", "medium", "hard", "unrated".
std::string DifficultyName(Difficulty difficulty);

struct AgentComplexity {
  std::string scenario_id;
  std::string track_id;
  Eigen::Vector2d normalized_deviation = Eigen::Vector2d::Zero();
  double kalman_error = -1.0;  // m; -1 when unrated
  Difficulty difficulty = Difficulty::kEasy;
};

struct ComplexitySummary {
  std::vector<AgentComplexity> agents;
  int64_t skipped_slow = 0;
  int64_t skipped_unobserved = 0;  // not valid at t0 or t0 + H
};

// Adds the scored targets of the scene (scene::ScoredTrackIndices) to the summary.
absl::Status AddTaskComplexity(const scene::RawScene& raw, const ComplexityOptions& options,
                               ComplexitySummary& summary);

// The constant-velocity Kalman forecast at `target_time` from the valid (time, position) samples.
// Requires at least one sample.
Eigen::Vector2d ConstantVelocityKalmanForecast(const std::vector<double>& times,
                                               const std::vector<Eigen::Vector2d>& positions,
                                               double target_time,
                                               const ComplexityOptions& options);

}  // namespace trajbench::analysis

#endif  // TRAJBENCH_DATASETS_ANALYSIS_TASK_COMPLEXITY_H_
