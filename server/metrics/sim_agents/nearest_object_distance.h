// The Sim Agents "distance to nearest object" feature of one object at one step
// (reference/waymo.md section 4): the smallest rounded-box signed distance to any other object
// valid at that step, kSentinelDistance when the object itself is invalid or no partner is valid.
//
// Exact: a partner is skipped only when a lower bound of its distance (centre distance minus both
// bounding radii of the rounded boxes) already exceeds the best distance found, so the reported
// raw value is the true minimum, also beyond the histogram range. Float32 as in the reference.
#ifndef TRAJBENCH_SERVER_METRICS_SIM_AGENTS_NEAREST_OBJECT_DISTANCE_H_
#define TRAJBENCH_SERVER_METRICS_SIM_AGENTS_NEAREST_OBJECT_DISTANCE_H_

#include <vector>

#include "server/metrics/sim_agents/box_distance.h"
#include "server/metrics/sim_agents/scene_trajectories.h"

namespace trajbench::metrics {

// Per-object constants of the rounded boxes (box sizes do not change over time).
struct RoundedBoxShapes {
  std::vector<float> rounding_radius;  // s = min(length, width) * factor / 2
  std::vector<float> bounding_radius;  // |core half diagonal| + s
};
RoundedBoxShapes ComputeRoundedBoxShapes(const SceneTrajectories& scene,
                                         float corner_rounding_factor);

float DistanceToNearestObject(const SceneTrajectories& scene, const RoundedBoxShapes& shapes,
                              int object, int step,
                              float corner_rounding_factor = kCornerRoundingFactor);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_SIM_AGENTS_NEAREST_OBJECT_DISTANCE_H_
