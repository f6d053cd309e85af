#include "datasets/poly/fit_error.h"

#include <gtest/gtest.h>

namespace trajbench::poly {
namespace {

TEST(FitErrorTest, SplitsAlongAndAcrossTheDirectionOfMotion) {
  // A straight curve along +x from (0, 0) to (10, 0) over [0, 10] s.
  ControlPoints w(2, 2);
  w << 0, 0, 10, 0;
  const BernsteinCurve curve(w, 0.0, 10.0);
  Eigen::VectorXd t(2);
  t << 2.0, 5.0;
  Eigen::Matrix<double, Eigen::Dynamic, 2> points(2, 2);
  points << 5.0, 4.0,  // curve at (2, 0): error (3, 4), distance 5
      5.0, -1.0;       // curve at (5, 0): error (0, -1), distance 1
  const FitError error = ComputeFitError(curve, t, points);
  EXPECT_DOUBLE_EQ(error.mean, 3.0);
  EXPECT_DOUBLE_EQ(error.longitudinal, 1.5);
  EXPECT_DOUBLE_EQ(error.lateral, 2.5);
  EXPECT_DOUBLE_EQ(error.max, 5.0);
}

TEST(FitErrorTest, RotatedMotionAndRestFallback) {
  // Motion along +y: a lateral error is along x.
  ControlPoints w(2, 2);
  w << 1, 1, 1, 5;
  Eigen::VectorXd t(1);
  t << 0.5;
  Eigen::Matrix<double, Eigen::Dynamic, 2> points(1, 2);
  points << 3.0, 3.0;
  const FitError moving = ComputeFitError(BernsteinCurve(w, 0, 1), t, points);
  EXPECT_NEAR(moving.longitudinal, 0.0, 1e-12);
  EXPECT_NEAR(moving.lateral, 2.0, 1e-12);
  // A curve at rest at (1, 1): the error to (3, 3) is (2, 2) and the x axis is longitudinal.
  ControlPoints rest(2, 2);
  rest << 1, 1, 1, 1;
  const FitError still = ComputeFitError(BernsteinCurve(rest, 0, 1), t, points);
  EXPECT_NEAR(still.longitudinal, 2.0, 1e-12);
  EXPECT_NEAR(still.lateral, 2.0, 1e-12);
}

TEST(FitErrorTest, EmptyInputIsZero) {
  const FitError error = ComputeFitError(BernsteinCurve(), Eigen::VectorXd(),
                                         Eigen::Matrix<double, Eigen::Dynamic, 2>());
  EXPECT_EQ(error.mean, 0.0);
  EXPECT_EQ(error.max, 0.0);
}

}  // namespace
}  // namespace trajbench::poly
