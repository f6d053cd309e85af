#include "datasets/poly/prediction_polynomial.h"

#include <gtest/gtest.h>

#include <cmath>

namespace trajbench::poly {
namespace {

TEST(PredictionCurveTest, RecoversADegreeSixCurveFromItsKinematics) {
  // x(t) = t^6 / 1000 - t^3 / 20 + 2 t + 5, y(t) = 0.3 t^2 - t over [0, 6] s, with t0 = 0.
  auto position = [](double t) {
    return Eigen::Vector2d(std::pow(t, 6) / 1000 - std::pow(t, 3) / 20 + 2 * t + 5,
                           0.3 * t * t - t);
  };
  auto velocity = [](double t) {
    return Eigen::Vector2d(6 * std::pow(t, 5) / 1000 - 3 * t * t / 20 + 2, 0.6 * t - 1);
  };
  auto acceleration = [](double t) {
    return Eigen::Vector2d(30 * std::pow(t, 4) / 1000 - 6 * t / 20, 0.6);
  };
  PredictionAnchors anchors;
  anchors.t0 = 0.0;
  anchors.horizon = 6.0;
  anchors.tracked_position = position(0);
  anchors.middle = {position(3), velocity(3), acceleration(3)};
  anchors.end = {position(6), velocity(6), acceleration(6)};
  absl::StatusOr<BernsteinCurve> curve = PredictionCurve(anchors);
  ASSERT_TRUE(curve.ok()) << curve.status();
  EXPECT_EQ(curve->degree(), 6);
  for (double t = 0.0; t <= 6.0; t += 0.25) {
    EXPECT_NEAR((curve->Position(t) - position(t)).norm(), 0.0, 1e-9) << "t " << t;
    EXPECT_NEAR((curve->Velocity(t) - velocity(t)).norm(), 0.0, 1e-9) << "t " << t;
  }
}

TEST(PredictionCurveTest, ConstantVelocityAnchorsGiveAStraightLine) {
  PredictionAnchors anchors;
  anchors.t0 = 10.0;
  anchors.horizon = 4.1;
  anchors.middle_fraction = 2.0 / 4.1;
  const Eigen::Vector2d p0(1, 2);
  const Eigen::Vector2d v(3, -1);
  anchors.tracked_position = p0;
  anchors.middle = {p0 + 2.0 * v, v, Eigen::Vector2d::Zero()};
  anchors.end = {p0 + 4.1 * v, v, Eigen::Vector2d::Zero()};
  absl::StatusOr<BernsteinCurve> curve = PredictionCurve(anchors);
  ASSERT_TRUE(curve.ok()) << curve.status();
  EXPECT_NEAR((curve->Position(11.0) - (p0 + v)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((curve->Acceleration(12.5)).norm(), 0.0, 1e-9);
  // Control points of a line in Bernstein form are evenly spaced along it.
  for (int n = 0; n <= 6; ++n) {
    const Eigen::Vector2d expected = p0 + 4.1 * v * n / 6.0;
    EXPECT_NEAR((curve->control_points().row(n).transpose() - expected).norm(), 0.0, 1e-9);
  }
}

TEST(PredictionCurveTest, RejectsBadAnchors) {
  PredictionAnchors anchors;
  anchors.horizon = 0.0;
  EXPECT_FALSE(PredictionCurve(anchors).ok());
  anchors.horizon = 6.0;
  anchors.middle_fraction = 1.0;
  EXPECT_FALSE(PredictionCurve(anchors).ok());
  anchors.middle_fraction = 0.5;
  anchors.end.velocity.x() = std::nan("");
  EXPECT_FALSE(PredictionCurve(anchors).ok());
}

}  // namespace
}  // namespace trajbench::poly
