// Trajectory outlier classification before the empirical Bayes analysis (thesis 3.5).
//
// A trajectory of target duration T' is rejected, checks in this order (the first that applies
// is reported):
// - timing: its measured duration is outside [T' - 0.5, T' + 0.5) s. The segment is the nominal
//   number of samples of a T'-second trajectory (T' / 0.1 s + 1 at 10 Hz) from its start step,
//   or fewer if the track ends earlier; its duration is the time from the first to the last of
//   them. This reads the thesis' "samples within [T' - 0.5, T' + 0.5)" the way its public code
//   applies it (a fixed sample count whose time span is checked), which is also what makes the
//   A1 "5 s" trajectories of 4.81 s to 25.64 s timing outliers. Timestamps alone decide it, so
//   invalid (unobserved) steps do not make a timing outlier.
// - static: the spatial length, the summed distance between consecutive valid observed positions,
//   is <= 0.5 m (the public code uses the start-to-end displacement instead; the thesis says
//   length). A segment with fewer than two valid steps has length 0.
// - rts_deviation: at some valid step the RTS-smoothed position (RtsSmooth, thesis R of the
//   dataset and ego flag, q = 1) is more than 2 m from the observed one.
// - rts_acceleration: at some step between the first and the last valid one (trailing predicted
//   steps are not judged) the smoothed longitudinal acceleration a . v / |v| leaves the range of
//   the agent type. Where the smoothed speed is below min_speed_for_acceleration the direction of
//   travel, and so the projection, is dominated by noise (a braking agent that comes to rest
//   would flip sign); such steps are not judged.
// Acceleration ranges: vehicle [-10, 6], cyclist [-4, 2], pedestrian [-3, 2] m/s^2 (thesis);
// bus and motorcyclist get the vehicle range (motorised road vehicles; the thesis has no range of
// its own for them); other, unknown and static agents get no acceleration check (no physical
// model), only the deviation check.
#ifndef TRAJBENCH_DATASETS_POLY_OUTLIER_FILTER_H_
#define TRAJBENCH_DATASETS_POLY_OUTLIER_FILTER_H_

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "absl/status/statusor.h"
#include "datasets/poly/rts_smoother.h"
#include "datasets/scene/agent_type.h"
#include "datasets/scene/dataset_id.h"

namespace trajbench::poly {

enum class OutlierReason {
  kNone,
  kTiming,
  kStatic,
  kRtsDeviation,
  kRtsAcceleration,
};

// "none", "timing", "static", "rts_deviation", "rts_acceleration"; stable (files, JSON).
std::string_view OutlierReasonName(OutlierReason reason);

struct AccelerationRange {
  double min;  // m/s^2, the strongest plausible deceleration (negative)
  double max;  // m/s^2
};

// Thresholds; the defaults are the thesis' values (min_speed_for_acceleration is ours).
struct OutlierFilterOptions {
  double nominal_sampling_period = 0.1;     // s (10 Hz)
  double timing_tolerance = 0.5;            // s: the window is [T' - tol, T' + tol)
  double static_max_length = 0.5;           // m: static when length <= this
  double max_position_deviation = 2.0;      // m: outlier when deviation > this
  double min_speed_for_acceleration = 0.5;  // m/s
  AccelerationRange vehicle{-10.0, 6.0};
  AccelerationRange cyclist{-4.0, 2.0};
  AccelerationRange pedestrian{-3.0, 2.0};
};

// Who the track belongs to: selects R and the acceleration range.
struct OutlierAgent {
  scene::DatasetId dataset = scene::DatasetId::kArgoverse2;
  scene::AgentType type = scene::AgentType::kVehicle;
  bool is_ego = false;
};

// The samples [begin, end) of the segment that starts at begin, and its timing verdict.
struct TimingWindow {
  std::size_t begin = 0;
  std::size_t end = 0;
  double duration = 0.0;  // s, timestamps[end - 1] - timestamps[begin]
  bool is_outlier = false;
};

struct OutlierVerdict {
  OutlierReason reason = OutlierReason::kNone;
  // The offending step (index into the classified track) for the RTS reasons, else nullopt.
  std::optional<std::size_t> step;
  // The quantity that decided: duration [s] (timing), length [m] (static), deviation [m]
  // (rts_deviation), longitudinal acceleration [m/s^2] (rts_acceleration); 0 for none.
  double value = 0.0;
};

// The acceleration range of a type under the rules above; nullopt when it is not checked.
std::optional<AccelerationRange> LongitudinalAccelerationRange(scene::AgentType type,
                                                               const OutlierFilterOptions& options);

// a . v / |v| of a smoothed state; nullopt when |v| < min_speed.
std::optional<double> LongitudinalAcceleration(const RtsState& state, double min_speed);

// Summed distance between consecutive valid positions (valid empty: all valid). The spans must
// have equal lengths unless valid is empty.
double SpatialLength(std::span<const Eigen::Vector2d> positions, std::span<const bool> valid);

// The segment of target_duration seconds starting at start_step. InvalidArgument for non-finite or
// non-increasing timestamps, a target duration or sampling period that is not finite and positive;
// OutOfRange when start_step is not a step of the track.
absl::StatusOr<TimingWindow> SelectTimingWindow(std::span<const double> timestamps,
                                                std::size_t start_step, double target_duration,
                                                const OutlierFilterOptions& options = {});

// The static and RTS checks on a segment already cut to its target duration. Errors as
// ValidateRtsObservations and RtsSmooth (a segment without valid steps is static, not an error).
absl::StatusOr<OutlierVerdict> ClassifySegment(const RtsObservations& segment,
                                               const OutlierAgent& agent,
                                               const OutlierFilterOptions& options = {});

// All checks: SelectTimingWindow on the track, then ClassifySegment on the selected samples.
// Verdict steps index the whole track. The whole track must satisfy ValidateRtsObservations.
absl::StatusOr<OutlierVerdict> ClassifyTrajectory(const RtsObservations& track,
                                                  const OutlierAgent& agent, std::size_t start_step,
                                                  double target_duration,
                                                  const OutlierFilterOptions& options = {});

}  // namespace trajbench::poly

#endif  // TRAJBENCH_DATASETS_POLY_OUTLIER_FILTER_H_
