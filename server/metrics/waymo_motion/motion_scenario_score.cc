#include "server/metrics/waymo_motion/motion_scenario_score.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "absl/strings/str_cat.h"
#include "datasets/scene/oriented_box.h"
#include "datasets/scene/status_macros.h"
#include "server/metrics/waymo_motion/miss_thresholds.h"
#include "server/metrics/waymo_motion/predicted_box_overlap.h"

namespace trajbench::metrics {
namespace {

using Points = std::vector<Eigen::Vector2d>;

struct ScoredPoints {
  double confidence = 0.0;
  Points points;
};

std::string ObjectWhere(const std::string& scenario_id, int64_t object_id) {
  return absl::StrCat("scenario '", scenario_id, "' object ", object_id);
}

// The first config.max_predictions trajectories of `object`, checked and widened to double.
absl::StatusOr<std::vector<ScoredPoints>> CheckedTrajectories(
    const waymo::MotionObjectPrediction& object, const std::string& scenario_id,
    const MotionMetricsConfig& config) {
  const std::string where = ObjectWhere(scenario_id, object.object_id);
  if (object.trajectories.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(where, ": no trajectory"));
  }
  const size_t expected_points = static_cast<size_t>(config.PredictionPoints());
  const size_t kept =
      std::min(object.trajectories.size(), static_cast<size_t>(config.max_predictions));
  std::vector<ScoredPoints> result;
  result.reserve(kept);
  for (size_t t = 0; t < object.trajectories.size(); ++t) {
    const waymo::MotionScoredTrajectory& trajectory = object.trajectories[t];
    if (trajectory.x.size() != expected_points || trajectory.y.size() != expected_points) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, " trajectory ", t, ": ", trajectory.x.size(), " x and ",
                       trajectory.y.size(), " y values, expected ", expected_points, " points"));
    }
    if (!std::isfinite(trajectory.confidence)) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, " trajectory ", t, ": confidence is not finite"));
    }
    ScoredPoints scored{trajectory.confidence, {}};
    scored.points.reserve(expected_points);
    for (size_t i = 0; i < expected_points; ++i) {
      if (!std::isfinite(trajectory.x[i]) || !std::isfinite(trajectory.y[i])) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, " trajectory ", t, " point ", i, ": x or y is not finite"));
      }
      scored.points.emplace_back(trajectory.x[i], trajectory.y[i]);
    }
    if (t < kept) {
      result.push_back(std::move(scored));
    }
  }
  return result;
}

double PointError(const Eigen::Vector2d& point, const scene::RawState& truth) {
  return std::hypot(point.x() - truth.x, point.y() - truth.y);
}

std::optional<double> MeanError(const Points& points, const scene::RawTrack& track,
                                const MotionMetricsConfig& config, int last_point) {
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i <= last_point; ++i) {
    const scene::RawState& truth = track.states[config.TrackStepOfPoint(i)];
    if (truth.valid) {
      sum += PointError(points[i], truth);
      ++count;
    }
  }
  if (count == 0) {
    return std::nullopt;
  }
  return sum / count;
}

// Index of the highest confidence after normalising by the sum (uniform when the sum is 0), the
// first one on ties, as the reference picks the trajectory it tests for overlap.
int MostConfidentIndex(const std::vector<ScoredPoints>& trajectories) {
  double sum = 0.0;
  for (const ScoredPoints& t : trajectories) {
    sum += t.confidence;
  }
  if (sum == 0.0) {
    return 0;
  }
  int best = 0;
  for (int i = 1; i < static_cast<int>(trajectories.size()); ++i) {
    if (trajectories[i].confidence / sum > trajectories[best].confidence / sum) {
      best = i;
    }
  }
  return best;
}

scene::OrientedBox StateBox(const scene::RawState& state) {
  return scene::OrientedBox{Eigen::Vector2d(state.x, state.y), state.heading, state.length,
                            state.width, state.height};
}

bool OverlapsOthers(const Points& points, int object_track_index, const scene::RawScene& truth,
                    const MotionMetricsConfig& config, int last_point) {
  const scene::RawTrack& object = truth.tracks[object_track_index];
  for (int i = 0; i <= last_point; ++i) {
    const int track_step = config.TrackStepOfPoint(i);
    const scene::RawState& size_state =
        object.states[config.overlap_uses_current_box_size ? config.current_step : track_step];
    const scene::OrientedBox predicted{points[i], PredictedHeading(points, i), size_state.length,
                                       size_state.width, size_state.height};
    for (int j = 0; j < static_cast<int>(truth.tracks.size()); ++j) {
      if (j == object_track_index) {
        continue;
      }
      const scene::RawTrack& other = truth.tracks[j];
      if (!other.states[config.current_step].valid || !other.states[track_step].valid) {
        continue;
      }
      if (BoxesOverlapWithPositiveArea(predicted, StateBox(other.states[track_step]))) {
        return true;
      }
    }
  }
  return false;
}

MotionStepScore ScoreStep(const std::vector<ScoredPoints>& trajectories, int track_index,
                          std::optional<TrajectoryType> trajectory_type,
                          const scene::RawScene& truth, const MotionMetricsConfig& config,
                          const MotionMeasurementStep& step) {
  const scene::RawTrack& track = truth.tracks[track_index];
  const int p = step.point_index;
  const scene::RawState& final_truth = track.states[config.TrackStepOfPoint(p)];
  const scene::RawState& current = track.states[config.current_step];
  const double scale = SpeedScaleFactor(config, std::hypot(current.vx, current.vy));

  MotionStepScore score;
  std::vector<bool> hits(trajectories.size(), false);
  for (size_t t = 0; t < trajectories.size(); ++t) {
    const Points& points = trajectories[t].points;
    if (const std::optional<double> ade = MeanError(points, track, config, p); ade.has_value()) {
      score.min_ade =
          std::min(score.min_ade.value_or(std::numeric_limits<double>::infinity()), *ade);
    }
    if (final_truth.valid) {
      const double fde = PointError(points[p], final_truth);
      score.min_fde =
          std::min(score.min_fde.value_or(std::numeric_limits<double>::infinity()), fde);
      hits[t] = IsHit(ErrorInHeadingFrame(points[p], final_truth), step, scale);
    }
  }
  if (final_truth.valid) {
    score.miss = std::none_of(hits.begin(), hits.end(), [](bool hit) { return hit; });
  }
  score.overlap = OverlapsOthers(trajectories[MostConfidentIndex(trajectories)].points, track_index,
                                 truth, config, p);

  if (final_truth.valid && trajectory_type.has_value()) {
    std::vector<size_t> order(trajectories.size());
    for (size_t t = 0; t < order.size(); ++t) {
      order[t] = t;
    }
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return trajectories[a].confidence > trajectories[b].confidence;
    });
    bool found_hit = false;
    for (size_t t : order) {
      const double confidence = trajectories[t].confidence;
      score.ap_samples.push_back({confidence, hits[t] && !found_hit});
      if (!(hits[t] && found_hit)) {
        score.soft_ap_samples.push_back({confidence, hits[t]});
      }
      found_hit = found_hit || hits[t];
    }
    score.counts_as_ground_truth = true;
  }
  return score;
}

}  // namespace

absl::StatusOr<MotionScenarioScore> ScoreMotionScenario(
    const scene::RawScene& truth, const waymo::MotionScenarioPredictions& predictions,
    const MotionMetricsConfig& config) {
  TRAJBENCH_RETURN_IF_ERROR(ValidateMotionMetricsConfig(config));
  TRAJBENCH_RETURN_IF_ERROR(scene::ValidateRawScene(truth));
  const std::string& scenario_id = truth.scenario_id;
  if (predictions.scenario_id != scenario_id) {
    return absl::InvalidArgumentError(
        absl::StrCat("predictions for scenario '", predictions.scenario_id,
                     "' scored against scenario '", scenario_id, "'"));
  }
  if (truth.current_step != config.current_step) {
    return absl::InvalidArgumentError(absl::StrCat("scenario '", scenario_id, "': current step ",
                                                   truth.current_step, ", the config expects ",
                                                   config.current_step));
  }

  std::map<int64_t, int> track_of_object;
  for (const scene::RawRequiredPrediction& required : truth.tracks_to_predict) {
    const scene::RawTrack& track = truth.tracks[required.track_index];
    if (static_cast<int>(track.states.size()) != config.TrackSteps()) {
      return absl::InvalidArgumentError(
          absl::StrCat(ObjectWhere(scenario_id, track.numeric_id), ": ", track.states.size(),
                       " track states, the config expects ", config.TrackSteps()));
    }
    track_of_object.emplace(track.numeric_id, required.track_index);
  }

  std::map<int64_t, const waymo::MotionObjectPrediction*> prediction_of_object;
  for (const waymo::MotionObjectPrediction& object : predictions.objects) {
    if (!track_of_object.contains(object.object_id)) {
      return absl::InvalidArgumentError(absl::StrCat(ObjectWhere(scenario_id, object.object_id),
                                                     ": predicted but not in tracks_to_predict"));
    }
    if (!prediction_of_object.emplace(object.object_id, &object).second) {
      return absl::InvalidArgumentError(
          absl::StrCat(ObjectWhere(scenario_id, object.object_id), ": predicted twice"));
    }
  }

  MotionScenarioScore result;
  result.scenario_id = scenario_id;
  std::set<int64_t> scored_objects;
  for (const scene::RawRequiredPrediction& required : truth.tracks_to_predict) {
    const scene::RawTrack& track = truth.tracks[required.track_index];
    if (!scored_objects.insert(track.numeric_id).second) {
      continue;
    }
    const auto found = prediction_of_object.find(track.numeric_id);
    if (found == prediction_of_object.end()) {
      return absl::InvalidArgumentError(absl::StrCat(ObjectWhere(scenario_id, track.numeric_id),
                                                     ": in tracks_to_predict but not predicted"));
    }
    TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<ScoredPoints> trajectories,
                               CheckedTrajectories(*found->second, scenario_id, config));
    MotionObjectScore object;
    object.object_id = track.numeric_id;
    object.track_index = required.track_index;
    object.agent_type = track.type;
    object.trajectory_type = ClassifyTrajectory(track, config.current_step);
    for (const MotionMeasurementStep& step : config.measurement_steps) {
      object.steps.push_back(ScoreStep(trajectories, required.track_index, object.trajectory_type,
                                       truth, config, step));
    }
    result.objects.push_back(std::move(object));
  }
  return result;
}

}  // namespace trajbench::metrics
