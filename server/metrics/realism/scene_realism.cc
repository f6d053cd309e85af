#include "server/metrics/realism/scene_realism.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/metrics/realism/displacement_error.h"
#include "server/metrics/realism/feature_likelihoods.h"
#include "server/metrics/realism/likelihood_estimators.h"
#include "server/metrics/realism/realism_aggregation.h"
#include "server/metrics/realism/rollouts_validation.h"
#include "server/metrics/sim_agents/trajectory_features.h"

namespace trajbench::metrics {
namespace {

absl::Status ValidateConfig(const RealismConfig& config) {
  TRAJBENCH_RETURN_IF_ERROR(ValidateHistogramEstimator(config.linear_speed, "linear_speed"));
  TRAJBENCH_RETURN_IF_ERROR(
      ValidateHistogramEstimator(config.linear_acceleration, "linear_acceleration"));
  TRAJBENCH_RETURN_IF_ERROR(ValidateHistogramEstimator(config.angular_speed, "angular_speed"));
  TRAJBENCH_RETURN_IF_ERROR(
      ValidateHistogramEstimator(config.angular_acceleration, "angular_acceleration"));
  TRAJBENCH_RETURN_IF_ERROR(
      ValidateHistogramEstimator(config.distance_to_nearest_object, "distance_to_nearest_object"));
  TRAJBENCH_RETURN_IF_ERROR(
      ValidateHistogramEstimator(config.time_to_collision, "time_to_collision"));
  TRAJBENCH_RETURN_IF_ERROR(
      ValidateHistogramEstimator(config.distance_to_road_edge, "distance_to_road_edge"));
  TRAJBENCH_RETURN_IF_ERROR(
      ValidateBernoulliEstimator(config.collision_indication, "collision_indication"));
  TRAJBENCH_RETURN_IF_ERROR(
      ValidateBernoulliEstimator(config.offroad_indication, "offroad_indication"));
  TRAJBENCH_RETURN_IF_ERROR(
      ValidateBernoulliEstimator(config.traffic_light_violation, "traffic_light_violation"));
  return absl::OkStatus();
}

bool IsVehicle(scene::AgentType type) {
  return type == scene::AgentType::kVehicle || type == scene::AgentType::kBus;
}

// Fraction of set entries.
float FlaggedFraction(const std::vector<uint8_t>& flags) {
  long flagged = 0;
  for (const uint8_t flag : flags) flagged += flag != 0 ? 1 : 0;
  return static_cast<float>(static_cast<double>(flagged) / static_cast<double>(flags.size()));
}

}  // namespace

absl::StatusOr<SceneRealism> ScoreSceneRealism(const SimAgentsLog& log,
                                               const SimAgentsRollouts& rollouts,
                                               const RealismConfig& config) {
  TRAJBENCH_RETURN_IF_ERROR(ValidateConfig(config));
  TRAJBENCH_RETURN_IF_ERROR(ValidateRolloutsMatchLog(log, rollouts));
  TRAJBENCH_ASSIGN_OR_RETURN(const DisplacementErrors displacement,
                             ComputeDisplacementErrors(log, rollouts));
  TRAJBENCH_ASSIGN_OR_RETURN(const TrajectoryFeatures logged,
                             ComputeLogFeatures(log, config.features));
  TRAJBENCH_ASSIGN_OR_RETURN(const TrajectoryFeatures simulated,
                             ComputeSimulatedFeatures(log, rollouts, config.features));

  const FeatureShape shape{simulated.num_rollouts, simulated.num_evaluated, simulated.num_steps};
  const size_t cells =
      static_cast<size_t>(shape.num_evaluated) * static_cast<size_t>(shape.num_steps);
  if (logged.num_evaluated != shape.num_evaluated || logged.num_steps != shape.num_steps ||
      logged.num_rollouts != 1 || logged.log_valid.size() != cells ||
      logged.speed_valid.size() != cells || logged.acceleration_valid.size() != cells ||
      simulated.evaluated.size() != static_cast<size_t>(shape.num_evaluated)) {
    return absl::InternalError(absl::StrCat("scenario ", log.scenario_id,
                                            ": logged and simulated Sim Agents features disagree "
                                            "in shape"));
  }

  std::vector<uint8_t> is_vehicle(static_cast<size_t>(shape.num_evaluated));
  for (int e = 0; e < shape.num_evaluated; ++e) {
    const int object = simulated.evaluated[static_cast<size_t>(e)];
    is_vehicle[static_cast<size_t>(e)] =
        IsVehicle(log.objects[static_cast<size_t>(object)].type) ? 1 : 0;
  }
  std::vector<uint8_t> ttc_mask = logged.log_valid;
  if (config.time_to_collision_vehicles_only) {
    for (size_t cell = 0; cell < cells; ++cell) {
      ttc_mask[cell] &= is_vehicle[cell / static_cast<size_t>(shape.num_steps)];
    }
  }
  const std::vector<uint8_t> every_agent(static_cast<size_t>(shape.num_evaluated), 1);

  SceneRealism realism;
  realism.scenario_id = log.scenario_id;
  const bool nan_last = config.nan_samples_in_last_bin;
  realism.linear_speed_likelihood =
      TimeSeriesLikelihood(config.linear_speed, nan_last, logged.linear_speed,
                           simulated.linear_speed, logged.speed_valid, shape);
  realism.linear_acceleration_likelihood =
      TimeSeriesLikelihood(config.linear_acceleration, nan_last, logged.linear_acceleration,
                           simulated.linear_acceleration, logged.acceleration_valid, shape);
  realism.angular_speed_likelihood =
      TimeSeriesLikelihood(config.angular_speed, nan_last, logged.angular_speed,
                           simulated.angular_speed, logged.speed_valid, shape);
  realism.angular_acceleration_likelihood =
      TimeSeriesLikelihood(config.angular_acceleration, nan_last, logged.angular_acceleration,
                           simulated.angular_acceleration, logged.acceleration_valid, shape);
  realism.distance_to_nearest_object_likelihood = TimeSeriesLikelihood(
      config.distance_to_nearest_object, nan_last, logged.distance_to_nearest_object,
      simulated.distance_to_nearest_object, logged.log_valid, shape);
  realism.time_to_collision_likelihood =
      TimeSeriesLikelihood(config.time_to_collision, nan_last, logged.time_to_collision,
                           simulated.time_to_collision, ttc_mask, shape);
  realism.distance_to_road_edge_likelihood =
      TimeSeriesLikelihood(config.distance_to_road_edge, nan_last, logged.distance_to_road_edge,
                           simulated.distance_to_road_edge, logged.log_valid, shape);

  const FeatureShape log_shape{1, shape.num_evaluated, shape.num_steps};
  const std::vector<uint8_t> sim_collision =
      AnyOverMaskedSteps(simulated.collision, logged.log_valid, shape);
  const std::vector<uint8_t> sim_offroad =
      AnyOverMaskedSteps(simulated.offroad, logged.log_valid, shape);
  const std::vector<uint8_t> sim_traffic_light =
      AnyOverMaskedSteps(simulated.traffic_light_violation, logged.log_valid, shape);
  realism.collision_indication_likelihood =
      ScenarioLevelLikelihood(config.collision_indication,
                              AnyOverMaskedSteps(logged.collision, logged.log_valid, log_shape),
                              sim_collision, every_agent, shape);
  realism.offroad_indication_likelihood = ScenarioLevelLikelihood(
      config.offroad_indication, AnyOverMaskedSteps(logged.offroad, logged.log_valid, log_shape),
      sim_offroad, every_agent, shape);
  realism.traffic_light_violation_likelihood = ScenarioLevelLikelihood(
      config.traffic_light_violation,
      AnyOverMaskedSteps(logged.traffic_light_violation, logged.log_valid, log_shape),
      sim_traffic_light, config.traffic_light_vehicles_only ? is_vehicle : every_agent, shape);

  realism.average_displacement_error = displacement.average;
  realism.min_average_displacement_error = displacement.min_average;
  realism.simulated_collision_rate = FlaggedFraction(sim_collision);
  realism.simulated_offroad_rate = FlaggedFraction(sim_offroad);
  realism.simulated_traffic_light_violation_rate = FlaggedFraction(sim_traffic_light);
  SetMetaMetricAndBuckets(config, realism);
  return realism;
}

SceneMetrics RealismToSceneMetrics(const SceneRealism& realism) {
  SceneMetrics metrics;
  metrics.scene_id = realism.scenario_id;
  const auto set = [&metrics](const char* name, float value) {
    if (!std::isnan(value)) metrics.Set(name, static_cast<double>(value));
  };
  set("metametric", realism.metametric);
  set("kinematic_metrics", realism.kinematic_metrics);
  set("interactive_metrics", realism.interactive_metrics);
  set("map_based_metrics", realism.map_based_metrics);
  set("linear_speed_likelihood", realism.linear_speed_likelihood);
  set("linear_acceleration_likelihood", realism.linear_acceleration_likelihood);
  set("angular_speed_likelihood", realism.angular_speed_likelihood);
  set("angular_acceleration_likelihood", realism.angular_acceleration_likelihood);
  set("distance_to_nearest_object_likelihood", realism.distance_to_nearest_object_likelihood);
  set("collision_indication_likelihood", realism.collision_indication_likelihood);
  set("time_to_collision_likelihood", realism.time_to_collision_likelihood);
  set("distance_to_road_edge_likelihood", realism.distance_to_road_edge_likelihood);
  set("offroad_indication_likelihood", realism.offroad_indication_likelihood);
  set("traffic_light_violation_likelihood", realism.traffic_light_violation_likelihood);
  set("min_average_displacement_error", realism.min_average_displacement_error);
  set("average_displacement_error", realism.average_displacement_error);
  set("simulated_collision_rate", realism.simulated_collision_rate);
  set("simulated_offroad_rate", realism.simulated_offroad_rate);
  set("simulated_traffic_light_violation_rate", realism.simulated_traffic_light_violation_rate);
  return metrics;
}

}  // namespace trajbench::metrics
