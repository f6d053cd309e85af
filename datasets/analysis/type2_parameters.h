// The unconstrained parameter vector of the empirical Bayes model (thesis 3.4.1-3.4.2) and its
// decoding. Positivity holds by construction:
// - the prior covariance over omega = [w_1; ...; w_N] is Sigma_w = L L^T with L lower triangular
//   and diag(L) = exp(l). Internally omega is ordered by axis (x of w_1..w_N, then y of w_1..w_N);
//   PriorCovarianceInterleaved converts to the thesis' (and poly::FitBayesian's) x, y interleaved
//   order;
// - ego noise: sigma_diag = exp(a), sigma_cov = sigma_diag^2 tanh(c) (so |sigma_cov| <
//   sigma_diag^2 and the 2 x 2 covariance is positive definite);
// - polar noise: sigma_psi, b0, b1, b2, sigma_c are exp of their parameters.
// Layout of values: the n = 2N (2N + 1) / 2 entries of L's lower triangle, column by column (log
// on the diagonal), then the noise parameters (ego: a, c; polar: log sigma_psi, log b0, log b1,
// log b2, log sigma_c).
#ifndef TRAJBENCH_DATASETS_ANALYSIS_TYPE2_PARAMETERS_H_
#define TRAJBENCH_DATASETS_ANALYSIS_TYPE2_PARAMETERS_H_

#include <Eigen/Core>

#include "datasets/analysis/analysis_trajectory.h"
#include "datasets/poly/observation_noise.h"

namespace trajbench::analysis {

struct Type2Parameters {
  int degree = 0;
  NoiseModelKind kind = NoiseModelKind::kEgo;
  Eigen::VectorXd values;
};

// 2N (2N + 1) / 2 entries of the prior's Cholesky factor.
int PriorParameterCount(int degree);
// 2 (ego) or 5 (polar): dof(theta) of the thesis.
int NoiseParameterCount(NoiseModelKind kind);

// Encodes a prior covariance given in axis order (2N x 2N, positive definite) and the noise.
// Values of the noise model that does not apply are ignored. Zero b coefficients are encoded as
// exp(-30) (the exp parameterisation cannot hold an exact zero).
Type2Parameters EncodeType2Parameters(int degree, NoiseModelKind kind,
                                      const Eigen::MatrixXd& prior_covariance_axis_order,
                                      const poly::EgoNoise& ego, const poly::PolarNoise& polar);

// L (2N x 2N, axis order).
Eigen::MatrixXd PriorCholesky(const Type2Parameters& parameters);
// L L^T in axis order.
Eigen::MatrixXd PriorCovarianceAxisOrder(const Type2Parameters& parameters);
// L L^T permuted to [w_1x, w_1y, w_2x, ...].
Eigen::MatrixXd PriorCovarianceInterleaved(const Type2Parameters& parameters);
// Decoded noise; meaningful for the matching kind only.
poly::EgoNoise DecodeEgoNoise(const Type2Parameters& parameters);
poly::PolarNoise DecodePolarNoise(const Type2Parameters& parameters);

}  // namespace trajbench::analysis

#endif  // TRAJBENCH_DATASETS_ANALYSIS_TYPE2_PARAMETERS_H_
