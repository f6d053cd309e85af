// The logged scene as the Sim Agents metrics see it, and the simulated rollouts to score.
//
// Everything is float32 in absolute world coordinates because the Waymo reference computes the
// metric that way (reference/waymo.md sections 4 and 8); builders convert from RawScene (native
// protocol, current step 10, 80 steps for WO) or from a homogenized Scene (current step 49, 41 or
// 60 future steps; z = 0 and A2 default box sizes). The current step and the number of future
// steps are parameters, not constants.
//
// Layout: a log object has num_steps() = current_step + 1 + num_future_steps entries per array
// (steps 0 .. current_step are the history, which is prepended to every rollout). Rollout arrays
// hold only the future: value of rollout r, object o, future step t at
// ((r * num_objects + o) * num_future_steps + t), objects in log order.
#ifndef TRAJBENCH_SERVER_METRICS_SIM_AGENTS_SIM_AGENTS_LOG_H_
#define TRAJBENCH_SERVER_METRICS_SIM_AGENTS_SIM_AGENTS_LOG_H_

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "datasets/scene/agent_type.h"
#include "datasets/scene/traffic_signal.h"

namespace trajbench::metrics {

using Polyline3f = std::vector<Eigen::Vector3f>;

struct SimAgentsObject {
  int64_t id = 0;
  scene::AgentType type = scene::AgentType::kUnknown;
  bool evaluated = false;  // the SDC and the tracks to predict
  std::vector<float> x, y, z, heading;
  std::vector<uint8_t> valid;  // 0 / 1
  // Box of the current step, held for every step (simulated and logged features alike).
  float length = 0.0f;
  float width = 0.0f;
  float height = 0.0f;
};

struct SignalLane {
  int64_t id = 0;
  Polyline3f centerline;
};

struct SignalState {
  int64_t lane_id = 0;
  scene::TrafficSignalState state = scene::TrafficSignalState::kUnknown;
  Eigen::Vector3f stop_point = Eigen::Vector3f::Zero();
};

struct SimAgentsLog {
  std::string scenario_id;
  float dt = 0.1f;
  int current_step = 10;
  int num_future_steps = 80;
  // The simulated agents: every track valid at the current step.
  std::vector<SimAgentsObject> objects;
  std::vector<Polyline3f> road_edges;
  std::vector<SignalLane> signal_lanes;  // lanes the traffic-light check considers
  // Empty (no signals) or num_steps() entries, one per step.
  std::vector<std::vector<SignalState>> signal_states;

  int num_steps() const { return current_step + 1 + num_future_steps; }
  int num_objects() const { return static_cast<int>(objects.size()); }
};

struct SimAgentsRollouts {
  int num_rollouts = 0;
  int num_objects = 0;
  int num_future_steps = 0;
  std::vector<float> x, y, z, heading;  // num_rollouts * num_objects * num_future_steps each

  size_t Index(int rollout, int object, int step) const {
    return (static_cast<size_t>(rollout) * static_cast<size_t>(num_objects) +
            static_cast<size_t>(object)) *
               static_cast<size_t>(num_future_steps) +
           static_cast<size_t>(step);
  }
};

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_SIM_AGENTS_SIM_AGENTS_LOG_H_
