#include "datasets/analysis/task_complexity.h"

#include <Eigen/Geometry>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace trajbench::analysis {

std::string DifficultyName(Difficulty difficulty) {
  switch (difficulty) {
    case Difficulty::kEasy:
      return "easy";
    case Difficulty::kMedium:
      return "medium";
    case Difficulty::kHard:
      return "hard";
    case Difficulty::kUnrated:
      return "unrated";
  }
  return "easy";
}

Eigen::Vector2d ConstantVelocityKalmanForecast(const std::vector<double>& times,
                                               const std::vector<Eigen::Vector2d>& positions,
                                               double target_time,
                                               const ComplexityOptions& options) {
  const double q = options.kalman_process_noise;
  auto transition = [](double dt) {
    Eigen::Matrix2d f;
    f << 1.0, dt, 0.0, 1.0;
    return f;
  };
  auto process = [q](double dt) {
    Eigen::Matrix2d noise;
    noise << dt * dt * dt / 3.0, dt * dt / 2.0, dt * dt / 2.0, dt;
    return Eigen::Matrix2d(q * noise);
  };
  Eigen::Vector2d forecast;
  for (int axis = 0; axis < 2; ++axis) {
    Eigen::Vector2d state(positions[0](axis), 0.0);
    Eigen::Matrix2d covariance;
    covariance << options.kalman_position_variance, 0.0, 0.0, options.initial_velocity_variance;
    for (std::size_t k = 1; k < times.size(); ++k) {
      const double dt = times[k] - times[k - 1];
      const Eigen::Matrix2d f = transition(dt);
      state = f * state;
      covariance = f * covariance * f.transpose() + process(dt);
      const double innovation_variance = covariance(0, 0) + options.kalman_position_variance;
      const Eigen::Vector2d gain = covariance.col(0) / innovation_variance;
      state += gain * (positions[k](axis) - state(0));
      covariance -= gain * covariance.row(0);
    }
    forecast(axis) = (transition(target_time - times.back()) * state)(0);
  }
  return forecast;
}

absl::Status AddTaskComplexity(const scene::RawScene& raw, const ComplexityOptions& options,
                               ComplexitySummary& summary) {
  const absl::Status valid = scene::ValidateRawScene(raw);
  if (!valid.ok()) return valid;
  const int current = raw.current_step;
  const double t0 = raw.timestamps_seconds[current];
  // The step at t0 + horizon (within a quarter of the 10-Hz period), -1 if the scene ends before.
  auto step_after = [&](double horizon) {
    int found = -1;
    for (int t = current; t < static_cast<int>(raw.timestamps_seconds.size()); ++t) {
      if (std::abs(raw.timestamps_seconds[t] - t0 - horizon) < 0.025) found = t;
    }
    return found;
  };
  const int end = step_after(options.horizon);
  const int kalman_end = step_after(options.kalman_horizon);
  for (const int index : scene::ScoredTrackIndices(raw)) {
    const scene::RawTrack& track = raw.tracks[index];
    if (end < 0 || !track.states[current].valid || !track.states[end].valid) {
      ++summary.skipped_unobserved;
      continue;
    }
    const scene::RawState& now = track.states[current];
    const Eigen::Vector2d velocity(now.vx, now.vy);
    const double speed = velocity.norm();
    if (speed < options.min_speed) {
      ++summary.skipped_slow;
      continue;
    }
    const Eigen::Vector2d start(now.x, now.y);
    const Eigen::Vector2d finish(track.states[end].x, track.states[end].y);
    const double horizon = raw.timestamps_seconds[end] - t0;
    AgentComplexity agent;
    agent.scenario_id = raw.scenario_id;
    agent.track_id = track.native_id;
    agent.normalized_deviation =
        Eigen::Rotation2Dd(-now.heading).toRotationMatrix() * (finish - start) / (speed * horizon);
    std::vector<double> times;
    std::vector<Eigen::Vector2d> positions;
    for (int t = 0; t <= current; ++t) {
      if (!track.states[t].valid) continue;
      times.push_back(raw.timestamps_seconds[t]);
      positions.emplace_back(track.states[t].x, track.states[t].y);
    }
    if (kalman_end < 0 || !track.states[kalman_end].valid) {
      agent.difficulty = Difficulty::kUnrated;
      summary.agents.push_back(std::move(agent));
      continue;
    }
    const Eigen::Vector2d kalman_target(track.states[kalman_end].x, track.states[kalman_end].y);
    agent.kalman_error = (ConstantVelocityKalmanForecast(
                              times, positions, raw.timestamps_seconds[kalman_end], options) -
                          kalman_target)
                             .norm();
    agent.difficulty = agent.kalman_error < options.easy_max     ? Difficulty::kEasy
                       : agent.kalman_error < options.medium_max ? Difficulty::kMedium
                                                                 : Difficulty::kHard;
    summary.agents.push_back(std::move(agent));
  }
  return absl::OkStatus();
}

}  // namespace trajbench::analysis
