// MotionMetricsConfig: the parameters of the WO motion prediction challenge metrics (minADE,
// minFDE, miss rate, overlap rate, mAP, soft mAP), with the challenge values as defaults.
//
// Time bases: the ground truth track has one state per track step (track_steps_per_second); a
// predicted trajectory has PredictionPoints() points at prediction_steps_per_second, point i
// being track step TrackStepOfPoint(i) = current_step + (i + 1) * ratio, ratio =
// track_steps_per_second / prediction_steps_per_second (challenge: points at steps 15, 20, ...,
// 90). A measurement step names a point index (challenge: 5 = 3 s, 9 = 5 s, 15 = 8 s) with the
// lateral / longitudinal miss thresholds (metres) at that horizon and the key suffix used in the
// reported metric names ("3s").
//
// Miss thresholds are scaled by the ground truth speed at the current step: speed_scale_lower
// below speed_lower_bound, speed_scale_upper above speed_upper_bound, linear in between.
//
// overlap_uses_current_box_size: the predicted box takes the length / width of the object at the
// current step (true) or at the track step of the predicted point (false). The public reference
// offers both readings; the sizes at future steps may belong to invalid states, so the current
// size is the default here.
//
// ValidateMotionMetricsConfig (InvalidArgument naming the field): positive rates with the track
// rate a multiple of the prediction rate, current_step >= 0, future_steps a positive multiple of
// the ratio, speed_lower_bound < speed_upper_bound, positive scales, max_predictions >= 1, at
// least one measurement step, each step a valid point index with positive thresholds and a
// non-empty label unique among the steps.
#ifndef TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MOTION_METRICS_CONFIG_H_
#define TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MOTION_METRICS_CONFIG_H_

#include <string>
#include <vector>

#include "absl/status/status.h"

namespace trajbench::metrics {

struct MotionMeasurementStep {
  int point_index = 0;
  double lateral_miss_threshold = 0.0;
  double longitudinal_miss_threshold = 0.0;
  std::string label;
};

struct MotionMetricsConfig {
  int track_steps_per_second = 10;
  int prediction_steps_per_second = 2;
  int current_step = 10;
  int future_steps = 80;
  double speed_lower_bound = 1.4;
  double speed_upper_bound = 11.0;
  double speed_scale_lower = 0.5;
  double speed_scale_upper = 1.0;
  int max_predictions = 6;
  bool overlap_uses_current_box_size = true;
  std::vector<MotionMeasurementStep> measurement_steps = {
      {5, 1.0, 2.0, "3s"}, {9, 1.8, 3.6, "5s"}, {15, 3.0, 6.0, "8s"}};

  // Number of points in a predicted trajectory (challenge: 16).
  int PredictionPoints() const;
  // Track step of predicted point `point_index`.
  int TrackStepOfPoint(int point_index) const;
  // Number of states a ground truth track must have: current_step + future_steps + 1.
  int TrackSteps() const;
};

absl::Status ValidateMotionMetricsConfig(const MotionMetricsConfig& config);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MOTION_METRICS_CONFIG_H_
