// The Sim Agents realism score of one scene: likelihoods of the logged features under the
// distributions of the simulated features, the meta metric and its buckets, ADE / minADE over
// rollouts and the simulated collision / off-road rates (reference/waymo.md section 4). Dataset
// values are plain means of these per-scene values over scenes.
#ifndef TRAJBENCH_SERVER_METRICS_REALISM_SCENE_REALISM_H_
#define TRAJBENCH_SERVER_METRICS_REALISM_SCENE_REALISM_H_

#include <string>

#include "absl/status/statusor.h"
#include "server/metrics/core/scene_metrics.h"
#include "server/metrics/realism/realism_config.h"
#include "server/metrics/sim_agents/sim_agents_log.h"

namespace trajbench::metrics {

// Field names as in Waymo's SimAgentMetrics (float32 values, as the reference reports them).
struct SceneRealism {
  std::string scenario_id;
  float metametric = 0.0f;
  float kinematic_metrics = 0.0f;
  float interactive_metrics = 0.0f;
  float map_based_metrics = 0.0f;
  float linear_speed_likelihood = 0.0f;
  float linear_acceleration_likelihood = 0.0f;
  float angular_speed_likelihood = 0.0f;
  float angular_acceleration_likelihood = 0.0f;
  float distance_to_nearest_object_likelihood = 0.0f;
  float collision_indication_likelihood = 0.0f;
  float time_to_collision_likelihood = 0.0f;
  float distance_to_road_edge_likelihood = 0.0f;
  float offroad_indication_likelihood = 0.0f;
  float traffic_light_violation_likelihood = 0.0f;
  float min_average_displacement_error = 0.0f;
  float average_displacement_error = 0.0f;
  float simulated_collision_rate = 0.0f;
  float simulated_offroad_rate = 0.0f;
  // Traffic-light violations over every evaluated object (vehicles or not, quirk 6).
  float simulated_traffic_light_violation_rate = 0.0f;
};

// InvalidArgument when the rollouts do not match the log (objects, future steps) or a rollout
// value is not finite (naming the scenario, rollout, object id and step), when the log has no
// evaluated object or no road edge, or when the config has an invalid estimator.
//
// Masks (log validity of the evaluated objects): speeds and angular speeds use the speed mask,
// accelerations the acceleration mask, distance to nearest object and to the road edge the log
// validity, time to collision the log validity of vehicles (time_to_collision_vehicles_only;
// otherwise of every object). Collision, offroad and traffic light: per (rollout, object) any over
// the log-valid steps; the traffic-light likelihood counts vehicles only (the same switch).
// Vehicles are AgentType kVehicle and kBus. A likelihood with no scored cell (e.g. no evaluated
// vehicle for time to collision) is NaN, the reference's 0 / 0 mean, and so is every sum that
// gives it a non-zero weight. Rates are fractions of (rollout, evaluated object) pairs flagged at
// some log-valid step.
absl::StatusOr<SceneRealism> ScoreSceneRealism(const SimAgentsLog& log,
                                               const SimAgentsRollouts& rollouts,
                                               const RealismConfig& config);

// The values under the Waymo field names above (each weight 1); NaN values are left out (a metric
// that does not apply to the scene is absent).
SceneMetrics RealismToSceneMetrics(const SceneRealism& realism);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_REALISM_SCENE_REALISM_H_
