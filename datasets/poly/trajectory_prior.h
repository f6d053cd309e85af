// A weakly informative prior over trajectory control points for the Bayesian fit when no
// empirical-Bayes estimate is available: motion from the start point with an unknown velocity
// (sigma_v), an unknown constant acceleration (sigma_a) and independent higher-order freedom
// (sigma_w per control-point coordinate). The thesis estimates the real prior from data (chapter
// 3).
#ifndef TRAJBENCH_DATASETS_POLY_TRAJECTORY_PRIOR_H_
#define TRAJBENCH_DATASETS_POLY_TRAJECTORY_PRIOR_H_

#include <Eigen/Core>

namespace trajbench::poly {

struct KinematicPriorOptions {
  double sigma_velocity = 10.0;      // [m/s]
  double sigma_acceleration = 3.0;   // [m/s^2]
  double sigma_control_point = 1.0;  // [m]
};

// The (2N x 2N) covariance over [w_1; ...; w_N] (x, y interleaved) of a degree-N curve spanning
// `duration` seconds whose first control point is fixed at the origin. Using the Bernstein
// coefficients of t = T tau (T n / N) and t^2 / 2 (T^2 C(n, 2) / (2 C(N, 2))):
// Sigma = sigma_v^2 g_v g_v^T + sigma_a^2 g_a g_a^T + sigma_w^2 I, per axis, (x) I_2.
Eigen::MatrixXd KinematicTrajectoryPrior(int degree, double duration,
                                         const KinematicPriorOptions& options = {});

}  // namespace trajbench::poly

#endif  // TRAJBENCH_DATASETS_POLY_TRAJECTORY_PRIOR_H_
