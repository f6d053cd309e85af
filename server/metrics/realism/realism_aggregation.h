// The meta metric and the three buckets of the Sim Agents realism score (reference/waymo.md
// section 4), from the likelihood fields of a SceneRealism, in float32 as the reference.
//
// metametric = sum over the ten features of weight x likelihood. Buckets are weight-normalised
// means: kinematic (linear / angular speed and acceleration), interactive (distance to nearest
// object, collision, time to collision), map_based (distance to road edge, offroad, traffic-light
// violation). Terms of weight 0 are left out (an unused feature cannot turn a sum NaN). A bucket
// whose weights sum to 0 is NaN (the reference raises an error there). A NaN likelihood of a
// weighted feature (an empty mean) makes the sums that contain it NaN.
#ifndef TRAJBENCH_SERVER_METRICS_REALISM_REALISM_AGGREGATION_H_
#define TRAJBENCH_SERVER_METRICS_REALISM_REALISM_AGGREGATION_H_

#include "server/metrics/realism/realism_config.h"
#include "server/metrics/realism/scene_realism.h"

namespace trajbench::metrics {

// Overwrites metametric, kinematic_metrics, interactive_metrics and map_based_metrics.
void SetMetaMetricAndBuckets(const RealismConfig& config, SceneRealism& realism);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_REALISM_REALISM_AGGREGATION_H_
