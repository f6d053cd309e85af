// The type-II (marginal) log-likelihood of thesis eq. "optimizing target" for one trajectory and
// its analytic gradient with respect to the unconstrained parameters of type2_parameters.h.
//
// Model. The trajectory is translated so that its first observation z_0 is the origin and the
// first control point is fixed there: z_t - z_0 = sum_{n>=1} phi_n(tau_t) omega_n + eps_t - eps_0
// for t = 1..T-1, omega ~ N(0, Sigma_w), eps_t ~ N(0, Sigma_o,t). The thesis drops eps_0; here it
// is kept exactly, as a 2-D latent e = eps_0 with prior N(0, Sigma_o,0) and basis value -1, so the
// marginal is N(0, D + Psi^T P Psi) with D = blockdiag(Sigma_o,t), P = blockdiag(Sigma_w,
// Sigma_o,0), Psi_t = [phi_1..phi_N, -1](tau_t) (x) I_2. Without this term the translation noise
// biases the noise estimates (every translated sample carries eps_0).
//
// Evaluation (matrix determinant lemma and Woodbury with L_P = chol(P), M = Psi D^-1 Psi^T,
// B = I + L_P^T M L_P = L_B L_B^T, C = L_P B^-1 L_P^T the posterior covariance, beta = C Psi D^-1
// z):
//   log p = -1/2 (z^T D^-1 z - y^T beta + log|D| + log|B| + 2 (T - 1) log 2 pi), y = Psi D^-1 z,
//   y^T beta = |L_B^-1 L_P^T y|^2.
// Gradient (G = 1/2 (S^-1 z z^T S^-1 - S^-1), S the marginal covariance):
//   dlogp/dP = 1/2 (u u^T - M + M C M), u = y - M beta, M C M = X^T X with X = L_B^-1 L_P^T M;
//   dlogp/dSigma_o,t = 1/2 W_t (r_t r_t^T - Sigma_o,t + Psi_t^T C Psi_t) W_t, W_t = Sigma_o,t^-1,
//   r_t = z_t - Psi_t^T beta the posterior residual.
// Speed. The ego noise is the same at every step, so M, y, z^T D^-1 z and the summed noise
// gradient follow from per-trajectory sums fixed at preparation (the Gram matrix of the basis, the
// basis-weighted offsets, the second moment of the offsets): O(N^2) per trajectory before the
// O(N^3) latent algebra. The polar noise changes per step: O(T N^2). Type2Model holds every
// intermediate in workspace sized when it is built (per-sample buffers grow to the longest
// trajectory seen), so LogLikelihood allocates nothing once warm.
#ifndef TRAJBENCH_DATASETS_ANALYSIS_TYPE2_LIKELIHOOD_H_
#define TRAJBENCH_DATASETS_ANALYSIS_TYPE2_LIKELIHOOD_H_

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <span>

#include "absl/status/statusor.h"
#include "datasets/analysis/analysis_trajectory.h"
#include "datasets/analysis/type2_parameters.h"

namespace trajbench::analysis {

// A trajectory reduced to what the likelihood needs at one degree.
struct PreparedTrajectory {
  NoiseModelKind kind = NoiseModelKind::kEgo;
  // (N + 1) x T: rows 0..N-1 are phi_1..phi_N at tau_t, row N is -1.
  Eigen::MatrixXd basis;
  // 2 x T, z_t - z_0 (column 0 is zero).
  Eigen::Matrix2Xd offsets;
  // kPolar: 2 x T unit vectors from the ego to the agent (the ego heading where they coincide)
  // and the ranges [m].
  Eigen::Matrix2Xd directions;
  Eigen::VectorXd ranges;
  // Sums over the samples t = 1..T-1 (the first column does not enter the likelihood):
  // sum phi_t phi_t^T ((N + 1) x (N + 1)), sum phi_t z_t^T ((N + 1) x 2), sum z_t z_t^T.
  Eigen::MatrixXd gram;
  Eigen::Matrix<double, Eigen::Dynamic, 2> basis_offsets;
  Eigen::Matrix2d offset_moments = Eigen::Matrix2d::Zero();
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // z_0
  Eigen::VectorXd times;                             // s, as given
};

// InvalidArgument (naming the step or field) for fewer than two steps, size mismatches, non-finite
// values, non-increasing times, or a degree outside 1..poly::kMaxBernsteinDegree.
absl::StatusOr<PreparedTrajectory> PrepareTrajectory(const AnalysisTrajectory& trajectory,
                                                     int degree, NoiseModelKind kind);

// The decoded model of one parameter vector, shared by the trajectories of a batch.
class Type2Model {
 public:
  explicit Type2Model(const Type2Parameters& parameters);

  const Type2Parameters& parameters() const { return parameters_; }
  int degree() const { return parameters_.degree; }

  // log p(z | theta, Sigma_w) of one trajectory prepared at this degree and kind. When
  // accumulate_gradient, the gradient is added to an internal accumulator (see Gradient).
  // Returns -inf if a covariance is numerically not positive definite.
  double LogLikelihood(const PreparedTrajectory& trajectory, bool accumulate_gradient);

  // The accumulated gradient with respect to parameters().values, scaled by `scale`, and reset.
  Eigen::VectorXd TakeGradient(double scale);

  // Posterior mean of [omega (axis order, 2N); e (2)] of the last LogLikelihood call.
  const Eigen::VectorXd& posterior_mean() const { return posterior_mean_; }

 private:
  // Fills covariance_, precision_, m_, y_ and returns false if a noise covariance is not positive
  // definite; quadratic = z^T D^-1 z, log_det = log|D|.
  bool AssembleNoise(const PreparedTrajectory& trajectory, double& quadratic, double& log_det);
  bool SetStartFactor(const PreparedTrajectory& trajectory);
  void AccumulateSampleGradients(const PreparedTrajectory& trajectory);
  Eigen::Matrix2d NoiseCovariance(const PreparedTrajectory& trajectory, int step) const;
  void AccumulateNoiseGradient(const PreparedTrajectory& trajectory, int step,
                               const Eigen::Matrix2d& gradient);
  void ReserveSamples(int samples);

  Type2Parameters parameters_;
  int rows_ = 0;                  // N + 1: basis rows per axis, the last one for e
  Eigen::MatrixXd prior_factor_;  // L, 2N x 2N, axis order
  poly::EgoNoise ego_;
  poly::PolarNoise polar_;
  Eigen::Matrix2d ego_covariance_ = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d ego_precision_ = Eigen::Matrix2d::Zero();
  double ego_log_det_ = 0.0;
  bool ego_positive_ = false;
  // Latent vectors and matrices (size 2 (N + 1)) are held in blocked order [omega_x (N), e_x,
  // omega_y (N), e_y], in which L_P = blockdiag(L, chol(Sigma_o,0)) permuted stays lower
  // triangular and M splits into the (N + 1) x (N + 1) blocks M_xx, M_xy, M_yy.
  Eigen::MatrixXd factor_;    // L_P (blocked)
  Eigen::MatrixXd m_;         // M
  Eigen::MatrixXd factor_m_;  // L_P^T M, then L_B^-1 L_P^T M
  Eigen::MatrixXd b_;         // B
  Eigen::LLT<Eigen::MatrixXd> b_cholesky_;
  Eigen::MatrixXd factor_solved_;    // L_B^-1 L_P^T
  Eigen::MatrixXd posterior_;        // C
  Eigen::MatrixXd latent_step_;      // dlogp/dP of one trajectory
  Eigen::MatrixXd latent_gradient_;  // its sum since the last TakeGradient
  Eigen::VectorXd y_;
  Eigen::VectorXd solved_;
  Eigen::VectorXd beta_;
  Eigen::VectorXd u_;
  Eigen::VectorXd posterior_mean_;  // beta in the documented order
  // Per-sample buffers (columns >= samples of the longest trajectory so far).
  Eigen::Matrix3Xd covariance_;  // (D_xx, D_xy, D_yy)
  Eigen::Matrix3Xd precision_;   // (W_xx, W_xy, W_yy)
  Eigen::Matrix2Xd weighted_;    // W_t z_t
  Eigen::Matrix2Xd residual_;    // r_t
  Eigen::Matrix3Xd variance_;    // Psi_t^T C Psi_t
  // phi_p phi_q (p >= q, column by column) per sample: the products shared by the three blocks of
  // M (weighted by W_t) and of the posterior variances Psi_t^T C Psi_t.
  Eigen::MatrixXd products_;
  Eigen::Matrix<double, Eigen::Dynamic, 3> packed_;  // per (p, q): M or C entries for xx, xy, yy
  // dlogp/d(noise variances): ego (sigma_diag^2, sigma_cov); polar (sigma_psi^2, b0, b1, b2,
  // sigma_c^2).
  Eigen::Matrix<double, 5, 1> noise_gradient_ = Eigen::Matrix<double, 5, 1>::Zero();
};

// Sum of log-likelihoods and their gradient (with respect to parameters.values) over a set.
struct Type2Evaluation {
  double log_likelihood = 0.0;
  Eigen::VectorXd gradient;
};
Type2Evaluation EvaluateType2(const Type2Parameters& parameters,
                              std::span<const PreparedTrajectory> trajectories);

}  // namespace trajbench::analysis

#endif  // TRAJBENCH_DATASETS_ANALYSIS_TYPE2_LIKELIHOOD_H_
