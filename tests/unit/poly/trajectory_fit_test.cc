#include "datasets/poly/trajectory_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "datasets/poly/fit_error.h"
#include "datasets/poly/trajectory_prior.h"

namespace trajbench::poly {
namespace {

// A degree-5 curve over [0, 5] s chosen by hand (a vehicle pulling out and turning).
BernsteinCurve TruthCurve() {
  ControlPoints w(6, 2);
  w << 0, 0, 3, 0.2, 8, 0.5, 14, 2, 19, 5, 23, 10;
  return BernsteinCurve(w, 0.0, 5.0);
}

struct Samples {
  Eigen::VectorXd times;
  Positions truth;
  Positions observed;
};

Samples Sample(const BernsteinCurve& curve, int count, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  Samples s;
  s.times = Eigen::VectorXd::LinSpaced(count, curve.s0(), curve.s1());
  s.truth.resize(count, 2);
  s.observed.resize(count, 2);
  for (int i = 0; i < count; ++i) {
    s.truth.row(i) = curve.Position(s.times(i)).transpose();
    s.observed.row(i) = s.truth.row(i) + Eigen::RowVector2d(noise(rng), noise(rng));
  }
  return s;
}

double RmsToTruth(const BernsteinCurve& curve, const Samples& s) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < s.times.size(); ++i) {
    sum += (curve.Position(s.times(i)) - s.truth.row(i).transpose()).squaredNorm();
  }
  return std::sqrt(sum / s.times.size());
}

TEST(FitLeastSquaresTest, RecoversNoiseFreeCurveExactly) {
  const BernsteinCurve truth = TruthCurve();
  const Samples s = Sample(truth, 50, 0.0, 1);
  absl::StatusOr<BernsteinCurve> fit = FitLeastSquares(s.times, s.observed, 5, 0.0, 5.0);
  ASSERT_TRUE(fit.ok()) << fit.status();
  EXPECT_NEAR((fit->control_points() - truth.control_points()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(ComputeFitError(*fit, s.times, s.observed).mean, 0.0, 1e-9);
}

TEST(FitLeastSquaresTest, NoisyFitHasAfeNearNoiseLevel) {
  // For isotropic 2-D noise of standard deviation sigma the mean distance is sigma sqrt(pi / 2)
  // ~ 1.25 sigma; a fit with 6 of 50 parameters per axis absorbs a little of it, so the AFE is
  // expected near 1.25 sigma sqrt(44 / 50) ~ 1.18 sigma.
  const double sigma = 0.1;
  const Samples s = Sample(TruthCurve(), 50, sigma, 7);
  absl::StatusOr<BernsteinCurve> fit = FitLeastSquares(s.times, s.observed, 5, 0.0, 5.0);
  ASSERT_TRUE(fit.ok()) << fit.status();
  const FitError error = ComputeFitError(*fit, s.times, s.observed);
  EXPECT_GT(error.mean, 0.95 * sigma);
  EXPECT_LT(error.mean, 1.45 * sigma);
  // The fitted curve is closer to the truth than the observations are (~1.41 sigma RMS).
  EXPECT_LT(RmsToTruth(*fit, s), 0.6 * sigma);
}

TEST(FitLeastSquaresTest, FixedFirstPointStaysAtFirstSample) {
  const Samples s = Sample(TruthCurve(), 30, 0.2, 3);
  absl::StatusOr<BernsteinCurve> fit = FitLeastSquares(s.times, s.observed, 5, 0.0, 5.0, true);
  ASSERT_TRUE(fit.ok()) << fit.status();
  EXPECT_TRUE(fit->control_points().row(0).isApprox(s.observed.row(0)));
}

TEST(FitLeastSquaresTest, RejectsBadInput) {
  Eigen::VectorXd times(3);
  times << 0, 1, 2;
  Positions positions = Positions::Zero(3, 2);
  EXPECT_FALSE(FitLeastSquares(times, positions, 5, 0, 2).ok());   // too few samples
  EXPECT_FALSE(FitLeastSquares(times, positions, 2, 2, 2).ok());   // empty interval
  EXPECT_FALSE(FitLeastSquares(times, positions, -1, 0, 2).ok());  // bad degree
  EXPECT_FALSE(FitLeastSquares(times.head(2), positions, 1, 0, 2).ok());
  positions(1, 0) = std::nan("");
  const absl::Status status = FitLeastSquares(times, positions, 2, 0, 2).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("sample 1"), std::string::npos) << status;
}

std::vector<Eigen::Matrix2d> IsotropicNoise(int count, double sigma) {
  return std::vector<Eigen::Matrix2d>(count, sigma * sigma * Eigen::Matrix2d::Identity());
}

TEST(FitBayesianTest, SmallNoiseMatchesLeastSquaresWithFixedStart) {
  const Samples s = Sample(TruthCurve(), 50, 0.05, 11);
  BayesianFitOptions options;
  options.degree = 5;
  options.prior_covariance = KinematicTrajectoryPrior(5, 5.0);
  absl::StatusOr<BayesianFit> bayes =
      FitBayesian(s.times, s.observed, IsotropicNoise(50, 1e-4), 0.0, 5.0, options);
  ASSERT_TRUE(bayes.ok()) << bayes.status();
  absl::StatusOr<BernsteinCurve> ls = FitLeastSquares(s.times, s.observed, 5, 0.0, 5.0, true);
  ASSERT_TRUE(ls.ok());
  // With noise 1e-4 m against a prior of metres the prior's pull is negligible.
  EXPECT_NEAR((bayes->curve.control_points() - ls->control_points()).norm(), 0.0, 1e-4);
  EXPECT_TRUE(bayes->curve.control_points().row(0).isApprox(s.observed.row(0)));
}

TEST(FitBayesianTest, ShrinksTowardsPriorAsNoiseGrows) {
  // The prior is zero-mean relative to the start, so growing noise pulls every control point to
  // the first sample and the posterior covariance back to the prior.
  const Samples s = Sample(TruthCurve(), 50, 0.05, 5);
  BayesianFitOptions options;
  options.degree = 5;
  options.prior_covariance = KinematicTrajectoryPrior(5, 5.0);
  double previous_spread = std::numeric_limits<double>::infinity();
  double previous_trace = 0.0;
  double first_spread = 0.0;
  for (double sigma : {0.01, 0.1, 1.0, 10.0, 100.0, 1e4}) {
    absl::StatusOr<BayesianFit> fit =
        FitBayesian(s.times, s.observed, IsotropicNoise(50, sigma), 0.0, 5.0, options);
    ASSERT_TRUE(fit.ok()) << fit.status();
    const ControlPoints relative = fit->curve.control_points().rowwise() - s.observed.row(0);
    const double spread = relative.norm();
    const double trace = fit->posterior_covariance.trace();
    EXPECT_LT(spread, previous_spread) << "sigma " << sigma;
    if (first_spread == 0.0) first_spread = spread;
    EXPECT_GT(trace, previous_trace) << "sigma " << sigma;
    previous_spread = spread;
    previous_trace = trace;
  }
  // At sigma = 1e4 m the 50 samples carry ~1e-6 of the prior's information: the fit keeps a
  // thousandth of its shape.
  EXPECT_LT(previous_spread, 0.005 * first_spread);
  EXPECT_NEAR(previous_trace, options.prior_covariance.trace(),
              1e-3 * options.prior_covariance.trace());
}

TEST(FitBayesianTest, RejectsBadPriorAndNoise) {
  const Samples s = Sample(TruthCurve(), 10, 0.1, 2);
  BayesianFitOptions options;
  options.degree = 5;
  options.prior_covariance = Eigen::MatrixXd::Identity(12, 12);  // wrong size for fixed start
  EXPECT_FALSE(FitBayesian(s.times, s.observed, IsotropicNoise(10, 0.1), 0, 5, options).ok());
  options.prior_covariance = -Eigen::MatrixXd::Identity(10, 10);
  EXPECT_FALSE(FitBayesian(s.times, s.observed, IsotropicNoise(10, 0.1), 0, 5, options).ok());
  options.prior_covariance = Eigen::MatrixXd::Identity(10, 10);
  std::vector<Eigen::Matrix2d> noise = IsotropicNoise(10, 0.1);
  noise[4] = Eigen::Matrix2d::Zero();
  const absl::Status status = FitBayesian(s.times, s.observed, noise, 0, 5, options).status();
  EXPECT_NE(status.message().find("sample 4"), std::string::npos) << status;
  EXPECT_FALSE(FitBayesian(s.times, s.observed, IsotropicNoise(9, 0.1), 0, 5, options).ok());
}

}  // namespace
}  // namespace trajbench::poly
