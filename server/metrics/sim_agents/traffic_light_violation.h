// The Sim Agents traffic-light violation feature (reference/waymo.md section 4, quirk 6): an
// object violates a red light at step t when it is valid at t, the nearest lane segment at t
// belongs to a lane whose signal is in a stop state (ARROW_STOP or STOP) at t, and the object
// crosses that signal's stop point between t - 1 and t.
//
// Crossing is judged on the "fence" segment of the signal's lane (the lane segment nearest to the
// stop point): the object's unclipped projection parameter on it is below the stop point's at
// t - 1 (fence of step t - 1) and above it at t (fence of step t). The previous position counts
// whatever its validity. Signals are gathered per lane id over all steps; a lane without a signal
// at some step has state UNKNOWN and stop point (0, 0) there, as in the reference.
//
// Lanes are the log's signal lanes with at least 2 points, zero-padded to the longest one; the
// nearest-lane distance and segment eligibility follow FeatureOptions (the reference's "+"
// distance and start-point mask by default). Float32 as in the reference.
#ifndef TRAJBENCH_SERVER_METRICS_SIM_AGENTS_TRAFFIC_LIGHT_VIOLATION_H_
#define TRAJBENCH_SERVER_METRICS_SIM_AGENTS_TRAFFIC_LIGHT_VIOLATION_H_

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "server/metrics/sim_agents/feature_options.h"
#include "server/metrics/sim_agents/sim_agents_log.h"

namespace trajbench::metrics {

class TrafficLightViolationChecker {
 public:
  // Uses log.signal_lanes and log.signal_states (empty, or num_steps() entries: the caller checks).
  TrafficLightViolationChecker(const SimAgentsLog& log, const FeatureOptions& options);

  // False when no violation is possible (no signal states or no usable lane): all zero.
  bool active() const { return active_; }

  // The index of the lane (among the usable lanes, in log order) nearest to (x, y).
  int NearestLane(float x, float y) const;

  // For one object's full trajectory (num_steps entries each), sets out[t] = 1 where it violates a
  // red light, for t in [first_step, num_steps); other entries are left unchanged.
  void Violations(std::span<const float> x, std::span<const float> y,
                  std::span<const uint8_t> valid, int first_step, std::span<uint8_t> out) const;

 private:
  // A lane segment of the zero-padded lane array.
  struct LaneSegment {
    Eigen::Vector2f start;
    Eigen::Vector2f start_to_end;
  };
  // One signal (lane id) at one step.
  struct SignalAtStep {
    bool stop = false;
    Eigen::Vector2f fence_start = Eigen::Vector2f::Zero();
    Eigen::Vector2f fence_direction = Eigen::Vector2f::Zero();
    float fence_length_squared = 0.0f;
    float stop_point_t = 0.0f;  // projection parameter of the stop point on the fence
  };

  float LaneDistance(const Eigen::Vector2f& point, const LaneSegment& segment) const;
  int NearestSegmentOfLane(int lane, const Eigen::Vector2f& point) const;
  float ProjectionOnFence(const SignalAtStep& signal, float x, float y) const;

  FeatureOptions options_;
  bool active_ = false;
  int num_steps_ = 0;
  std::vector<int64_t> lane_ids_;                        // usable lanes
  std::vector<std::vector<LaneSegment>> lane_segments_;  // eligible segments per lane
  std::vector<int64_t> signal_lane_ids_;                 // signals with an existing lane
  std::vector<SignalAtStep> signals_;                    // step * signals + signal
};

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_SIM_AGENTS_TRAFFIC_LIGHT_VIOLATION_H_
