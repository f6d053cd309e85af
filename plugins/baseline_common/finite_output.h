// The last line of defence of every baseline: no non-finite value ever reaches the host.
//
// After a plugin has written its trajectories, HoldWhereNotFinite scans the trajectory of one
// output slot in every written mode; a mode whose trajectory for that slot holds any non-finite
// x, y or heading (e.g. a finite but huge velocity times the horizon overflowing) is rewritten as
// a whole to `hold_position` with `hold_heading` at every step (the agent's last known pose), so
// the trajectory is never half extrapolated and half frozen. Returns whether anything was held.
// `hold_position` and `hold_heading` must be finite (AgentState guarantees both).
#ifndef TRAJBENCH_PLUGINS_BASELINE_COMMON_FINITE_OUTPUT_H_
#define TRAJBENCH_PLUGINS_BASELINE_COMMON_FINITE_OUTPUT_H_

#include <Eigen/Core>

#include "trajbench/plugin.hpp"

namespace trajbench::baselines {

bool HoldWhereNotFinite(plugin::Output& output, int slot, const Eigen::Vector2d& hold_position,
                        double hold_heading);

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_BASELINE_COMMON_FINITE_OUTPUT_H_
