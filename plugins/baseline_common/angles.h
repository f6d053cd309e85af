// Angle helpers: wrapping to (-pi, pi].
#ifndef TRAJBENCH_PLUGINS_BASELINE_COMMON_ANGLES_H_
#define TRAJBENCH_PLUGINS_BASELINE_COMMON_ANGLES_H_

#include <cmath>
#include <numbers>

namespace trajbench::baselines {

// `angle` (radians) wrapped to (-pi, pi]; a non-finite angle is returned unchanged.
inline double WrapAngle(double angle) {
  if (!std::isfinite(angle)) return angle;
  double wrapped = std::remainder(angle, 2.0 * std::numbers::pi);
  if (wrapped <= -std::numbers::pi) wrapped += 2.0 * std::numbers::pi;
  return wrapped;
}

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_BASELINE_COMMON_ANGLES_H_
