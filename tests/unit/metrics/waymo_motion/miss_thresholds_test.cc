#include "server/metrics/waymo_motion/miss_thresholds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace trajbench::metrics {
namespace {

scene::RawState Truth(double x, double y, double heading) {
  scene::RawState state;
  state.valid = true;
  state.x = x;
  state.y = y;
  state.heading = heading;
  return state;
}

const MotionMeasurementStep kThreeSeconds{5, 1.0, 2.0, "3s"};

// Challenge config: 0.5 below 1.4 m/s, 1.0 above 11 m/s, linear between:
// 6.2 m/s -> 0.5 + 0.5 * (6.2 - 1.4) / 9.6 = 0.75; 3.8 m/s -> 0.5 + 0.5 * 2.4 / 9.6 = 0.625.
TEST(SpeedScaleFactorTest, ChallengeInterpolation) {
  const MotionMetricsConfig config;
  EXPECT_DOUBLE_EQ(SpeedScaleFactor(config, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(SpeedScaleFactor(config, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(SpeedScaleFactor(config, 1.4), 0.5);
  EXPECT_DOUBLE_EQ(SpeedScaleFactor(config, 3.8), 0.625);
  EXPECT_DOUBLE_EQ(SpeedScaleFactor(config, 6.2), 0.75);
  EXPECT_DOUBLE_EQ(SpeedScaleFactor(config, 11.0), 1.0);
  EXPECT_DOUBLE_EQ(SpeedScaleFactor(config, 30.0), 1.0);
}

// Truth heading pi/2 at the origin: a world offset (1, 2) is 2 m along +y and 1 m to the right.
TEST(ErrorInHeadingFrameTest, RotatesIntoTruthHeading) {
  const HeadingFrameError error =
      ErrorInHeadingFrame(Eigen::Vector2d(1, 2), Truth(0, 0, std::numbers::pi / 2));
  EXPECT_NEAR(error.longitudinal, 2.0, 1e-12);
  EXPECT_NEAR(error.lateral, -1.0, 1e-12);
}

// The same world error (0, 1.5): heading 0 -> lateral 1.5 > 1 (miss); heading pi/2 ->
// longitudinal 1.5 <= 2 (hit).
TEST(IsHitTest, HeadingDecidesWhichThresholdApplies) {
  const Eigen::Vector2d predicted(0, 1.5);
  EXPECT_FALSE(IsHit(ErrorInHeadingFrame(predicted, Truth(0, 0, 0)), kThreeSeconds, 1.0));
  EXPECT_TRUE(
      IsHit(ErrorInHeadingFrame(predicted, Truth(0, 0, std::numbers::pi / 2)), kThreeSeconds, 1.0));
}

// Reference cases (truth (10, 10) heading pi/4): (11.414, 11.414) is 1.414 * sqrt(2) = 1.99969 m
// along the heading (hit at 2 m); (11.415, 11.415) is 2.00111 m (miss).
TEST(IsHitTest, LongitudinalThreshold) {
  const scene::RawState truth = Truth(10, 10, std::numbers::pi / 4);
  EXPECT_TRUE(IsHit(ErrorInHeadingFrame({11.414, 11.414}, truth), kThreeSeconds, 1.0));
  EXPECT_FALSE(IsHit(ErrorInHeadingFrame({11.415, 11.415}, truth), kThreeSeconds, 1.0));
}

// Lateral error 0.75 m against 1 m: hit at scale 1; at scale 0.75 (6.2 m/s) the threshold is
// 0.75 m, still a hit (exactly at it); at 0.5 (standing still) 0.5 m, a miss.
TEST(IsHitTest, SpeedScaleShrinksThresholds) {
  const MotionMetricsConfig config;
  const HeadingFrameError error = ErrorInHeadingFrame({0, 0.75}, Truth(0, 0, 0));
  EXPECT_TRUE(IsHit(error, kThreeSeconds, SpeedScaleFactor(config, 20.0)));
  EXPECT_TRUE(IsHit(error, kThreeSeconds, SpeedScaleFactor(config, 6.2)));
  EXPECT_FALSE(IsHit(error, kThreeSeconds, SpeedScaleFactor(config, 6.1)));
  EXPECT_FALSE(IsHit(error, kThreeSeconds, SpeedScaleFactor(config, 0.0)));
}

}  // namespace
}  // namespace trajbench::metrics
