#include "server/metrics/waymo_motion/miss_thresholds.h"

#include <cmath>

namespace trajbench::metrics {

double SpeedScaleFactor(const MotionMetricsConfig& config, double speed) {
  if (speed < config.speed_lower_bound) {
    return config.speed_scale_lower;
  }
  if (speed > config.speed_upper_bound) {
    return config.speed_scale_upper;
  }
  const double fraction =
      (speed - config.speed_lower_bound) / (config.speed_upper_bound - config.speed_lower_bound);
  return config.speed_scale_lower +
         (config.speed_scale_upper - config.speed_scale_lower) * fraction;
}

HeadingFrameError ErrorInHeadingFrame(const Eigen::Vector2d& predicted,
                                      const scene::RawState& truth) {
  const double dx = predicted.x() - truth.x;
  const double dy = predicted.y() - truth.y;
  const double cos_heading = std::cos(truth.heading);
  const double sin_heading = std::sin(truth.heading);
  return {cos_heading * dx + sin_heading * dy, -sin_heading * dx + cos_heading * dy};
}

bool IsHit(const HeadingFrameError& error, const MotionMeasurementStep& step, double scale) {
  return std::abs(error.lateral) / scale <= step.lateral_miss_threshold &&
         std::abs(error.longitudinal) / scale <= step.longitudinal_miss_threshold;
}

}  // namespace trajbench::metrics
