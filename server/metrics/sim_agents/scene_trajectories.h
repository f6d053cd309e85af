// One joint scene over its full time span (history followed by one future) as the per-step
// feature functions read it: object-major float32 arrays (value of object o at step s at
// o * num_steps + s, so that one object's track is contiguous for the kinematic features), one
// box size per object.
#ifndef TRAJBENCH_SERVER_METRICS_SIM_AGENTS_SCENE_TRAJECTORIES_H_
#define TRAJBENCH_SERVER_METRICS_SIM_AGENTS_SCENE_TRAJECTORIES_H_

#include <cstddef>
#include <cstdint>
#include <vector>

namespace trajbench::metrics {

// The reference's stand-in for "no such distance" (self pairs, invalid boxes); the road-edge
// feature of an invalid object is its negation.
inline constexpr float kSentinelDistance = 1e10f;

struct SceneTrajectories {
  int num_objects = 0;
  int num_steps = 0;
  std::vector<float> x, y, z, heading;
  std::vector<uint8_t> valid;
  std::vector<float> length, width, height;  // per object, metres, >= 0

  size_t Index(int object, int step) const {
    return static_cast<size_t>(object) * static_cast<size_t>(num_steps) + static_cast<size_t>(step);
  }
};

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_SIM_AGENTS_SCENE_TRAJECTORIES_H_
