#include "datasets/poly/outlier_filter.h"

#include <algorithm>
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace trajbench::poly {
namespace {

bool IsValid(std::span<const bool> valid, std::size_t step) { return valid.empty() || valid[step]; }

absl::Status ValidateRange(const char* name, const AccelerationRange& range) {
  if (!std::isfinite(range.min) || !std::isfinite(range.max) || range.min > range.max) {
    return absl::InvalidArgumentError(absl::StrCat("options.", name, ": [", range.min, ", ",
                                                   range.max, "] is not a finite range"));
  }
  return absl::OkStatus();
}

absl::Status ValidateOptions(const OutlierFilterOptions& options) {
  const auto non_negative = [](const char* name, double value) -> absl::Status {
    if (std::isfinite(value) && value >= 0.0) return absl::OkStatus();
    return absl::InvalidArgumentError(
        absl::StrCat("options.", name, " is ", value, "; it must be finite and non-negative"));
  };
  if (absl::Status s = non_negative("static_max_length", options.static_max_length); !s.ok()) {
    return s;
  }
  if (absl::Status s = non_negative("max_position_deviation", options.max_position_deviation);
      !s.ok()) {
    return s;
  }
  if (absl::Status s =
          non_negative("min_speed_for_acceleration", options.min_speed_for_acceleration);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = ValidateRange("vehicle", options.vehicle); !s.ok()) return s;
  if (absl::Status s = ValidateRange("cyclist", options.cyclist); !s.ok()) return s;
  return ValidateRange("pedestrian", options.pedestrian);
}

}  // namespace

std::string_view OutlierReasonName(OutlierReason reason) {
  switch (reason) {
    case OutlierReason::kNone:
      return "none";
    case OutlierReason::kTiming:
      return "timing";
    case OutlierReason::kStatic:
      return "static";
    case OutlierReason::kRtsDeviation:
      return "rts_deviation";
    case OutlierReason::kRtsAcceleration:
      return "rts_acceleration";
  }
  return "unknown";
}

std::optional<AccelerationRange> LongitudinalAccelerationRange(
    scene::AgentType type, const OutlierFilterOptions& options) {
  switch (type) {
    case scene::AgentType::kVehicle:
    case scene::AgentType::kBus:
    case scene::AgentType::kMotorcyclist:
      return options.vehicle;
    case scene::AgentType::kCyclist:
      return options.cyclist;
    case scene::AgentType::kPedestrian:
      return options.pedestrian;
    case scene::AgentType::kOther:
    case scene::AgentType::kUnknown:
    case scene::AgentType::kStatic:
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<double> LongitudinalAcceleration(const RtsState& state, double min_speed) {
  const Eigen::Vector2d velocity = state.segment<2>(2);
  const double speed = velocity.norm();
  if (!(speed >= min_speed) || speed == 0.0) return std::nullopt;
  return state.segment<2>(4).dot(velocity) / speed;
}

double SpatialLength(std::span<const Eigen::Vector2d> positions, std::span<const bool> valid) {
  double length = 0.0;
  const Eigen::Vector2d* previous = nullptr;
  for (std::size_t step = 0; step < positions.size(); ++step) {
    if (!IsValid(valid, step)) continue;
    if (previous != nullptr) length += (positions[step] - *previous).norm();
    previous = &positions[step];
  }
  return length;
}

absl::StatusOr<TimingWindow> SelectTimingWindow(std::span<const double> timestamps,
                                                std::size_t start_step, double target_duration,
                                                const OutlierFilterOptions& options) {
  if (!std::isfinite(target_duration) || !(target_duration > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("target duration ", target_duration, " s must be finite and positive"));
  }
  if (!std::isfinite(options.nominal_sampling_period) || !(options.nominal_sampling_period > 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat("options.nominal_sampling_period is ",
                                                   options.nominal_sampling_period,
                                                   "; it must be finite and positive"));
  }
  if (!std::isfinite(options.timing_tolerance) || options.timing_tolerance < 0.0) {
    return absl::InvalidArgumentError(absl::StrCat("options.timing_tolerance is ",
                                                   options.timing_tolerance,
                                                   "; it must be finite and non-negative"));
  }
  if (start_step >= timestamps.size()) {
    return absl::OutOfRangeError(absl::StrCat("start step ", start_step, " is outside the ",
                                              timestamps.size(), " steps of the track"));
  }
  if (absl::Status status = ValidateTimestamps(timestamps); !status.ok()) return status;
  // Kept in double: a huge target duration must not overflow an integer.
  const double nominal_samples = std::round(target_duration / options.nominal_sampling_period) + 1;
  const double available = static_cast<double>(timestamps.size() - start_step);
  TimingWindow window;
  window.begin = start_step;
  window.end = start_step + static_cast<std::size_t>(std::min(nominal_samples, available));
  window.duration = timestamps[window.end - 1] - timestamps[start_step];
  window.is_outlier = !(window.duration >= target_duration - options.timing_tolerance &&
                        window.duration < target_duration + options.timing_tolerance);
  return window;
}

absl::StatusOr<OutlierVerdict> ClassifySegment(const RtsObservations& segment,
                                               const OutlierAgent& agent,
                                               const OutlierFilterOptions& options) {
  if (absl::Status status = ValidateOptions(options); !status.ok()) return status;
  if (absl::Status status = ValidateRtsObservations(segment); !status.ok()) return status;

  OutlierVerdict verdict;
  const double length = SpatialLength(segment.positions, segment.valid);
  if (length <= options.static_max_length) {
    verdict.reason = OutlierReason::kStatic;
    verdict.value = length;
    return verdict;
  }

  const absl::StatusOr<RtsSmoothedTrack> smoothed =
      RtsSmooth(segment, RtsObservationNoise(agent.dataset, agent.is_ego));
  if (!smoothed.ok()) return smoothed.status();

  std::size_t last_valid = smoothed->first_step;
  for (std::size_t step = smoothed->first_step; step < segment.positions.size(); ++step) {
    if (!IsValid(segment.valid, step)) continue;
    last_valid = step;
    const double deviation = (smoothed->states[step].head<2>() - segment.positions[step]).norm();
    if (deviation > options.max_position_deviation) {
      verdict.reason = OutlierReason::kRtsDeviation;
      verdict.step = step;
      verdict.value = deviation;
      return verdict;
    }
  }

  const std::optional<AccelerationRange> range = LongitudinalAccelerationRange(agent.type, options);
  if (!range.has_value()) return verdict;
  for (std::size_t step = smoothed->first_step; step <= last_valid; ++step) {
    const std::optional<double> acceleration =
        LongitudinalAcceleration(smoothed->states[step], options.min_speed_for_acceleration);
    if (acceleration.has_value() && (*acceleration < range->min || *acceleration > range->max)) {
      verdict.reason = OutlierReason::kRtsAcceleration;
      verdict.step = step;
      verdict.value = *acceleration;
      return verdict;
    }
  }
  return verdict;
}

absl::StatusOr<OutlierVerdict> ClassifyTrajectory(const RtsObservations& track,
                                                  const OutlierAgent& agent, std::size_t start_step,
                                                  double target_duration,
                                                  const OutlierFilterOptions& options) {
  if (absl::Status status = ValidateRtsObservations(track); !status.ok()) return status;
  const absl::StatusOr<TimingWindow> window =
      SelectTimingWindow(track.timestamps, start_step, target_duration, options);
  if (!window.ok()) return window.status();
  if (window->is_outlier) {
    OutlierVerdict verdict;
    verdict.reason = OutlierReason::kTiming;
    verdict.value = window->duration;
    return verdict;
  }
  const std::size_t count = window->end - window->begin;
  RtsObservations segment;
  segment.timestamps = track.timestamps.subspan(window->begin, count);
  segment.positions = track.positions.subspan(window->begin, count);
  if (!track.velocities.empty())
    segment.velocities = track.velocities.subspan(window->begin, count);
  if (!track.valid.empty()) segment.valid = track.valid.subspan(window->begin, count);
  absl::StatusOr<OutlierVerdict> verdict = ClassifySegment(segment, agent, options);
  if (verdict.ok() && verdict->step.has_value()) *verdict->step += window->begin;
  return verdict;
}

}  // namespace trajbench::poly
