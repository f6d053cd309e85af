#include "server/metrics/realism/constant_velocity_rollouts.h"

namespace trajbench::metrics {

SimAgentsRollouts ConstantVelocityRollouts(const SimAgentsLog& log, int num_rollouts) {
  SimAgentsRollouts rollouts;
  rollouts.num_rollouts = num_rollouts;
  rollouts.num_objects = log.num_objects();
  rollouts.num_future_steps = log.num_future_steps;
  const size_t size = static_cast<size_t>(num_rollouts) * static_cast<size_t>(log.num_objects()) *
                      static_cast<size_t>(log.num_future_steps);
  rollouts.x.resize(size);
  rollouts.y.resize(size);
  rollouts.z.resize(size);
  rollouts.heading.resize(size);
  const int now = log.current_step;
  for (int o = 0; o < log.num_objects(); ++o) {
    const SimAgentsObject& object = log.objects[o];
    float step_x = 0.0f;
    float step_y = 0.0f;
    if (now >= 1 && object.valid[now] != 0 && object.valid[now - 1] != 0) {
      step_x = object.x[now] - object.x[now - 1];
      step_y = object.y[now] - object.y[now - 1];
    }
    for (int t = 0; t < log.num_future_steps; ++t) {
      const float steps = static_cast<float>(t + 1);
      for (int r = 0; r < num_rollouts; ++r) {
        const size_t i = rollouts.Index(r, o, t);
        rollouts.x[i] = object.x[now] + steps * step_x;
        rollouts.y[i] = object.y[now] + steps * step_y;
        rollouts.z[i] = object.z[now];
        rollouts.heading[i] = object.heading[now];
      }
    }
  }
  return rollouts;
}

}  // namespace trajbench::metrics
