// The polynomial form of an agent's history (thesis 4.4.1): the control-point Kalman tracker
// (poly::TrackHistory, default options, degree 5 over a 5 s window) run over the history steps
// 0 .. current_step at the times of HistoryTimes, so the curve covers [-5 s, 0 s]. Observation
// noise: poly::TrackingNoiseModel::ForAgent(dataset, type, is_ego); for other agents the
// range-dependent noise is taken from the ego pose at the same step (the last valid earlier ego
// pose when the ego is invalid there, the agent's own pose when there is none), and the current
// step uses the final-step divisor.
#ifndef TRAJBENCH_DATASETS_HOMOGENIZE_HISTORY_CURVE_H_
#define TRAJBENCH_DATASETS_HOMOGENIZE_HISTORY_CURVE_H_

#include <vector>

#include "absl/status/statusor.h"
#include "datasets/homogenize/step_window.h"
#include "datasets/scene/raw_scene.h"
#include "datasets/scene/scene.h"

namespace trajbench::homogenize {

// The time of every history step relative to the current step (the last entry is 0), for a scene
// that passed ValidateRawScene. On a regular grid (every step within kRegularGridTolerance of
// current + (k - current) dt, dt the mean history step) the times are (k - current) dt with dt
// rounded to a multiple of 2^-30 s, so that all steps are exactly equal in floating point and the
// tracker reuses one transition matrix; otherwise they are the timestamps' differences.
std::vector<double> HistoryTimes(const scene::RawScene& raw, const StepWindow& window);

inline constexpr double kRegularGridTolerance = 1e-6;  // [s]

// The tracked curve of `track` (with at least one valid history step) of a scene that passed
// ValidateRawScene, observed at `times` (HistoryTimes of the window: one per history step).
// Errors are the tracker's, with the scenario and track named.
absl::StatusOr<scene::BernsteinPiece> FitHistoryCurve(const scene::RawScene& raw, int track,
                                                      const std::vector<double>& times);

}  // namespace trajbench::homogenize

#endif  // TRAJBENCH_DATASETS_HOMOGENIZE_HISTORY_CURVE_H_
