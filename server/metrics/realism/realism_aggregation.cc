#include "server/metrics/realism/realism_aggregation.h"

#include <limits>
#include <utility>
#include <vector>

namespace trajbench::metrics {
namespace {

// (weight, likelihood) pairs. A term of weight 0 takes no part, so that an unused feature with a
// NaN likelihood leaves the sums finite.
using WeightedLikelihoods = std::vector<std::pair<float, float>>;

float WeightedSum(const WeightedLikelihoods& terms) {
  float sum = 0.0f;
  for (const auto& [weight, likelihood] : terms) {
    if (weight != 0.0f) sum += weight * likelihood;
  }
  return sum;
}

float WeightedMean(const WeightedLikelihoods& terms) {
  float weights = 0.0f;
  for (const auto& term : terms) weights += term.first;
  if (weights == 0.0f) return std::numeric_limits<float>::quiet_NaN();
  return WeightedSum(terms) / weights;
}

}  // namespace

void SetMetaMetricAndBuckets(const RealismConfig& config, SceneRealism& realism) {
  const WeightedLikelihoods kinematic = {
      {config.linear_speed_weight, realism.linear_speed_likelihood},
      {config.linear_acceleration_weight, realism.linear_acceleration_likelihood},
      {config.angular_speed_weight, realism.angular_speed_likelihood},
      {config.angular_acceleration_weight, realism.angular_acceleration_likelihood}};
  const WeightedLikelihoods interactive = {
      {config.distance_to_nearest_object_weight, realism.distance_to_nearest_object_likelihood},
      {config.collision_indication_weight, realism.collision_indication_likelihood},
      {config.time_to_collision_weight, realism.time_to_collision_likelihood}};
  const WeightedLikelihoods map_based = {
      {config.distance_to_road_edge_weight, realism.distance_to_road_edge_likelihood},
      {config.offroad_indication_weight, realism.offroad_indication_likelihood},
      {config.traffic_light_violation_weight, realism.traffic_light_violation_likelihood}};
  realism.metametric = WeightedSum(kinematic) + WeightedSum(interactive) + WeightedSum(map_based);
  realism.kinematic_metrics = WeightedMean(kinematic);
  realism.interactive_metrics = WeightedMean(interactive);
  realism.map_based_metrics = WeightedMean(map_based);
}

}  // namespace trajbench::metrics
