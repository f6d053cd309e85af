#include "datasets/analysis/empirical_bayes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "datasets/analysis/information_criteria.h"
#include "datasets/analysis/posterior_fit_error.h"
#include "datasets/analysis/trajectory_sampler.h"
#include "datasets/poly/trajectory_prior.h"

namespace trajbench::analysis {
namespace {

// poly::KinematicTrajectoryPrior (interleaved) permuted to axis order.
Eigen::MatrixXd KinematicPriorAxisOrder(int degree, double duration) {
  const Eigen::MatrixXd interleaved = poly::KinematicTrajectoryPrior(degree, duration);
  Eigen::MatrixXd axis(2 * degree, 2 * degree);
  for (int i = 0; i < 2 * degree; ++i) {
    for (int j = 0; j < 2 * degree; ++j) {
      axis((i % 2) * degree + i / 2, (j % 2) * degree + j / 2) = interleaved(i, j);
    }
  }
  return axis;
}

std::vector<PreparedTrajectory> Prepare(const std::vector<AnalysisTrajectory>& trajectories,
                                        int degree, NoiseModelKind kind) {
  std::vector<PreparedTrajectory> prepared;
  for (const AnalysisTrajectory& trajectory : trajectories) {
    prepared.push_back(*PrepareTrajectory(trajectory, degree, kind));
  }
  return prepared;
}

double RelativeError(double estimate, double truth) {
  return std::abs(estimate - truth) / std::abs(truth);
}

// Faster than the thesis' rate so that a unit test converges in a few hundred steps from the
// least-squares start; the estimator itself is the same.
AdamOptions TestAdam(int epochs) {
  AdamOptions options;
  options.learning_rate = 0.01;
  options.epochs = epochs;
  options.batch_size = 1024;
  options.seed = 3;
  return options;
}

TEST(EmpiricalBayes, RecoversEgoNoise) {
  TrajectorySamplerOptions sampler;
  sampler.degree = 5;
  sampler.prior_covariance_axis_order = KinematicPriorAxisOrder(5, 5.0);
  sampler.kind = NoiseModelKind::kEgo;
  sampler.ego = {0.05, 6e-4};
  sampler.steps = 51;
  sampler.seed = 11;
  const auto prepared = Prepare(SampleTrajectories(sampler, 2000), 5, NoiseModelKind::kEgo);
  const auto estimate = EstimateEmpiricalBayes(prepared, 5, NoiseModelKind::kEgo, TestAdam(150));
  ASSERT_TRUE(estimate.ok()) << estimate.status();
  const poly::EgoNoise ego = DecodeEgoNoise(estimate->parameters);
  std::cout << "ego recovery: sigma_diag " << ego.sigma_diag << " (rel. error "
            << RelativeError(ego.sigma_diag, 0.05) << "), sigma_cov " << ego.sigma_cov
            << " (rel. error " << RelativeError(ego.sigma_cov, 6e-4) << ")\n";
  EXPECT_LT(RelativeError(ego.sigma_diag, 0.05), 0.05);
  // sigma_cov is a correlation of 0.24 of the variance: estimate its sign and size to 25 %.
  EXPECT_LT(RelativeError(ego.sigma_cov, 6e-4), 0.25);
  // The prior's dominant (velocity) variance: sigma_v^2 (T n / N)^2 at n = N is 100 * 25 = 2500
  // m^2 for w_N; it is the largest entry of the truth.
  const Eigen::MatrixXd prior = PriorCovarianceAxisOrder(estimate->parameters);
  const Eigen::MatrixXd truth = KinematicPriorAxisOrder(5, 5.0);
  EXPECT_LT(RelativeError(prior(4, 4), truth(4, 4)), 0.1);

  // AFE of the posterior fit approaches the noise: for isotropic 2-D Gaussian noise of sigma the
  // mean Euclidean error is sigma sqrt(pi / 2) and the mean |projection| sigma sqrt(2 / pi); the
  // fit absorbs about N + 1 = 6 of 51 samples per axis, shrinking the residual by
  // sqrt(1 - 6 / 51) = 0.94. So the AFE lies in [0.9, 1.0] x the raw noise values.
  const FitErrorSummary afe = PosteriorFitError(estimate->parameters, prepared);
  const double euclidean = 0.05 * std::sqrt(std::numbers::pi / 2);
  const double projected = 0.05 * std::sqrt(2 / std::numbers::pi);
  std::cout << "ego AFE mean " << afe.mean << " lon " << afe.longitudinal << " lat " << afe.lateral
            << " p99.9 " << afe.p999 << "\n";
  EXPECT_GT(afe.mean, 0.9 * euclidean);
  EXPECT_LT(afe.mean, 1.0 * euclidean);
  EXPECT_GT(afe.longitudinal, 0.9 * projected);
  EXPECT_LT(afe.longitudinal, 1.0 * projected);
  EXPECT_GT(afe.lateral, 0.9 * projected);
  EXPECT_LT(afe.lateral, 1.0 * projected);
}

TEST(EmpiricalBayes, RecoversPolarNoise) {
  TrajectorySamplerOptions sampler;
  sampler.degree = 5;
  sampler.prior_covariance_axis_order = KinematicPriorAxisOrder(5, 5.0);
  sampler.kind = NoiseModelKind::kPolar;
  const poly::PolarNoise truth{2e-3, 1e-3, 1e-4, 1e-5, 0.05};
  sampler.polar = truth;
  sampler.min_range = 5.0;
  sampler.max_range = 80.0;
  sampler.steps = 51;
  sampler.seed = 12;
  const auto prepared = Prepare(SampleTrajectories(sampler, 3000), 5, NoiseModelKind::kPolar);
  const auto estimate = EstimateEmpiricalBayes(prepared, 5, NoiseModelKind::kPolar, TestAdam(200));
  ASSERT_TRUE(estimate.ok()) << estimate.status();
  const poly::PolarNoise polar = DecodePolarNoise(estimate->parameters);
  std::cout << "polar recovery (relative errors): sigma_psi " << polar.sigma_psi << " ("
            << RelativeError(polar.sigma_psi, truth.sigma_psi) << "), b0 " << polar.b0 << " ("
            << RelativeError(polar.b0, truth.b0) << "), b1 " << polar.b1 << " ("
            << RelativeError(polar.b1, truth.b1) << "), b2 " << polar.b2 << " ("
            << RelativeError(polar.b2, truth.b2) << "), sigma_c " << polar.sigma_c << " ("
            << RelativeError(polar.sigma_c, truth.sigma_c) << "), sigma_r(40) "
            << std::sqrt(polar.RadialVariance(40)) << " vs " << std::sqrt(truth.RadialVariance(40))
            << "\n";
  EXPECT_LT(RelativeError(polar.sigma_psi, truth.sigma_psi), 0.1);
  EXPECT_LT(RelativeError(polar.sigma_c, truth.sigma_c), 0.1);
  // The radial variance at 40 m, sqrt(1e-3 + 4e-3 + 1.6e-2) = 0.145 m, is what the data pins
  // down best among the b's.
  EXPECT_LT(RelativeError(std::sqrt(polar.RadialVariance(40)), std::sqrt(truth.RadialVariance(40))),
            0.1);
}

TEST(EmpiricalBayes, AicPicksTheTrueDegreeOfLongTrajectories) {
  // Truth: degree 3 with independent control points of 3 m (well above the 5 cm noise), 5 s.
  const int true_degree = 3;
  TrajectorySamplerOptions sampler;
  sampler.degree = true_degree;
  sampler.prior_covariance_axis_order = 9.0 * Eigen::MatrixXd::Identity(6, 6);
  sampler.kind = NoiseModelKind::kEgo;
  sampler.ego = {0.05, 0.0};
  sampler.steps = 51;
  sampler.seed = 21;
  const auto trajectories = SampleTrajectories(sampler, 1024);
  std::map<int, double> aic;
  for (int degree = 2; degree <= 5; ++degree) {
    const auto prepared = Prepare(trajectories, degree, NoiseModelKind::kEgo);
    const auto estimate =
        EstimateEmpiricalBayes(prepared, degree, NoiseModelKind::kEgo, TestAdam(150));
    ASSERT_TRUE(estimate.ok()) << estimate.status();
    aic[degree] = Aic(*estimate);
    std::cout << "degree " << degree << " AIC " << aic[degree] << " BIC " << Bic(*estimate) << "\n";
  }
  for (const auto& [degree, value] : aic) {
    if (degree != true_degree) {
      EXPECT_LT(value, aic[true_degree]) << "degree " << degree;
    }
  }
}

TEST(InformationCriteria, ThesisDegreesOfFreedom) {
  // dof = dof(theta) + Nd (Nd + 1) / 2 with d = 2: N = 5 -> 55 + 2 (ego) / + 5 (polar).
  EXPECT_EQ(DegreesOfFreedom(5, NoiseModelKind::kEgo), 57);
  EXPECT_EQ(DegreesOfFreedom(5, NoiseModelKind::kPolar), 60);
  EmpiricalBayesEstimate estimate;
  estimate.parameters.degree = 1;
  estimate.parameters.kind = NoiseModelKind::kEgo;  // dof = 3 + 2 = 5
  estimate.log_likelihood = 100.0;
  estimate.trajectories = 10;
  estimate.mean_steps = std::exp(2.0);
  EXPECT_DOUBLE_EQ(Aic(estimate), 10.0 - 5.0);
  EXPECT_DOUBLE_EQ(Bic(estimate), 10.0 - 2.5 * 2.0);
}

TEST(EmpiricalBayes, ThesisHyperParameters) {
  const AdamOptions a2_ego = ThesisAdamOptions(scene::DatasetId::kArgoverse2, true);
  EXPECT_EQ(a2_ego.epochs, 200);
  EXPECT_DOUBLE_EQ(a2_ego.learning_rate, 1e-3);
  EXPECT_EQ(a2_ego.batch_size, 1024);
  const AdamOptions wo_non_ego = ThesisAdamOptions(scene::DatasetId::kWaymo, false);
  EXPECT_EQ(wo_non_ego.epochs, 100);
  EXPECT_DOUBLE_EQ(wo_non_ego.learning_rate, 5e-3);
}

TEST(Percentile, InterpolatesLinearly) {
  // Sorted {1, 2, 3, 4}: q = 0.5 sits at position 1.5 -> 2.5.
  EXPECT_DOUBLE_EQ(Percentile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Percentile({}, 0.5), 0.0);
}

}  // namespace
}  // namespace trajbench::analysis
