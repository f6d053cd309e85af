#include "server/metrics/waymo_motion/motion_metrics_config.h"

#include <set>

#include "absl/strings/str_cat.h"

namespace trajbench::metrics {

int MotionMetricsConfig::PredictionPoints() const {
  return future_steps * prediction_steps_per_second / track_steps_per_second;
}

int MotionMetricsConfig::TrackStepOfPoint(int point_index) const {
  return current_step + (point_index + 1) * (track_steps_per_second / prediction_steps_per_second);
}

int MotionMetricsConfig::TrackSteps() const { return current_step + future_steps + 1; }

absl::Status ValidateMotionMetricsConfig(const MotionMetricsConfig& config) {
  if (config.track_steps_per_second <= 0 || config.prediction_steps_per_second <= 0 ||
      config.track_steps_per_second % config.prediction_steps_per_second != 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "motion metrics config: track_steps_per_second (", config.track_steps_per_second,
        ") must be a positive multiple of prediction_steps_per_second (",
        config.prediction_steps_per_second, ")"));
  }
  const int ratio = config.track_steps_per_second / config.prediction_steps_per_second;
  if (config.current_step < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("motion metrics config: current_step ", config.current_step, " < 0"));
  }
  if (config.future_steps <= 0 || config.future_steps % ratio != 0) {
    return absl::InvalidArgumentError(absl::StrCat("motion metrics config: future_steps ",
                                                   config.future_steps,
                                                   " must be a positive multiple of ", ratio));
  }
  if (!(config.speed_lower_bound < config.speed_upper_bound)) {
    return absl::InvalidArgumentError(
        "motion metrics config: speed_lower_bound must be below speed_upper_bound");
  }
  if (!(config.speed_scale_lower > 0.0) || !(config.speed_scale_upper > 0.0)) {
    return absl::InvalidArgumentError("motion metrics config: speed scales must be positive");
  }
  if (config.max_predictions < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("motion metrics config: max_predictions ", config.max_predictions, " < 1"));
  }
  if (config.measurement_steps.empty()) {
    return absl::InvalidArgumentError("motion metrics config: no measurement step");
  }
  std::set<std::string> labels;
  for (size_t i = 0; i < config.measurement_steps.size(); ++i) {
    const MotionMeasurementStep& step = config.measurement_steps[i];
    if (step.point_index < 0 || step.point_index >= config.PredictionPoints()) {
      return absl::InvalidArgumentError(
          absl::StrCat("motion metrics config: measurement step ", i, " point_index ",
                       step.point_index, " outside [0, ", config.PredictionPoints(), ")"));
    }
    if (!(step.lateral_miss_threshold > 0.0) || !(step.longitudinal_miss_threshold > 0.0)) {
      return absl::InvalidArgumentError(absl::StrCat("motion metrics config: measurement step ", i,
                                                     " needs positive miss thresholds"));
    }
    if (step.label.empty() || !labels.insert(step.label).second) {
      return absl::InvalidArgumentError(absl::StrCat("motion metrics config: measurement step ", i,
                                                     " label '", step.label,
                                                     "' is empty or repeated"));
    }
  }
  return absl::OkStatus();
}

}  // namespace trajbench::metrics
