#include "plugins/baseline_common/agent_state.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace trajbench::baselines {
namespace {

// Time spanned by the acceleration estimate.
constexpr double kAccelerationWindow = 1.0;

std::string AgentName(const plugin::Scene& scene, int agent) {
  return "scene " + std::string(scene.id()) + ": agent index " + std::to_string(agent) + " (id " +
         std::to_string(scene.agent_id(agent)) + ")";
}

bool FiniteVelocity(const plugin::Scene& scene, int agent, int step) {
  return std::isfinite(scene.vx(agent, step)) && std::isfinite(scene.vy(agent, step));
}

Eigen::Vector2d PositionAt(const plugin::Scene& scene, int agent, int step) {
  const Eigen::Vector2d position(scene.x(agent, step), scene.y(agent, step));
  if (!position.allFinite()) {
    throw plugin::Error(
        TRAJBENCH_INVALID_ARGUMENT,
        AgentName(scene, agent) + ": non-finite position at valid step " + std::to_string(step));
  }
  return position;
}

}  // namespace

AgentState CurrentState(const plugin::Scene& scene, int agent) {
  const int num_steps = scene.num_history_steps();
  int last = num_steps - 1;
  while (last >= 0 && !scene.valid(agent, last)) --last;
  if (last < 0) {
    throw plugin::Error(TRAJBENCH_INVALID_ARGUMENT,
                        AgentName(scene, agent) + ": no valid history step");
  }
  int previous = last - 1;
  while (previous >= 0 && !scene.valid(agent, previous)) --previous;

  const double dt = scene.dt();
  const bool usable_dt = std::isfinite(dt) && dt > 0.0;
  AgentState state;
  state.type = scene.type(agent);
  state.position = PositionAt(scene, agent, last);
  state.time = usable_dt ? (last - num_steps + 1) * dt : 0.0;
  if (FiniteVelocity(scene, agent, last)) {
    state.velocity = Eigen::Vector2d(scene.vx(agent, last), scene.vy(agent, last));
  } else if (previous >= 0 && usable_dt) {
    state.velocity =
        (state.position - PositionAt(scene, agent, previous)) / ((last - previous) * dt);
    // A tiny dt or far-apart positions can overflow: no usable velocity then.
    if (!state.velocity.allFinite()) state.velocity = Eigen::Vector2d::Zero();
  }
  state.speed = std::hypot(state.velocity.x(), state.velocity.y());
  const double heading = scene.heading(agent, last);
  if (std::isfinite(heading)) {
    state.heading = heading;
  } else if (state.speed > 0.0) {
    state.heading = std::atan2(state.velocity.y(), state.velocity.x());
  }

  if (usable_dt && FiniteVelocity(scene, agent, last) && last > 0) {
    // The window in steps, computed in floating point and clamped to the history before it
    // becomes an integer, so that a tiny dt can neither overflow nor make the scan long.
    const double window = std::round(kAccelerationWindow / dt);
    const int window_steps =
        window >= static_cast<double>(last) ? last : std::max(1, static_cast<int>(window));
    for (int step = last - window_steps; step < last; ++step) {
      if (!scene.valid(agent, step) || !FiniteVelocity(scene, agent, step)) continue;
      const double earlier_speed = std::hypot(scene.vx(agent, step), scene.vy(agent, step));
      const double acceleration = (state.speed - earlier_speed) / ((last - step) * dt);
      if (std::isfinite(acceleration)) state.longitudinal_acceleration = acceleration;
      break;
    }
  }
  return state;
}

}  // namespace trajbench::baselines
