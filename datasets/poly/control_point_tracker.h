// The control-point Kalman tracker of thesis 4.4.1 (after Reichardt 2022): the state is the six
// control points of a degree-5 Bernstein curve covering the last `window` seconds (5 s). State and
// covariance are stored blocked, [x_0..x_5, y_0..y_5] (the thesis' interleaved ordering
// [w_0; ...; w_5] permuted), so that every "(x) I_2" of the thesis acts on two 6 x 6 blocks.
//
// - Transition over dt: tau grids tau_t,n = n (1 - dt / window) / 5 and tau_t+1,n = tau_t,n +
//   dt / window; with A_t, A_t+1 the matrices whose rows are phi^T at those grids,
//   F = (A_t^T A_t + Sigma_P^-1)^-1 A_t^T A_t+1 (x) I_2 re-expresses the overlapping part of the
//   old curve in the new window (Sigma_P = 2e5 I). As in the thesis' public code, F is applied to
//   the curve shifted so that the new window's start point is the origin (the zero-mean prior then
//   concerns the curve's shape, not its position in the world), and the process noise
//   Q = diag(q) (x) I_2, q = (0, 0, 0, 0.3, 0.2, 0.1), enters before the re-expression:
//   P <- F (P + Q) F^T. Sigma_P shrinks the re-expressed curve slightly (about 0.1 % of its extent
//   per window), so fast agents' interiors lag by a few centimetres even on exact data.
// - Observation of position and velocity at the window end: H = [phi^T(1); phi'^T(1) / window]
//   (x) I_2 (the 1 / window factor turns d/dtau into d/dt, so velocities are in m/s). Observations
//   without a velocity use the position rows only.
// - Initialisation at the first valid observation: the straight constant-velocity line through it
//   over the preceding window, covariance P_1 (the per-type prior), then the ordinary update with
//   that observation.
// Every timestep is predicted with its own dt (irregular sampling); invalid steps are predicted
// through without an update. A gap of at least one window leaves no overlap to carry over, so the
// tracker re-initialises at the next valid observation.
#ifndef TRAJBENCH_DATASETS_POLY_CONTROL_POINT_TRACKER_H_
#define TRAJBENCH_DATASETS_POLY_CONTROL_POINT_TRACKER_H_

#include <Eigen/Core>
#include <array>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/poly/bernstein_curve.h"

namespace trajbench::poly {

inline constexpr int kTrackerDegree = 5;
using TrackerState = Eigen::Matrix<double, 12, 1>;
using TrackerCovariance = Eigen::Matrix<double, 12, 12>;

struct TrackerObservation {
  double time = 0.0;  // [s]
  bool valid = false;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  bool has_velocity = true;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // [m/s]
  // Covariance of (px, py, vx, vy); only the top-left 2 x 2 block is used without a velocity.
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();
};

// A P_1 for when no empirical-Bayes prior is at hand: the covariance of the control points of the
// error of the constant-velocity initialisation if the agent in fact had a position offset
// (sigma 3 m), a velocity error (sigma 30 m/s) and a constant acceleration (sigma 10 m/s^2) over
// the window, plus 10 m^2 per coordinate. It is deliberately broad, like the empirical priors of
// whole trajectories: a narrow P_1 makes the first seconds of the window converge slowly.
TrackerCovariance DefaultTrackerInitialCovariance(double window);

struct ControlPointTrackerOptions {
  double window = 5.0;   // delta_T [s]
  double sigma_p = 2e5;  // diagonal of Sigma_P
  std::array<double, 6> process_noise = {0.0, 0.0, 0.0, 0.3, 0.2, 0.1};
  TrackerCovariance initial_covariance = DefaultTrackerInitialCovariance(5.0);
};

// Step-by-step tracker. Not thread-safe; one instance per agent (it caches the transition of the
// last dt, which is the same for almost every step of a 10 Hz dataset).
class ControlPointTracker {
 public:
  explicit ControlPointTracker(const ControlPointTrackerOptions& options);

  bool initialized() const { return initialized_; }
  double time() const { return time_; }
  const TrackerState& state() const { return state_; }
  const TrackerCovariance& covariance() const { return covariance_; }

  // Consumes the next timestep (times must increase). Invalid observations before the first valid
  // one are ignored.
  void Step(const TrackerObservation& observation);

  // The curve of the current state over [time - window, time]. Requires initialized().
  BernsteinCurve Curve() const;

 private:
  void Initialize(const TrackerObservation& observation);
  void Predict(double dt);
  void Update(const TrackerObservation& observation);
  const Eigen::Matrix<double, 6, 6>& Transition(double dt);

  ControlPointTrackerOptions options_;
  Eigen::Matrix<double, 2, 6> observe_;  // rows phi^T(1) and phi'^T(1) / window
  TrackerCovariance process_noise_;
  bool initialized_ = false;
  double time_ = 0.0;
  double last_update_time_ = 0.0;
  TrackerState state_ = TrackerState::Zero();
  TrackerCovariance covariance_ = TrackerCovariance::Zero();
  double cached_dt_ = -1.0;
  Eigen::Matrix<double, 6, 6> cached_transition_ = Eigen::Matrix<double, 6, 6>::Identity();
};

struct TrackedHistory {
  BernsteinCurve curve;  // over [t_last - window, t_last]
  TrackerCovariance covariance;
  int updates = 0;  // valid observations consumed (also those before a restart)
};

// Runs the tracker over a whole history (one entry per timestep, times increasing). Errors: no
// valid observation, times not strictly increasing, non-finite values in a valid observation, a
// non-positive window.
absl::StatusOr<TrackedHistory> TrackHistory(const std::vector<TrackerObservation>& observations,
                                            const ControlPointTrackerOptions& options);

}  // namespace trajbench::poly

#endif  // TRAJBENCH_DATASETS_POLY_CONTROL_POINT_TRACKER_H_
