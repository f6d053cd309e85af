// ScoreMotionScenario: the WO motion prediction challenge metrics of one scenario, per object to
// predict and per measurement step, before any aggregation (motion_metrics_accumulator.h pools
// them over scenarios).
//
// Inputs: the ground truth as a WO RawScene (91 states per track, current step 10,
// tracks_to_predict) and the single-object predictions of that scenario (motion_submission.h:
// per object up to 6 scored trajectories of 16 points). Only the first config.max_predictions
// trajectories of an object are scored, in the order given (as the reference does).
//
// Per object and measurement step s (point index p, track step TrackStepOfPoint(p)); "valid" means
// the ground truth state at that track step is valid:
// - min_ade: min over the trajectories of the mean 2-D error over the points 0..p whose ground
//   truth is valid; absent when none is.
// - min_fde: min over the trajectories of the 2-D error at point p; absent when p is not valid.
// - miss: no trajectory is a hit at point p (miss_thresholds.h, speed factor from the ground
//   truth speed at the current step); absent when p is not valid.
// - overlap: the trajectory with the highest normalised confidence (the first one on ties) has a
//   box (predicted_box_overlap.h; size per config.overlap_uses_current_box_size) that overlaps,
//   at some point 0..p, the ground truth box of another track valid both at the current step and
//   at that point's track step. Always present.
// - AP samples: when the ground truth is classifiable (trajectory_type.h) and p is valid, one
//   sample (raw confidence, hit) per scored trajectory in decreasing confidence; ap_samples
//   records a hit after the first one as a false positive, soft_ap_samples drops it; the object
//   then counts once as ground truth (counts_as_ground_truth) in bucket
//   TrajectoryBucket(trajectory_type).
//
// Errors (InvalidArgument naming the scenario and, where it applies, the object id, trajectory
// index and point): an invalid config; a truth that fails scene::ValidateRawScene; scenario ids
// that differ; truth.current_step != config.current_step; a track to predict whose state count is
// not config.TrackSteps(); an object predicted twice; a prediction for an object not in
// tracks_to_predict; an object of tracks_to_predict without prediction; an object without
// trajectories; a trajectory whose x or y count is not config.PredictionPoints(); a non-finite
// point or confidence.
#ifndef TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MOTION_SCENARIO_SCORE_H_
#define TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MOTION_SCENARIO_SCORE_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/scene/agent_type.h"
#include "datasets/scene/raw_scene.h"
#include "datasets/waymo/motion_submission.h"
#include "server/metrics/waymo_motion/average_precision.h"
#include "server/metrics/waymo_motion/motion_metrics_config.h"
#include "server/metrics/waymo_motion/trajectory_type.h"

namespace trajbench::metrics {

struct MotionStepScore {
  std::optional<double> min_ade;
  std::optional<double> min_fde;
  std::optional<bool> miss;
  bool overlap = false;
  std::vector<ApSample> ap_samples;
  std::vector<ApSample> soft_ap_samples;
  bool counts_as_ground_truth = false;
};

struct MotionObjectScore {
  int64_t object_id = 0;
  int track_index = 0;
  scene::AgentType agent_type = scene::AgentType::kUnknown;
  // Unbucketed type; nullopt when the ground truth is not classifiable.
  std::optional<TrajectoryType> trajectory_type;
  // One entry per config.measurement_steps, in that order.
  std::vector<MotionStepScore> steps;
};

struct MotionScenarioScore {
  std::string scenario_id;
  // In tracks_to_predict order.
  std::vector<MotionObjectScore> objects;
};

absl::StatusOr<MotionScenarioScore> ScoreMotionScenario(
    const scene::RawScene& truth, const waymo::MotionScenarioPredictions& predictions,
    const MotionMetricsConfig& config);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MOTION_SCENARIO_SCORE_H_
