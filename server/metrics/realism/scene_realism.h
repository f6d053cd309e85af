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
};

// InvalidArgument when the rollouts do not match the log (objects, future steps) or a rollout
// value is not finite (naming the scenario, rollout, object id and step).
absl::StatusOr<SceneRealism> ScoreSceneRealism(const SimAgentsLog& log,
                                               const SimAgentsRollouts& rollouts,
                                               const RealismConfig& config);

// The values under the Waymo field names above (each weight 1).
SceneMetrics RealismToSceneMetrics(const SceneRealism& realism);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_REALISM_SCENE_REALISM_H_
