// The Sim Agents "time to collision" feature (reference/waymo.md section 4, quirk 4): for one
// object at one step, the time until it reaches the nearest object ahead of it in its lane
// corridor at the current speeds, capped at 5 s (also when nothing is ahead, when it is not
// faster than the object ahead, or when a speed is NaN at the padded ends).
//
// An object o is "ahead" of the ego e when o is valid, the unwrapped |yaw_o - yaw_e| <= 75 deg,
// the longitudinal gap between e's front and o's nearest extent is positive, the lateral gap is
// negative (they overlap laterally), and either the overlap exceeds 0.5 m or the yaw difference is
// <= 10 deg. Among those the smallest gap wins, ties to the lowest object index. Only the
// partner's validity is checked. Float32 as in the reference.
#ifndef TRAJBENCH_SERVER_METRICS_SIM_AGENTS_TIME_TO_COLLISION_H_
#define TRAJBENCH_SERVER_METRICS_SIM_AGENTS_TIME_TO_COLLISION_H_

#include <vector>

#include "server/metrics/sim_agents/scene_trajectories.h"

namespace trajbench::metrics {

inline constexpr float kMaximumTimeToCollision = 5.0f;

// Planar speed of every object at every step, |cd(x, y)| / dt, NaN at the first and last step;
// indexed like the scene (scene.Index). `speeds` is resized.
void ComputePlanarSpeeds(const SceneTrajectories& scene, float dt, std::vector<float>* speeds);

float TimeToCollision(const SceneTrajectories& scene, const std::vector<float>& planar_speeds,
                      int object, int step);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_SIM_AGENTS_TIME_TO_COLLISION_H_
