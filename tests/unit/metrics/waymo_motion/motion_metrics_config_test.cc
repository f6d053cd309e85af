#include "server/metrics/waymo_motion/motion_metrics_config.h"

#include <gtest/gtest.h>

namespace trajbench::metrics {

namespace {

// waymo.md 3 and 5: 16 points at track steps 15, 20, ..., 90 of a 91-step track; measurement
// points 5 / 9 / 15 are 3 / 5 / 8 s after the current step (track steps 40, 60, 90).
TEST(MotionMetricsConfigTest, ChallengeTimeBase) {
  const MotionMetricsConfig config;
  EXPECT_TRUE(ValidateMotionMetricsConfig(config).ok());
  EXPECT_EQ(config.PredictionPoints(), 16);
  EXPECT_EQ(config.TrackSteps(), 91);
  EXPECT_EQ(config.TrackStepOfPoint(0), 15);
  EXPECT_EQ(config.TrackStepOfPoint(15), 90);
  ASSERT_EQ(config.measurement_steps.size(), 3u);
  EXPECT_EQ(config.TrackStepOfPoint(config.measurement_steps[0].point_index), 40);
  EXPECT_EQ(config.TrackStepOfPoint(config.measurement_steps[1].point_index), 60);
  EXPECT_EQ(config.TrackStepOfPoint(config.measurement_steps[2].point_index), 90);
  EXPECT_EQ(config.measurement_steps[1].lateral_miss_threshold, 1.8);
  EXPECT_EQ(config.measurement_steps[1].longitudinal_miss_threshold, 3.6);
}

TEST(MotionMetricsConfigTest, RejectsInconsistentValues) {
  MotionMetricsConfig rates;
  rates.prediction_steps_per_second = 3;
  EXPECT_EQ(ValidateMotionMetricsConfig(rates).code(), absl::StatusCode::kInvalidArgument);

  MotionMetricsConfig point;
  point.measurement_steps[2].point_index = 16;
  EXPECT_EQ(ValidateMotionMetricsConfig(point).code(), absl::StatusCode::kInvalidArgument);

  MotionMetricsConfig labels;
  labels.measurement_steps[1].label = "3s";
  EXPECT_EQ(ValidateMotionMetricsConfig(labels).code(), absl::StatusCode::kInvalidArgument);

  MotionMetricsConfig speeds;
  speeds.speed_lower_bound = 11.0;
  EXPECT_EQ(ValidateMotionMetricsConfig(speeds).code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace trajbench::metrics
