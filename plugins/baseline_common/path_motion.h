// Motion along a lane path: a speed profile with a decaying acceleration and a lateral offset that
// decays to the centreline.
//
// Speed: v(tau) = v0 + a0 T (1 - exp(-tau / T)) with T = kAccelerationTimeConstant and a0 clamped
// to [kMinAcceleration, kMaxAcceleration]; once v reaches 0 the agent stays stopped. Distance is
// the exact integral of that speed. Lateral offset: d(tau) = d0 exp(-tau / kLateralTimeConstant).
#ifndef TRAJBENCH_PLUGINS_BASELINE_COMMON_PATH_MOTION_H_
#define TRAJBENCH_PLUGINS_BASELINE_COMMON_PATH_MOTION_H_

#include "plugins/baseline_common/candidate_paths.h"

namespace trajbench::baselines {

inline constexpr double kAccelerationTimeConstant = 2.0;  // seconds
inline constexpr double kLateralTimeConstant = 1.5;       // seconds
inline constexpr double kMinAcceleration = -4.0;          // m/s^2
inline constexpr double kMaxAcceleration = 2.0;           // m/s^2

// Distance travelled after `elapsed` seconds (>= 0) from speed v0 >= 0 with acceleration a0.
double DampedTravel(double v0, double a0, double elapsed);

// Speed at `elapsed` seconds under the same profile (>= 0).
double DampedSpeed(double v0, double a0, double elapsed);

// Lateral offset after `elapsed` seconds starting from `lateral`.
double DecayedLateral(double lateral, double elapsed);

// The pose on `path` `travelled` metres past the agent's projection with lateral offset `lateral`:
// x, y and the path tangent as heading.
struct PathPose {
  double x;
  double y;
  double heading;
};
PathPose PoseOnPath(const CandidatePath& path, double travelled, double lateral);

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_BASELINE_COMMON_PATH_MOTION_H_
