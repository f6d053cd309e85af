#include "plugins/baseline_common/finite_output.h"

#include <cmath>
#include <cstddef>

namespace trajbench::baselines {

bool HoldWhereNotFinite(plugin::Output& output, int slot, const Eigen::Vector2d& hold_position,
                        double hold_heading) {
  const trajbench_prediction_buffer& buffer = output.raw();
  const size_t agents = static_cast<size_t>(output.num_agents());
  const size_t steps = static_cast<size_t>(output.num_steps());
  bool held = false;
  for (int mode = 0; mode < output.num_modes(); ++mode) {
    const double* trajectory =
        buffer.trajectories +
        (static_cast<size_t>(mode) * agents + static_cast<size_t>(slot)) * steps * 3;
    bool finite = true;
    for (size_t i = 0; i < steps * 3 && finite; ++i) finite = std::isfinite(trajectory[i]);
    if (finite) continue;
    held = true;
    for (int step = 0; step < output.num_steps(); ++step) {
      output.Set(mode, slot, step, hold_position.x(), hold_position.y(), hold_heading);
    }
  }
  return held;
}

}  // namespace trajbench::baselines
