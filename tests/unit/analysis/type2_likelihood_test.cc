#include "datasets/analysis/type2_likelihood.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>
#include <vector>

#include "datasets/analysis/trajectory_sampler.h"
#include "datasets/analysis/type2_parameters.h"
#include "datasets/poly/bernstein.h"
#include "datasets/poly/observation_noise.h"

namespace trajbench::analysis {
namespace {

// A diagonally dominant, clearly non-diagonal prior in axis order.
Eigen::MatrixXd TestPrior(int degree) {
  const int size = 2 * degree;
  Eigen::MatrixXd prior = Eigen::MatrixXd::Constant(size, size, 0.3);
  for (int i = 0; i < size; ++i) prior(i, i) = 1.0 + 0.5 * i;
  prior(0, size - 1) = prior(size - 1, 0) = -0.4;
  return prior;
}

// The marginal log-density written out densely, independently of the Woodbury evaluation: the
// translated samples z_t - z_0 (t >= 1) are N(0, S) with
// S = blockdiag(Sigma_o,t) + Phi^T Sigma_w Phi + (1 1^T) (x) Sigma_o,0 (the shared eps_0).
double DenseLogLikelihood(const AnalysisTrajectory& trajectory, int degree, NoiseModelKind kind,
                          const Eigen::MatrixXd& prior_axis, const poly::EgoNoise& ego,
                          const poly::PolarNoise& polar) {
  const int steps = static_cast<int>(trajectory.times.size());
  const int samples = steps - 1;
  auto noise = [&](int t) {
    return kind == NoiseModelKind::kEgo
               ? poly::EgoPositionCovariance(ego)
               : poly::NonEgoPositionCovariance(polar, trajectory.positions[t],
                                                trajectory.ego_positions[t],
                                                trajectory.ego_headings[t]);
  };
  // Rows 2j + a, columns: omega axis order.
  Eigen::MatrixXd design = Eigen::MatrixXd::Zero(2 * samples, 2 * degree);
  Eigen::VectorXd z(2 * samples);
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(2 * samples, 2 * samples);
  const double duration = trajectory.times.back() - trajectory.times.front();
  for (int j = 0; j < samples; ++j) {
    const Eigen::VectorXd phi = poly::BernsteinBasis(degree, trajectory.times[j + 1] / duration);
    for (int k = 0; k < degree; ++k) {
      design(2 * j, k) = phi(k + 1);
      design(2 * j + 1, degree + k) = phi(k + 1);
    }
    z.segment<2>(2 * j) = trajectory.positions[j + 1] - trajectory.positions[0];
    s.block<2, 2>(2 * j, 2 * j) += noise(j + 1);
    for (int i = 0; i < samples; ++i) s.block<2, 2>(2 * j, 2 * i) += noise(0);
  }
  s += design * prior_axis * design.transpose();
  const Eigen::LLT<Eigen::MatrixXd> llt(s);
  const double log_det = 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  return -0.5 * (z.dot(llt.solve(z)) + log_det + 2 * samples * std::log(2 * std::numbers::pi));
}

TrajectorySamplerOptions SamplerOptions(NoiseModelKind kind, int degree) {
  TrajectorySamplerOptions options;
  options.degree = degree;
  options.prior_covariance_axis_order = TestPrior(degree);
  options.kind = kind;
  options.ego = {0.05, 4e-4};
  options.polar = {2e-3, 1e-3, 2e-4, 2e-5, 0.04};
  options.steps = 21;
  options.seed = 7;
  return options;
}

TEST(Type2Likelihood, EgoMatchesDenseGaussian) {
  const int degree = 3;
  const TrajectorySamplerOptions options = SamplerOptions(NoiseModelKind::kEgo, degree);
  const auto trajectories = SampleTrajectories(options, 3);
  const poly::EgoNoise ego{0.07, -1e-3};
  const Type2Parameters parameters =
      EncodeType2Parameters(degree, NoiseModelKind::kEgo, TestPrior(degree), ego, {});
  Type2Model model(parameters);
  for (const AnalysisTrajectory& trajectory : trajectories) {
    const auto prepared = PrepareTrajectory(trajectory, degree, NoiseModelKind::kEgo);
    ASSERT_TRUE(prepared.ok()) << prepared.status();
    EXPECT_NEAR(
        model.LogLikelihood(*prepared, false),
        DenseLogLikelihood(trajectory, degree, NoiseModelKind::kEgo, TestPrior(degree), ego, {}),
        1e-8);
  }
}

TEST(Type2Likelihood, PolarMatchesDenseGaussianWithThesisNoiseModel) {
  const int degree = 4;
  const TrajectorySamplerOptions options = SamplerOptions(NoiseModelKind::kPolar, degree);
  const auto trajectories = SampleTrajectories(options, 3);
  const poly::PolarNoise polar{3e-3, 2e-3, 1e-4, 3e-5, 0.03};
  const Type2Parameters parameters =
      EncodeType2Parameters(degree, NoiseModelKind::kPolar, TestPrior(degree), {}, polar);
  Type2Model model(parameters);
  for (const AnalysisTrajectory& trajectory : trajectories) {
    const auto prepared = PrepareTrajectory(trajectory, degree, NoiseModelKind::kPolar);
    ASSERT_TRUE(prepared.ok()) << prepared.status();
    EXPECT_NEAR(model.LogLikelihood(*prepared, false),
                DenseLogLikelihood(trajectory, degree, NoiseModelKind::kPolar, TestPrior(degree),
                                   {}, polar),
                1e-8);
  }
}

// Central differences with step h have error O(h^2 f'''); h = 1e-5 on parameters of order 1 gives
// agreement to ~1e-6 relative.
void ExpectGradientMatchesFiniteDifferences(NoiseModelKind kind) {
  const int degree = 3;
  const TrajectorySamplerOptions options = SamplerOptions(kind, degree);
  const auto trajectories = SampleTrajectories(options, 4);
  std::vector<PreparedTrajectory> prepared;
  for (const AnalysisTrajectory& trajectory : trajectories) {
    prepared.push_back(*PrepareTrajectory(trajectory, degree, kind));
  }
  // Parameters away from the truth so that the gradient is not near zero.
  Type2Parameters parameters = EncodeType2Parameters(degree, kind, 0.5 * TestPrior(degree),
                                                     {0.08, 1e-3}, {4e-3, 5e-4, 1e-4, 1e-5, 0.06});
  const Type2Evaluation analytic = EvaluateType2(parameters, prepared);
  const double h = 1e-5;
  for (Eigen::Index i = 0; i < parameters.values.size(); ++i) {
    Type2Parameters plus = parameters;
    Type2Parameters minus = parameters;
    plus.values(i) += h;
    minus.values(i) -= h;
    const double numeric = (EvaluateType2(plus, prepared).log_likelihood -
                            EvaluateType2(minus, prepared).log_likelihood) /
                           (2 * h);
    EXPECT_NEAR(analytic.gradient(i), numeric, 1e-5 * std::max(1.0, std::abs(numeric)))
        << "parameter " << i;
  }
}

TEST(Type2Likelihood, EgoGradientMatchesCentralDifferences) {
  ExpectGradientMatchesFiniteDifferences(NoiseModelKind::kEgo);
}

TEST(Type2Likelihood, PolarGradientMatchesCentralDifferences) {
  ExpectGradientMatchesFiniteDifferences(NoiseModelKind::kPolar);
}

TEST(Type2Likelihood, PrepareRejectsBadInput) {
  AnalysisTrajectory trajectory;
  trajectory.times = {0.0, 0.1, 0.1};
  trajectory.positions = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                          Eigen::Vector2d::Zero()};
  EXPECT_FALSE(PrepareTrajectory(trajectory, 2, NoiseModelKind::kEgo).ok());
  trajectory.times = {0.0, 0.1, 0.2};
  EXPECT_TRUE(PrepareTrajectory(trajectory, 2, NoiseModelKind::kEgo).ok());
  EXPECT_FALSE(PrepareTrajectory(trajectory, 2, NoiseModelKind::kPolar).ok());  // no ego pose
  EXPECT_FALSE(PrepareTrajectory(trajectory, 0, NoiseModelKind::kEgo).ok());
}

TEST(Type2Parameters, RoundTripsPriorAndNoise) {
  const Eigen::MatrixXd prior = TestPrior(3);
  const Type2Parameters parameters =
      EncodeType2Parameters(3, NoiseModelKind::kPolar, prior, {}, {1e-3, 2e-3, 3e-4, 4e-5, 0.05});
  EXPECT_LT((PriorCovarianceAxisOrder(parameters) - prior).norm(), 1e-12);
  const poly::PolarNoise polar = DecodePolarNoise(parameters);
  EXPECT_NEAR(polar.sigma_psi, 1e-3, 1e-15);
  EXPECT_NEAR(polar.b1, 3e-4, 1e-15);
  EXPECT_NEAR(polar.sigma_c, 0.05, 1e-15);
  // Interleaved entry (w_1x, w_2y) = axis entry (0, N + 1).
  EXPECT_DOUBLE_EQ(PriorCovarianceInterleaved(parameters)(0, 3), prior(0, 4));
  const Type2Parameters ego =
      EncodeType2Parameters(3, NoiseModelKind::kEgo, prior, {0.02, -1e-4}, {});
  EXPECT_NEAR(DecodeEgoNoise(ego).sigma_diag, 0.02, 1e-15);
  EXPECT_NEAR(DecodeEgoNoise(ego).sigma_cov, -1e-4, 1e-15);
}

}  // namespace
}  // namespace trajbench::analysis
