// The miss test of the WO motion metrics: a predicted point is a hit when its error, rotated into
// the ground truth heading at the measurement step, is within the step's lateral and longitudinal
// thresholds scaled by the speed factor of the object.
//
// SpeedScaleFactor: speed_scale_lower for speed < speed_lower_bound, speed_scale_upper for speed >
// speed_upper_bound, linear interpolation between (challenge: 0.5 below 1.4 m/s, 1.0 above
// 11 m/s). The speed is the ground truth |v| at the current step.
// ErrorInHeadingFrame: predicted - truth position expressed in the frame of the truth heading
// (longitudinal along it, lateral to its left).
// IsHit: |lateral| <= scale * lateral threshold and |longitudinal| <= scale * longitudinal
// threshold (the reference divides the error by the scale; a value exactly at the threshold is a
// hit).
#ifndef TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MISS_THRESHOLDS_H_
#define TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MISS_THRESHOLDS_H_

#include <Eigen/Core>

#include "datasets/scene/raw_scene.h"
#include "server/metrics/waymo_motion/motion_metrics_config.h"

namespace trajbench::metrics {

struct HeadingFrameError {
  double longitudinal = 0.0;
  double lateral = 0.0;
};

double SpeedScaleFactor(const MotionMetricsConfig& config, double speed);

HeadingFrameError ErrorInHeadingFrame(const Eigen::Vector2d& predicted,
                                      const scene::RawState& truth);

bool IsHit(const HeadingFrameError& error, const MotionMeasurementStep& step, double scale);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MISS_THRESHOLDS_H_
