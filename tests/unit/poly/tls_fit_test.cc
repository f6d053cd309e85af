#include "datasets/poly/tls_fit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>

#include "datasets/poly/bernstein.h"

namespace trajbench::poly {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

// c(tau) by de Casteljau's algorithm (independent of the basis code under test).
Eigen::Vector2d DeCasteljau(ControlPoints control, double tau) {
  for (Eigen::Index level = control.rows() - 1; level > 0; --level) {
    for (Eigen::Index i = 0; i < level; ++i) {
      control.row(i) = (1.0 - tau) * control.row(i) + tau * control.row(i + 1);
    }
  }
  return control.row(0).transpose();
}

MapElementPoints SampleCurve(const ControlPoints& control, const Eigen::VectorXd& taus) {
  MapElementPoints points(taus.size(), 2);
  for (Eigen::Index l = 0; l < taus.size(); ++l) {
    points.row(l) = DeCasteljau(control, taus(l)).transpose();
  }
  return points;
}

// Cosine spacing: dense near both ends, sparse in the middle, tau_1 = 0 and tau_L = 1.
Eigen::VectorXd CosineTaus(int count) {
  Eigen::VectorXd taus(count);
  for (int l = 0; l < count; ++l) taus(l) = 0.5 - 0.5 * std::cos(kPi * l / (count - 1));
  taus(count - 1) = 1.0;
  return taus;
}

// An S-shaped cubic, about 60 m long.
ControlPoints SCurve() {
  ControlPoints control(4, 2);
  control << 0.0, 0.0, 15.0, 25.0, 35.0, -15.0, 50.0, 10.0;
  return control;
}

Eigen::VectorXd ChordLengthTaus(const MapElementPoints& points) {
  Eigen::VectorXd taus = Eigen::VectorXd::Zero(points.rows());
  for (Eigen::Index l = 1; l < points.rows(); ++l) {
    taus(l) = taus(l - 1) + (points.row(l) - points.row(l - 1)).norm();
  }
  return taus / taus(points.rows() - 1);
}

// The variable-projection residual vector [P_perp p_x; P_perp p_y] by a dense pseudo-inverse.
Eigen::VectorXd ProjectedResidual(const MapElementPoints& points, const Eigen::VectorXd& taus,
                                  int degree) {
  const Eigen::MatrixXd basis = BernsteinBasisMatrix(degree, taus);
  const MapElementPoints residual =
      points - basis * basis.completeOrthogonalDecomposition().solve(points);
  Eigen::VectorXd stacked(2 * points.rows());
  stacked << residual.col(0), residual.col(1);
  return stacked;
}

// tau mapped affinely onto tau_1 = 0, tau_L = 1 (the header's normalisation).
Eigen::VectorXd Normalised(const Eigen::VectorXd& taus) {
  const double start = taus(0);
  const double span = taus(taus.size() - 1) - start;
  return (taus.array() - start) / span;
}

TEST(TlsFitTest, BeatsChordLengthOnACubicSampledAtUnknownTaus) {
  const Eigen::VectorXd true_taus = CosineTaus(40);
  const MapElementPoints points = SampleCurve(SCurve(), true_taus);

  absl::StatusOr<TlsFitResult> chord = FitChordLengthLeastSquares(points);
  absl::StatusOr<TlsFitResult> tls = FitTotalLeastSquares(points);
  ASSERT_TRUE(chord.ok()) << chord.status();
  ASSERT_TRUE(tls.ok()) << tls.status();

  // The points lie on a cubic, so eps = 0 at the true taus; chord length misses them.
  EXPECT_GT(chord->residual, 1e-3);
  EXPECT_LT(tls->residual, chord->residual);
  // Gauss-Newton on a zero-residual problem converges quadratically, so the thesis' budget of
  // three updates reaches its tolerance; then, mean <= root mean square, the AFE is at most
  // sqrt(tolerance / L) = sqrt(1e-5 / 40) = 0.5 mm.
  EXPECT_LE(tls->iterations, 3);
  EXPECT_LT(tls->residual, 1e-5);
  EXPECT_LE(tls->average_fit_error, std::sqrt(1e-5 / 40));
  EXPECT_LT(tls->average_fit_error, chord->average_fit_error);
}

TEST(TlsFitTest, RecoversTheTrueParametersAndControlPoints) {
  // The true taus already satisfy tau_1 = 0 and tau_L = 1, so the affine freedom is used up and
  // the exact minimiser is the generating curve itself.
  const Eigen::VectorXd true_taus = CosineTaus(40);
  const ControlPoints control = SCurve();
  const MapElementPoints points = SampleCurve(control, true_taus);
  TlsFitOptions options;
  options.residual_tolerance = 0.0;
  options.max_iterations = 6;

  absl::StatusOr<TlsFitResult> tls = FitTotalLeastSquares(points, options);
  ASSERT_TRUE(tls.ok()) << tls.status();
  EXPECT_LT((tls->taus - true_taus).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((tls->curve.control_points() - control).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT(tls->average_fit_error, 1e-8);
}

TEST(TlsFitTest, OneStepIsTheGaussNewtonStepOfTheFiniteDifferenceJacobian) {
  const MapElementPoints points = SampleCurve(SCurve(), CosineTaus(40));
  const Eigen::VectorXd taus = ChordLengthTaus(points);
  const Eigen::Index count = points.rows();

  // J by central differences of the dense residual, J^+ by SVD.
  const double h = 1e-6;
  Eigen::MatrixXd jacobian(2 * count, count);
  for (Eigen::Index l = 0; l < count; ++l) {
    Eigen::VectorXd plus = taus;
    Eigen::VectorXd minus = taus;
    plus(l) += h;
    minus(l) -= h;
    jacobian.col(l) =
        (ProjectedResidual(points, plus, 3) - ProjectedResidual(points, minus, 3)) / (2.0 * h);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& singular = svd.singularValues();
  // eps is invariant under tau -> a tau + b: exactly two null directions.
  EXPECT_LT(singular(count - 1), 1e-6 * singular(0));
  EXPECT_LT(singular(count - 2), 1e-6 * singular(0));
  EXPECT_GT(singular(count - 3), 1e-4 * singular(0));
  Eigen::VectorXd inverse = Eigen::VectorXd::Zero(count);
  inverse.head(count - 2) = singular.head(count - 2).cwiseInverse();
  const Eigen::VectorXd step = svd.matrixV() * inverse.asDiagonal() * svd.matrixU().transpose() *
                               ProjectedResidual(points, taus, 3);
  const Eigen::VectorXd expected = Normalised(taus - step);
  ASSERT_GE(expected.minCoeff(), 0.0);  // no clamping involved
  ASSERT_LE(expected.maxCoeff(), 1.0);

  TlsFitOptions options;
  options.max_iterations = 1;
  options.max_step_halvings = 0;
  absl::StatusOr<TlsFitResult> tls = FitTotalLeastSquares(points, options);
  ASSERT_TRUE(tls.ok()) << tls.status();
  ASSERT_EQ(tls->iterations, 1);
  EXPECT_LT((tls->taus - expected).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(TlsFitTest, ChordLengthFitIsTheLeastSquaresSolutionAtChordTaus) {
  const MapElementPoints points = SampleCurve(SCurve(), CosineTaus(25));
  const Eigen::VectorXd taus = ChordLengthTaus(points);
  const Eigen::MatrixXd basis = BernsteinBasisMatrix(3, taus);
  const ControlPoints expected = basis.householderQr().solve(points);

  absl::StatusOr<TlsFitResult> chord = FitChordLengthLeastSquares(points);
  ASSERT_TRUE(chord.ok()) << chord.status();
  EXPECT_EQ(chord->iterations, 0);
  EXPECT_LT((chord->taus - taus).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((chord->curve.control_points() - expected).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(chord->residual, (points - basis * expected).squaredNorm(), 1e-9);
}

TEST(TlsFitTest, StraightLineIsFittedExactlyWithUnitSpeed) {
  // Irregular spacing along a line far from the origin (map coordinates).
  const double spacing[] = {0.0, 0.5, 2.0, 2.2, 5.0, 9.0, 9.5, 14.0, 14.1, 20.0};
  const Eigen::Vector2d origin(4.5e5, -3.2e6);
  const Eigen::Vector2d direction(0.6, 0.8);
  MapElementPoints points(10, 2);
  for (int l = 0; l < 10; ++l) points.row(l) = (origin + spacing[l] * direction).transpose();

  absl::StatusOr<TlsFitResult> tls = FitTotalLeastSquares(points);
  ASSERT_TRUE(tls.ok()) << tls.status();
  EXPECT_LT(tls->average_fit_error, 1e-8);
  EXPECT_EQ(tls->iterations, 0);  // eps is already below the tolerance
  EXPECT_NEAR(tls->curve.s1(), 20.0, 1e-9);
  for (int l = 0; l < 10; ++l) {
    const Eigen::Vector2d expected = origin + spacing[l] * direction;
    EXPECT_LT((tls->curve.Position(spacing[l]) - expected).norm(), 1e-8) << "point " << l;
    EXPECT_LT((tls->curve.Velocity(spacing[l]) - direction).norm(), 1e-9) << "point " << l;
    EXPECT_LT(tls->curve.Acceleration(spacing[l]).norm(), 1e-9) << "point " << l;
  }
}

TEST(TlsFitTest, TwoPointsGiveTheElevatedSegment) {
  MapElementPoints points(2, 2);
  points << 1.0, 2.0, 4.0, 6.0;  // 5 m apart
  absl::StatusOr<TlsFitResult> tls = FitTotalLeastSquares(points);
  ASSERT_TRUE(tls.ok()) << tls.status();
  // The segment as a cubic: w_k = p_0 + (k / 3) (p_1 - p_0).
  ControlPoints expected(4, 2);
  expected << 1.0, 2.0, 2.0, 10.0 / 3.0, 3.0, 14.0 / 3.0, 4.0, 6.0;
  EXPECT_LT((tls->curve.control_points() - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_DOUBLE_EQ(tls->curve.s1(), 5.0);
  EXPECT_LT(tls->residual, 1e-24);
}

TEST(TlsFitTest, ThreePointsAreInterpolatedByAParabola) {
  MapElementPoints points(3, 2);
  points << 0.0, 0.0, 3.0, 4.0, 10.0, 4.0;  // chord lengths 5 and 7
  absl::StatusOr<TlsFitResult> tls = FitTotalLeastSquares(points);
  ASSERT_TRUE(tls.ok()) << tls.status();
  EXPECT_LT((tls->curve.Position(0.0) - Eigen::Vector2d(0.0, 0.0)).norm(), 1e-12);
  EXPECT_LT((tls->curve.Position(5.0) - Eigen::Vector2d(3.0, 4.0)).norm(), 1e-12);
  EXPECT_LT((tls->curve.Position(12.0) - Eigen::Vector2d(10.0, 4.0)).norm(), 1e-12);
  // A degree-elevated parabola has no cubic term: w_3 - 3 w_2 + 3 w_1 - w_0 = 0.
  const ControlPoints& w = tls->curve.control_points();
  EXPECT_LT((w.row(3) - 3.0 * w.row(2) + 3.0 * w.row(1) - w.row(0)).norm(), 1e-12);
}

TEST(TlsFitTest, FourPointsAreInterpolatedByACubic) {
  MapElementPoints points(4, 2);
  points << 0.0, 0.0, 3.0, 4.0, 10.0, 4.0, 10.0, -2.0;  // chord lengths 5, 7, 6
  absl::StatusOr<TlsFitResult> tls = FitTotalLeastSquares(points);
  ASSERT_TRUE(tls.ok()) << tls.status();
  const double s[] = {0.0, 5.0, 12.0, 18.0};
  for (int l = 0; l < 4; ++l) {
    EXPECT_LT((tls->curve.Position(s[l]) - points.row(l).transpose()).norm(), 1e-10);
  }
  EXPECT_LT(tls->average_fit_error, 1e-10);
}

TEST(TlsFitTest, IsEquivariantUnderRigidMotion) {
  const MapElementPoints points = SampleCurve(SCurve(), CosineTaus(30));
  const double angle = 0.7;
  Eigen::Matrix2d rotation;
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  const Eigen::RowVector2d shift(-1234.5, 678.9);
  const MapElementPoints moved = (points * rotation.transpose()).rowwise() + shift;

  absl::StatusOr<TlsFitResult> original = FitTotalLeastSquares(points);
  absl::StatusOr<TlsFitResult> transformed = FitTotalLeastSquares(moved);
  ASSERT_TRUE(original.ok()) << original.status();
  ASSERT_TRUE(transformed.ok()) << transformed.status();
  EXPECT_EQ(original->iterations, transformed->iterations);
  EXPECT_LT((original->taus - transformed->taus).cwiseAbs().maxCoeff(), 1e-9);
  const ControlPoints expected =
      (original->curve.control_points() * rotation.transpose()).rowwise() + shift;
  EXPECT_LT((transformed->curve.control_points() - expected).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(TlsFitTest, FitsOtherDegrees) {
  ControlPoints control(6, 2);
  control << 0.0, 0.0, 8.0, 10.0, 16.0, -6.0, 24.0, 12.0, 32.0, -4.0, 40.0, 5.0;
  const Eigen::VectorXd true_taus = CosineTaus(50);
  const MapElementPoints points = SampleCurve(control, true_taus);
  TlsFitOptions options;
  options.degree = 5;
  options.residual_tolerance = 0.0;
  options.max_iterations = 8;

  absl::StatusOr<TlsFitResult> chord = FitChordLengthLeastSquares(points, 5);
  absl::StatusOr<TlsFitResult> tls = FitTotalLeastSquares(points, options);
  ASSERT_TRUE(chord.ok()) << chord.status();
  ASSERT_TRUE(tls.ok()) << tls.status();
  EXPECT_EQ(tls->curve.degree(), 5);
  EXPECT_LT(tls->residual, 1e-6 * chord->residual);
  EXPECT_LT((tls->taus - true_taus).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((tls->curve.control_points() - control).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(TlsFitTest, KeepsTheEndsAndStaysInTheUnitInterval) {
  // A hairpin (3/4 of a circle) that no cubic fits well: the iteration works hard here.
  MapElementPoints points(60, 2);
  for (int l = 0; l < 60; ++l) {
    const double angle = 1.5 * kPi * l / 59.0;
    points.row(l) << 20.0 * std::cos(angle), 20.0 * std::sin(angle);
  }
  absl::StatusOr<TlsFitResult> chord = FitChordLengthLeastSquares(points);
  absl::StatusOr<TlsFitResult> tls = FitTotalLeastSquares(points);
  ASSERT_TRUE(chord.ok()) << chord.status();
  ASSERT_TRUE(tls.ok()) << tls.status();
  EXPECT_EQ(tls->taus(0), 0.0);
  EXPECT_EQ(tls->taus(59), 1.0);
  EXPECT_GE(tls->taus.minCoeff(), 0.0);
  EXPECT_LE(tls->taus.maxCoeff(), 1.0);
  EXPECT_LT(tls->residual, chord->residual);  // only decreasing steps are taken
}

TEST(TlsFitTest, ResidualNeverIncreasesWithMoreIterations) {
  // Only steps that decrease eps are taken, so eps is monotone in the iteration budget (up to the
  // rounding between the QR residual that accepts a step and the reported sum of squares).
  MapElementPoints points(60, 2);
  for (int l = 0; l < 60; ++l) {
    const double angle = 1.5 * kPi * l / 59.0;
    points.row(l) << 20.0 * std::cos(angle), 20.0 * std::sin(angle);
  }
  TlsFitOptions options;
  options.residual_tolerance = 0.0;
  double previous = std::numeric_limits<double>::infinity();
  for (int iterations = 0; iterations <= 8; ++iterations) {
    options.max_iterations = iterations;
    absl::StatusOr<TlsFitResult> tls = FitTotalLeastSquares(points, options);
    ASSERT_TRUE(tls.ok()) << tls.status();
    EXPECT_LE(tls->iterations, iterations);
    EXPECT_LE(tls->residual, previous * (1.0 + 1e-12)) << iterations << " iterations";
    previous = tls->residual;
  }
}

TEST(TlsFitTest, DegenerateGaussNewtonSystemsStayExact) {
  // On a straight line every cubic reparameterisation keeps the points on the curve, so J is
  // singular beyond {1, tau}; with a zero tolerance the iteration still runs on rounding noise.
  MapElementPoints points(12, 2);
  for (int l = 0; l < 12; ++l) points.row(l) << 3.0 * l + 0.1 * l * l, -2.0 * l - 0.2 * l * l / 3.0;
  TlsFitOptions options;
  options.residual_tolerance = 0.0;
  absl::StatusOr<TlsFitResult> tls = FitTotalLeastSquares(points, options);
  ASSERT_TRUE(tls.ok()) << tls.status();
  EXPECT_TRUE(tls->curve.control_points().allFinite());
  EXPECT_TRUE(tls->taus.allFinite());
  EXPECT_LT(tls->average_fit_error, 1e-9);
}

TEST(TlsFitTest, RejectsInvalidInput) {
  const auto expect_error = [](const MapElementPoints& points, const TlsFitOptions& options,
                               const char* fragment) {
    absl::StatusOr<TlsFitResult> fit = FitTotalLeastSquares(points, options);
    ASSERT_FALSE(fit.ok()) << fragment;
    EXPECT_EQ(fit.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(fit.status().message(), HasSubstr(fragment));
  };
  const TlsFitOptions defaults;
  MapElementPoints good(3, 2);
  good << 0.0, 0.0, 1.0, 0.5, 2.0, 0.0;

  expect_error(MapElementPoints(0, 2), defaults, "at least 2 points, got 0");
  expect_error(MapElementPoints::Zero(1, 2), defaults, "at least 2 points, got 1");
  MapElementPoints with_nan = good;
  with_nan(2, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_error(with_nan, defaults, "point 2");
  MapElementPoints with_inf = good;
  with_inf(1, 0) = std::numeric_limits<double>::infinity();
  expect_error(with_inf, defaults, "point 1");
  MapElementPoints coincident(4, 2);
  coincident.rowwise() = Eigen::RowVector2d(3.0, 4.0);
  expect_error(coincident, defaults, "positive length");
  MapElementPoints huge(2, 2);
  huge << -1e308, 0.0, 1e308, 0.0;  // the chord length overflows
  expect_error(huge, defaults, "positive length");

  TlsFitOptions options;
  options.degree = 0;
  expect_error(good, options, "degree 0");
  options.degree = kMaxBernsteinDegree + 1;
  expect_error(good, options, "degree 31");
  options = defaults;
  options.max_iterations = -1;
  expect_error(good, options, "max_iterations");
  options = defaults;
  options.residual_tolerance = std::numeric_limits<double>::quiet_NaN();
  expect_error(good, options, "residual_tolerance");
  options = defaults;
  options.max_step_halvings = 53;
  expect_error(good, options, "max_step_halvings");

  absl::StatusOr<TlsFitResult> chord = FitChordLengthLeastSquares(good, -2);
  ASSERT_FALSE(chord.ok());
  EXPECT_THAT(chord.status().message(), HasSubstr("degree -2"));
}

TEST(TlsFitTest, DuplicatePointsGiveFiniteFits) {
  // A curved polyline with repeated points at the start, in the middle and at the end.
  const MapElementPoints curve = SampleCurve(SCurve(), CosineTaus(20));
  MapElementPoints points(23, 2);
  points << curve.row(0), curve.topRows(10), curve.row(9), curve.bottomRows(10), curve.row(19);
  absl::StatusOr<TlsFitResult> tls = FitTotalLeastSquares(points);
  ASSERT_TRUE(tls.ok()) << tls.status();
  EXPECT_TRUE(tls->curve.control_points().allFinite());
  EXPECT_TRUE(tls->taus.allFinite());
  EXPECT_TRUE(std::isfinite(tls->residual));
  absl::StatusOr<TlsFitResult> chord = FitChordLengthLeastSquares(points);
  ASSERT_TRUE(chord.ok()) << chord.status();
  EXPECT_LT(tls->residual, chord->residual);

  // Five points but only three distinct ones: the parabola through them.
  MapElementPoints few(5, 2);
  few << 0.0, 0.0, 0.0, 0.0, 3.0, 4.0, 3.0, 4.0, 10.0, 4.0;
  absl::StatusOr<TlsFitResult> parabola = FitTotalLeastSquares(few);
  ASSERT_TRUE(parabola.ok()) << parabola.status();
  EXPECT_TRUE(parabola->curve.control_points().allFinite());
  EXPECT_LT((parabola->curve.Position(5.0) - Eigen::Vector2d(3.0, 4.0)).norm(), 1e-9);
  EXPECT_LT(parabola->average_fit_error, 1e-9);
  const ControlPoints& w = parabola->curve.control_points();
  EXPECT_LT((w.row(3) - 3.0 * w.row(2) + 3.0 * w.row(1) - w.row(0)).norm(), 1e-9);

  // A straight line with a repeated point stays exact.
  MapElementPoints line(6, 2);
  line << 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 5.0, 5.0, 6.0, 6.0;
  absl::StatusOr<TlsFitResult> straight = FitTotalLeastSquares(line);
  ASSERT_TRUE(straight.ok()) << straight.status();
  EXPECT_LT(straight->average_fit_error, 1e-9);
}

}  // namespace
}  // namespace trajbench::poly
