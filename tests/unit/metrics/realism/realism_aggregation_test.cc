#include "server/metrics/realism/realism_aggregation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace trajbench::metrics {
namespace {

// Every feature weight 1 except collision 2.
RealismConfig TestWeights() {
  RealismConfig config;
  config.linear_speed_weight = 1.0f;
  config.linear_acceleration_weight = 1.0f;
  config.angular_speed_weight = 1.0f;
  config.angular_acceleration_weight = 1.0f;
  config.distance_to_nearest_object_weight = 1.0f;
  config.collision_indication_weight = 2.0f;
  config.time_to_collision_weight = 1.0f;
  config.distance_to_road_edge_weight = 1.0f;
  config.offroad_indication_weight = 1.0f;
  config.traffic_light_violation_weight = 1.0f;
  return config;
}

// waymo.md 6.7 (the upstream bucket test): kinematic likelihoods 0.5 each -> 0.5; interactive
// distance 0 (w 1), collision 1 (w 2), TTC 0 (w 1) -> 2 / 4 = 0.5; map road edge, offroad,
// traffic light 1 each -> 1.0. Meta metric: 4 x 0.5 + (0 + 2 + 0) + 3 = 7.
TEST(RealismAggregationTest, UpstreamBucketExample) {
  SceneRealism realism;
  realism.linear_speed_likelihood = 0.5f;
  realism.linear_acceleration_likelihood = 0.5f;
  realism.angular_speed_likelihood = 0.5f;
  realism.angular_acceleration_likelihood = 0.5f;
  realism.distance_to_nearest_object_likelihood = 0.0f;
  realism.collision_indication_likelihood = 1.0f;
  realism.time_to_collision_likelihood = 0.0f;
  realism.distance_to_road_edge_likelihood = 1.0f;
  realism.offroad_indication_likelihood = 1.0f;
  realism.traffic_light_violation_likelihood = 1.0f;
  SetMetaMetricAndBuckets(TestWeights(), realism);
  EXPECT_FLOAT_EQ(realism.kinematic_metrics, 0.5f);
  EXPECT_FLOAT_EQ(realism.interactive_metrics, 0.5f);
  EXPECT_FLOAT_EQ(realism.map_based_metrics, 1.0f);
  EXPECT_FLOAT_EQ(realism.metametric, 7.0f);
}

// A NaN likelihood of a weight-0 feature (traffic light in 2024) leaves the sums finite; a bucket
// whose weights are all 0 is NaN.
TEST(RealismAggregationTest, ZeroWeightsTakeNoPart) {
  RealismConfig config = TestWeights();
  config.traffic_light_violation_weight = 0.0f;
  config.linear_speed_weight = 0.0f;
  config.linear_acceleration_weight = 0.0f;
  config.angular_speed_weight = 0.0f;
  config.angular_acceleration_weight = 0.0f;
  SceneRealism realism;
  realism.traffic_light_violation_likelihood = std::numeric_limits<float>::quiet_NaN();
  realism.distance_to_road_edge_likelihood = 0.25f;
  realism.offroad_indication_likelihood = 0.75f;
  SetMetaMetricAndBuckets(config, realism);
  EXPECT_FLOAT_EQ(realism.map_based_metrics, 0.5f);  // (0.25 + 0.75) / 2
  EXPECT_FLOAT_EQ(realism.metametric, 1.0f);
  EXPECT_TRUE(std::isnan(realism.kinematic_metrics));
}

}  // namespace
}  // namespace trajbench::metrics
