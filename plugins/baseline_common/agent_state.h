// The kinematic state of one agent at its last valid history step, as the baselines start from it.
//
// - The step used is the current step when valid, else the last valid history step; `time` is that
//   step's time relative to the current step (<= 0), so extrapolations cover t - time.
// - Velocity: the view's velocity at that step when finite; otherwise the finite difference of the
//   two last valid positions; otherwise zero.
// - Heading: the view's heading when finite; otherwise the direction of the velocity; otherwise 0.
// - Longitudinal acceleration: the change of speed between that step and a valid step about one
//   second earlier (finite velocities only; the window is clamped to the history, so a tiny dt
//   scans at most the history), divided by their time difference; 0 when unavailable or when
//   that quotient overflows. A finite-difference velocity that overflows counts as unavailable.
// An agent with no valid step, or with a non-finite position at a valid step used here, throws
// plugin::Error(TRAJBENCH_INVALID_ARGUMENT) naming the scene, the agent index and its id.
#ifndef TRAJBENCH_PLUGINS_BASELINE_COMMON_AGENT_STATE_H_
#define TRAJBENCH_PLUGINS_BASELINE_COMMON_AGENT_STATE_H_

#include <Eigen/Core>

#include "trajbench/plugin.hpp"

namespace trajbench::baselines {

struct AgentState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double heading = 0.0;
  double speed = 0.0;
  double longitudinal_acceleration = 0.0;
  double time = 0.0;  // seconds relative to the current step, <= 0
  int type = TRAJBENCH_AGENT_UNKNOWN;

  // Constant-velocity position at time t (relative to the current step).
  Eigen::Vector2d ConstantVelocityPosition(double t) const {
    return position + velocity * (t - time);
  }
};

AgentState CurrentState(const plugin::Scene& scene, int agent);

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_BASELINE_COMMON_AGENT_STATE_H_
