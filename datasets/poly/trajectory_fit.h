// Fitting Bernstein curves to sampled trajectories (thesis 3.2-3.3): ordinary least squares and
// Bayesian regression with a Gaussian prior over the control points and a per-step observation
// covariance.
//
// Samples are (t_i, z_i) with times in seconds; the curve spans [t0, t1] and tau_i = (t_i - t0) /
// (t1 - t0). Control-point vectors are ordered as in the thesis, omega = [w_0; w_1; ...; w_N] with
// each w_n = (x, y), i.e. x and y interleaved.
#ifndef TRAJBENCH_DATASETS_POLY_TRAJECTORY_FIT_H_
#define TRAJBENCH_DATASETS_POLY_TRAJECTORY_FIT_H_

#include <Eigen/Core>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/poly/bernstein_curve.h"

namespace trajbench::poly {

using Positions = Eigen::Matrix<double, Eigen::Dynamic, 2>;

// tau_i = (t_i - t0) / (t1 - t0).
Eigen::VectorXd NormalizedTimes(const Eigen::Ref<const Eigen::VectorXd>& times, double t0,
                                double t1);

// Least-squares Bernstein fit of the given degree over [t0, t1]. With fix_first_point, w_0 is set
// to the first sample's position and only w_1..w_N are fitted. Errors: degree out of range, length
// mismatch, t1 <= t0, non-finite input, fewer samples than free control points.
absl::StatusOr<BernsteinCurve> FitLeastSquares(const Eigen::Ref<const Eigen::VectorXd>& times,
                                               const Positions& positions, int degree, double t0,
                                               double t1, bool fix_first_point = false);

struct BayesianFitOptions {
  int degree = 5;
  // Prior covariance Sigma_w of the fitted control points, zero mean. With fix_first_point it is
  // (2N x 2N) over [w_1; ...; w_N] in a frame translated so that the first sample is the origin
  // (the thesis' convention); otherwise (2(N+1) x 2(N+1)) over [w_0; ...; w_N] in the input frame.
  Eigen::MatrixXd prior_covariance;
  bool fix_first_point = true;
};

struct BayesianFit {
  BernsteinCurve curve;
  // Posterior covariance of the fitted control points (same layout as the prior).
  Eigen::MatrixXd posterior_covariance;
};

// Posterior mean and covariance (thesis eq. "posterior_mean"):
//   Sigma_post = (Sigma_w^-1 + Phi Sigma_o^-1 Phi^T)^-1,  w_post = Sigma_post Phi Sigma_o^-1 z.
// observation_covariances holds one 2 x 2 covariance per sample. Errors as for FitLeastSquares,
// plus a prior of the wrong size or not positive definite, or an observation covariance that is
// not positive definite (the message names the sample).
absl::StatusOr<BayesianFit> FitBayesian(const Eigen::Ref<const Eigen::VectorXd>& times,
                                        const Positions& positions,
                                        const std::vector<Eigen::Matrix2d>& observation_covariances,
                                        double t0, double t1, const BayesianFitOptions& options);

}  // namespace trajbench::poly

#endif  // TRAJBENCH_DATASETS_POLY_TRAJECTORY_FIT_H_
