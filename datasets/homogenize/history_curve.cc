#include "datasets/homogenize/history_curve.h"

#include <cmath>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/poly/control_point_tracker.h"
#include "datasets/poly/tracking_noise.h"

namespace trajbench::homogenize {
namespace {

const poly::ControlPointTrackerOptions& TrackerOptions() {
  static const poly::ControlPointTrackerOptions* const options =
      new poly::ControlPointTrackerOptions();
  return *options;
}

}  // namespace

std::vector<double> HistoryTimes(const scene::RawScene& raw, const StepWindow& window) {
  const int current = window.current_step;
  const std::vector<double>& stamps = raw.timestamps_seconds;
  std::vector<double> times(window.num_history_steps);
  for (int step = 0; step <= current; ++step) times[step] = stamps[step] - stamps[current];
  if (current == 0) return times;
  constexpr double kGridUnit = 0x1p-30;
  const double dt = std::round((stamps[current] - stamps[0]) / current / kGridUnit) * kGridUnit;
  std::vector<double> grid(window.num_history_steps);
  for (int step = 0; step <= current; ++step) {
    grid[step] = (step - current) * dt;
    if (std::abs(grid[step] - times[step]) >= kRegularGridTolerance) return times;
  }
  return grid;
}

absl::StatusOr<scene::BernsteinPiece> FitHistoryCurve(const scene::RawScene& raw, int track,
                                                      const std::vector<double>& times) {
  const scene::RawTrack& raw_track = raw.tracks[track];
  const bool is_ego = track == raw.ego_track_index;
  const scene::RawTrack* ego =
      raw.ego_track_index >= 0 ? &raw.tracks[raw.ego_track_index] : nullptr;
  const poly::TrackingNoiseModel noise =
      poly::TrackingNoiseModel::ForAgent(raw.dataset, raw_track.type, is_ego);
  const int current = static_cast<int>(times.size()) - 1;
  std::vector<poly::TrackerObservation> observations(times.size());
  const scene::RawState* ego_state = nullptr;
  for (int step = 0; step <= current; ++step) {
    if (ego != nullptr && ego->states[step].valid) ego_state = &ego->states[step];
    const scene::RawState& state = raw_track.states[step];
    poly::TrackerObservation& observation = observations[step];
    observation.time = times[step];
    observation.valid = state.valid;
    if (!state.valid) continue;
    observation.position = Eigen::Vector2d(state.x, state.y);
    observation.velocity = Eigen::Vector2d(state.vx, state.vy);
    const scene::RawState& reference = ego_state != nullptr ? *ego_state : state;
    observation.covariance = noise.Covariance(observation.position, state.heading,
                                              Eigen::Vector2d(reference.x, reference.y),
                                              reference.heading, step == current);
  }
  absl::StatusOr<poly::TrackedHistory> tracked = poly::TrackHistory(observations, TrackerOptions());
  if (!tracked.ok()) {
    return absl::Status(
        tracked.status().code(),
        absl::StrCat("scenario '", raw.scenario_id, "' track ", track, " ('", raw_track.native_id,
                     "') history curve: ", std::string(tracked.status().message())));
  }
  return scene::BernsteinPiece{tracked->curve.control_points(), tracked->curve.s0(),
                               tracked->curve.s1()};
}

}  // namespace trajbench::homogenize
