// Rauch-Tung-Striebel smoother for a 2-D double integrator (thesis 3.5.2), used to detect
// physically implausible trajectories.
//
// State x_t = (px, py, vx, vy, ax, ay). With dt_t = timestamps[t + 1] - timestamps[t] (irregular
// spacing allowed):
//   F_t = [[1, dt, dt^2 / 2], [0, 1, dt], [0, 0, 1]] (x) I2,
//   Q_t = q [[dt^5 / 20, dt^4 / 8, dt^3 / 6], [dt^4 / 8, dt^3 / 3, dt^2 / 2],
//            [dt^3 / 6, dt^2 / 2, dt]] (x) I2        (white jerk of intensity q, after Reece),
//   z_t = H x_t + noise, R = diag(observation variances), H observing position and velocity
//   (or position only when no velocities are given).
// The filter starts at the first valid step from that observation: position (and velocity) as
// observed, the rest zero; P_1 diagonal with the observed components' variances from R and 10 for
// every unobserved component (acceleration, and velocity when it is not observed). That first
// observation is not applied a second time. Invalid steps are predicted through without an
// update. The backward pass runs over every step from the first valid one to the last step.
#ifndef TRAJBENCH_DATASETS_POLY_RTS_SMOOTHER_H_
#define TRAJBENCH_DATASETS_POLY_RTS_SMOOTHER_H_

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/scene/dataset_id.h"

namespace trajbench::poly {

using RtsState = Eigen::Matrix<double, 6, 1>;       // (px, py, vx, vy, ax, ay), SI units
using RtsCovariance = Eigen::Matrix<double, 6, 6>;  // same order as RtsState

// q of the thesis: only its ratio to R matters for outlier detection, so it is fixed to 1.
inline constexpr double kRtsProcessNoiseIntensity = 1.0;  // m^2 / s^5

// Variance of the unobserved initial components (acceleration; velocity if not observed).
inline constexpr double kRtsUnobservedInitialVariance = 10.0;

// One agent's track, viewed (not owned). Steps are indexed like the timestamps.
struct RtsObservations {
  std::span<const double> timestamps;           // s, finite, strictly increasing
  std::span<const Eigen::Vector2d> positions;   // m, one per timestamp
  std::span<const Eigen::Vector2d> velocities;  // m/s, one per timestamp; empty: position only
  std::span<const bool> valid;                  // empty: every step is valid
};

struct RtsSmoothedTrack {
  std::size_t first_step = 0;  // the first valid step, where the filter starts
  // One entry per timestamp. Steps before first_step are not estimated and hold quiet NaN.
  std::vector<RtsState> states;
  std::vector<RtsCovariance> covariances;
};

// The thesis' R table (A2 and WO), as the diagonal (px, py, vx, vy) of the covariance, i.e.
// variances in m^2 and m^2/s^2 (not standard deviations): ego diag(0.005, 0.005, 0.1, 0.1),
// non-ego diag(0.01, 0.01, 1, 1). Position-only smoothing uses the first two entries.
Eigen::Vector4d RtsObservationNoise(scene::DatasetId dataset, bool is_ego);

// OK when every timestamp is finite and later than the one before; else InvalidArgument naming
// the step.
absl::Status ValidateTimestamps(std::span<const double> timestamps);

// The input contract of RtsSmooth apart from its need for a valid step: equal lengths (velocities
// and valid may be empty), finite and strictly increasing timestamps, finite position (and
// velocity) at every valid step. Values at invalid steps are ignored. InvalidArgument otherwise,
// naming the step.
absl::Status ValidateRtsObservations(const RtsObservations& observations);

// Smoothed states and covariances. InvalidArgument when ValidateRtsObservations fails, when no
// step is valid, when an observation variance is not finite and positive or q is not finite and
// non-negative; OutOfRange when a time gap is so large that the covariance overflows; Internal if
// rounding ever made a predicted covariance indefinite.
absl::StatusOr<RtsSmoothedTrack> RtsSmooth(
    const RtsObservations& observations, const Eigen::Vector4d& observation_variances,
    double process_noise_intensity = kRtsProcessNoiseIntensity);

}  // namespace trajbench::poly

#endif  // TRAJBENCH_DATASETS_POLY_RTS_SMOOTHER_H_
