// Prediction as polynomial (thesis 4.5.4): the tracked position at the reference time t0 plus
// predicted position, velocity and acceleration at two horizons determine the control points of a
// degree-6 future curve over [t0, t0 + horizon] by least squares on the stacked 14 x 14 system
// H omega = s, with H = [phi(tau_0); phi(tau_1); phi'(tau_1); phi''(tau_1); phi(1); phi'(1);
// phi''(1)]^T (x) I_2 (derivative rows carry the 1 / horizon chain-rule factors, so velocities are
// in m/s and accelerations in m/s^2). Because H = H_1 (x) I_2, the system is solved as one 7 x 7
// problem with two right-hand sides, which is the same least-squares solution.
#ifndef TRAJBENCH_DATASETS_POLY_PREDICTION_POLYNOMIAL_H_
#define TRAJBENCH_DATASETS_POLY_PREDICTION_POLYNOMIAL_H_

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "datasets/poly/bernstein_curve.h"

namespace trajbench::poly {

inline constexpr int kPredictionDegree = 6;

struct KinematicState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();      // [m]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();      // [m/s]
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();  // [m/s^2]
};

struct PredictionAnchors {
  double t0 = 0.0;               // reference time [s]
  double horizon = 6.0;          // curve spans [t0, t0 + horizon] [s]
  double middle_fraction = 0.5;  // tau of the first predicted state (3 s of 6 s)
  Eigen::Vector2d tracked_position = Eigen::Vector2d::Zero();
  KinematicState middle;  // predicted state at tau = middle_fraction
  KinematicState end;     // predicted state at tau = 1
};

// The degree-6 future curve. Errors: non-positive horizon, middle_fraction outside (0, 1),
// non-finite input.
absl::StatusOr<BernsteinCurve> PredictionCurve(const PredictionAnchors& anchors);

}  // namespace trajbench::poly

#endif  // TRAJBENCH_DATASETS_POLY_PREDICTION_POLYNOMIAL_H_
