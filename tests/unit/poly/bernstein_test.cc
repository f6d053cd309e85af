#include "datasets/poly/bernstein.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "datasets/poly/bernstein_curve.h"

namespace trajbench::poly {
namespace {

TEST(BinomialTest, KnownValues) {
  EXPECT_EQ(Binomial(5, 0), 1);
  EXPECT_EQ(Binomial(5, 2), 10);
  EXPECT_EQ(Binomial(6, 3), 20);
  EXPECT_EQ(Binomial(30, 15), 155117520);
  EXPECT_EQ(Binomial(4, 5), 0);
  EXPECT_EQ(Binomial(4, -1), 0);
}

TEST(BernsteinBasisTest, PartitionOfUnityAndNonNegative) {
  for (int degree = 0; degree <= 12; ++degree) {
    for (double tau : {0.0, 0.1, 0.25, 0.5, 0.77, 1.0}) {
      const Eigen::VectorXd phi = BernsteinBasis(degree, tau);
      ASSERT_EQ(phi.size(), degree + 1);
      EXPECT_NEAR(phi.sum(), 1.0, 1e-12) << "degree " << degree << " tau " << tau;
      EXPECT_GE(phi.minCoeff(), 0.0);
    }
  }
}

TEST(BernsteinBasisTest, QuadraticByHand) {
  // phi = ((1 - t)^2, 2 t (1 - t), t^2) at t = 0.25: (0.5625, 0.375, 0.0625).
  const Eigen::VectorXd phi = BernsteinBasis(2, 0.25);
  EXPECT_DOUBLE_EQ(phi(0), 0.5625);
  EXPECT_DOUBLE_EQ(phi(1), 0.375);
  EXPECT_DOUBLE_EQ(phi(2), 0.0625);
}

TEST(BernsteinBasisTest, EndpointInterpolation) {
  ControlPoints w(5, 2);
  w << 1, 2, -3, 4, 5, -6, 7, 8, 9, -10;
  const BernsteinCurve curve(w, 0.0, 1.0);
  EXPECT_TRUE(curve.Position(0.0).isApprox(Eigen::Vector2d(1, 2)));
  EXPECT_TRUE(curve.Position(1.0).isApprox(Eigen::Vector2d(9, -10)));
}

TEST(MonomialToBernsteinTest, QuadraticByHand) {
  // phi_0 = 1 - 2t + t^2, phi_1 = 2t - 2t^2, phi_2 = t^2 (columns: basis, rows: powers).
  Eigen::Matrix3d expected;
  expected << 1, 0, 0, -2, 2, 0, 1, -2, 1;
  EXPECT_TRUE(MonomialToBernstein(2).isApprox(expected));
}

TEST(BernsteinDerivativeTest, LinearByHand) {
  // c = w0 (1 - t) + w1 t has c' = w1 - w0 everywhere: both derivative control points are w1 - w0.
  Eigen::Matrix2d expected;
  expected << -1, 1, -1, 1;
  EXPECT_TRUE(BernsteinDerivative(1).isApprox(expected));
}

TEST(BernsteinDerivativeTest, CubicMatchesAnalyticDerivative) {
  ControlPoints w(4, 2);
  w << 0, 0, 1, 3, 4, 3, 6, -1;
  for (double tau : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    // c'(t) = 3 [(1 - t)^2 (P1 - P0) + 2 (1 - t) t (P2 - P1) + t^2 (P3 - P2)].
    const double u = 1.0 - tau;
    const Eigen::Vector2d analytic =
        3.0 * (u * u * (w.row(1) - w.row(0)) + 2.0 * u * tau * (w.row(2) - w.row(1)) +
               tau * tau * (w.row(3) - w.row(2)))
                  .transpose();
    // c''(t) = 6 [(1 - t) (P2 - 2 P1 + P0) + t (P3 - 2 P2 + P1)].
    const Eigen::Vector2d analytic_second = 6.0 * (u * (w.row(2) - 2 * w.row(1) + w.row(0)) +
                                                   tau * (w.row(3) - 2 * w.row(2) + w.row(1)))
                                                      .transpose();
    const Eigen::Vector2d first = w.transpose() * BernsteinBasisDerivative(3, tau, 1);
    const Eigen::Vector2d second = w.transpose() * BernsteinBasisDerivative(3, tau, 2);
    EXPECT_NEAR((first - analytic).norm(), 0.0, 1e-12) << "tau " << tau;
    EXPECT_NEAR((second - analytic_second).norm(), 0.0, 1e-12) << "tau " << tau;
  }
}

TEST(BernsteinDerivativeTest, MatchesFiniteDifferences) {
  for (int degree : {2, 5, 6, 9}) {
    Eigen::MatrixXd w(degree + 1, 2);
    for (int n = 0; n <= degree; ++n) w.row(n) << std::sin(1.3 * n), std::cos(0.7 * n) * n;
    const double h = 1e-6;
    for (double tau : {0.1, 0.37, 0.5, 0.8}) {
      const Eigen::Vector2d numeric =
          w.transpose() * (BernsteinBasis(degree, tau + h) - BernsteinBasis(degree, tau - h)) /
          (2 * h);
      const Eigen::Vector2d basis_derivative =
          w.transpose() * BernsteinBasisDerivative(degree, tau, 1);
      EXPECT_NEAR((numeric - basis_derivative).norm(), 0.0, 1e-6) << "degree " << degree;
      // phi'^T w = phi^T (D_B w): the derivative curve's control points are D_B w.
      const Eigen::Vector2d via_control_points =
          (BernsteinDerivative(degree) * w).transpose() * BernsteinBasis(degree, tau);
      EXPECT_NEAR((numeric - via_control_points).norm(), 0.0, 1e-6) << "degree " << degree;
    }
  }
}

TEST(BernsteinMatrixTest, RowsAreBasisVectors) {
  Eigen::VectorXd taus(3);
  taus << 0.0, 0.5, 1.0;
  const Eigen::MatrixXd rows = BernsteinBasisMatrix(3, taus);
  ASSERT_EQ(rows.rows(), 3);
  ASSERT_EQ(rows.cols(), 4);
  // At tau = 0.5 every cubic basis is C(3, n) / 8.
  EXPECT_TRUE(rows.row(1).isApprox(Eigen::RowVector4d(1, 3, 3, 1) / 8.0));
  EXPECT_TRUE(rows.row(2).isApprox(Eigen::RowVector4d(0, 0, 0, 1)));
  const Eigen::MatrixXd derivative_rows = BernsteinBasisDerivativeMatrix(3, taus, 1);
  // phi'(0) of a cubic: (-3, 3, 0, 0).
  EXPECT_TRUE(derivative_rows.row(0).isApprox(Eigen::RowVector4d(-3, 3, 0, 0)));
}

TEST(DegreeElevationTest, LeavesCurveUnchanged) {
  ControlPoints w(4, 2);
  w << 0, 0, 2, 5, 6, -1, 9, 4;
  const BernsteinCurve curve(w, 1.0, 3.0);
  BernsteinCurve elevated = curve.Elevated();
  ASSERT_EQ(elevated.degree(), 4);
  for (int i = 0; i < 3; ++i) elevated = elevated.Elevated();
  ASSERT_EQ(elevated.degree(), 7);
  for (double t = 1.0; t <= 3.0; t += 0.125) {
    EXPECT_NEAR((curve.Position(t) - elevated.Position(t)).norm(), 0.0, 1e-12) << "t " << t;
    EXPECT_NEAR((curve.Velocity(t) - elevated.Velocity(t)).norm(), 0.0, 1e-10) << "t " << t;
  }
}

TEST(BernsteinCurveTest, ChainRuleOverTimeInterval) {
  // x(t) = (t - 2)^2 over [2, 6]: with tau = (t - 2) / 4, x = 16 tau^2, control points 0, 0, 16.
  // y(t) = 3 (t - 2): y = 12 tau, control points 0, 6, 12.
  ControlPoints w(3, 2);
  w << 0, 0, 0, 6, 16, 12;
  const BernsteinCurve curve(w, 2.0, 6.0);
  for (double t : {2.0, 3.0, 4.5, 6.0}) {
    EXPECT_NEAR(curve.Position(t).x(), (t - 2) * (t - 2), 1e-12);
    EXPECT_NEAR(curve.Position(t).y(), 3 * (t - 2), 1e-12);
    EXPECT_NEAR(curve.Velocity(t).x(), 2 * (t - 2), 1e-12);
    EXPECT_NEAR(curve.Velocity(t).y(), 3.0, 1e-12);
    EXPECT_NEAR(curve.Acceleration(t).x(), 2.0, 1e-12);
    EXPECT_NEAR(curve.Acceleration(t).y(), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace trajbench::poly
