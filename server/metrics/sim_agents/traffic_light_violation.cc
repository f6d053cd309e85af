#include "server/metrics/sim_agents/traffic_light_violation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trajbench::metrics {
namespace {

float DivideNoNan(float numerator, float denominator) {
  return denominator == 0.0f ? 0.0f : numerator / denominator;
}

}  // namespace

TrafficLightViolationChecker::TrafficLightViolationChecker(const SimAgentsLog& log,
                                                           const FeatureOptions& options)
    : options_(options), num_steps_(static_cast<int>(log.signal_states.size())) {
  size_t longest = 0;
  for (const SignalLane& lane : log.signal_lanes) {
    if (lane.centerline.size() >= 2) longest = std::max(longest, lane.centerline.size());
  }
  if (num_steps_ == 0 || longest == 0) return;
  // Padded lane array: segment i joins points i and i + 1, a missing point being (0, 0).
  for (const SignalLane& lane : log.signal_lanes) {
    const Polyline3f& points = lane.centerline;
    if (points.size() < 2) continue;
    const size_t count = options_.traffic_light_start_point_mask
                             ? std::min(points.size(), longest - 1)
                             : points.size() - 1;
    std::vector<LaneSegment> segments;
    segments.reserve(count);
    for (size_t i = 0; i < count; ++i) {
      const Eigen::Vector2f start = points[i].head<2>();
      const Eigen::Vector2f end = i + 1 < points.size() ? Eigen::Vector2f(points[i + 1].head<2>())
                                                        : Eigen::Vector2f::Zero();
      segments.push_back(LaneSegment{start, end - start});
    }
    lane_ids_.push_back(lane.id);
    lane_segments_.push_back(std::move(segments));
  }
  // Signals: every lane id that has a state at some step and exists among the lanes.
  std::vector<int> signal_lane_index;
  for (const std::vector<SignalState>& states : log.signal_states) {
    for (const SignalState& state : states) {
      if (std::find(signal_lane_ids_.begin(), signal_lane_ids_.end(), state.lane_id) !=
          signal_lane_ids_.end()) {
        continue;
      }
      const auto lane = std::find(lane_ids_.begin(), lane_ids_.end(), state.lane_id);
      if (lane == lane_ids_.end()) continue;
      signal_lane_ids_.push_back(state.lane_id);
      signal_lane_index.push_back(static_cast<int>(lane - lane_ids_.begin()));
    }
  }
  const size_t num_signals = signal_lane_ids_.size();
  if (num_signals == 0) return;
  signals_.resize(static_cast<size_t>(num_steps_) * num_signals);
  for (int step = 0; step < num_steps_; ++step) {
    for (size_t j = 0; j < num_signals; ++j) {
      scene::TrafficSignalState state = scene::TrafficSignalState::kUnknown;
      Eigen::Vector2f stop_point = Eigen::Vector2f::Zero();
      for (const SignalState& s : log.signal_states[step]) {
        if (s.lane_id != signal_lane_ids_[j]) continue;
        state = s.state;  // a repeated lane id: the last entry wins
        stop_point = s.stop_point.head<2>();
      }
      SignalAtStep& signal = signals_[step * num_signals + j];
      signal.stop = scene::IsStopState(state);
      const int lane = signal_lane_index[j];
      const LaneSegment& fence = lane_segments_[lane][NearestSegmentOfLane(lane, stop_point)];
      signal.fence_start = fence.start;
      signal.fence_direction = fence.start_to_end;
      signal.fence_length_squared = fence.start_to_end.dot(fence.start_to_end);
      signal.stop_point_t = ProjectionOnFence(signal, stop_point.x(), stop_point.y());
    }
  }
  active_ = true;
}

float TrafficLightViolationChecker::LaneDistance(const Eigen::Vector2f& point,
                                                 const LaneSegment& segment) const {
  const Eigen::Vector2f start_to_point = point - segment.start;
  const Eigen::Vector2f& se = segment.start_to_end;
  const float t = std::clamp(DivideNoNan(start_to_point.x() * se.x() + start_to_point.y() * se.y(),
                                         se.x() * se.x() + se.y() * se.y()),
                             0.0f, 1.0f);
  // Quirk 6: the reference adds the projection instead of subtracting it.
  const float sign = options_.traffic_light_plus_distance ? 1.0f : -1.0f;
  const float dx = start_to_point.x() + sign * se.x() * t;
  const float dy = start_to_point.y() + sign * se.y() * t;
  return std::sqrt(dx * dx + dy * dy);
}

int TrafficLightViolationChecker::NearestSegmentOfLane(int lane,
                                                       const Eigen::Vector2f& point) const {
  int best = 0;
  float best_distance = std::numeric_limits<float>::infinity();
  const std::vector<LaneSegment>& segments = lane_segments_[lane];
  for (size_t i = 0; i < segments.size(); ++i) {
    const float d = LaneDistance(point, segments[i]);
    if (d < best_distance) {
      best_distance = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

int TrafficLightViolationChecker::NearestLane(float x, float y) const {
  const Eigen::Vector2f point(x, y);
  int best = 0;
  float best_distance = std::numeric_limits<float>::infinity();
  for (size_t lane = 0; lane < lane_segments_.size(); ++lane) {
    for (const LaneSegment& segment : lane_segments_[lane]) {
      const float d = LaneDistance(point, segment);
      if (d < best_distance) {
        best_distance = d;
        best = static_cast<int>(lane);
      }
    }
  }
  return best;
}

float TrafficLightViolationChecker::ProjectionOnFence(const SignalAtStep& signal, float x,
                                                      float y) const {
  const float px = x - signal.fence_start.x(), py = y - signal.fence_start.y();
  return DivideNoNan(px * signal.fence_direction.x() + py * signal.fence_direction.y(),
                     signal.fence_length_squared);
}

void TrafficLightViolationChecker::Violations(std::span<const float> x, std::span<const float> y,
                                              std::span<const uint8_t> valid, int first_step,
                                              std::span<uint8_t> out) const {
  if (!active_) return;
  const size_t num_signals = signal_lane_ids_.size();
  const int steps = std::min(num_steps_, static_cast<int>(x.size()));
  for (int t = std::max(first_step, 1); t < steps; ++t) {
    if (!valid[t]) continue;
    int nearest_lane = -1;
    for (size_t j = 0; j < num_signals; ++j) {
      const SignalAtStep& now = signals_[t * num_signals + j];
      if (!now.stop) continue;
      const SignalAtStep& before = signals_[(t - 1) * num_signals + j];
      const bool was_behind = ProjectionOnFence(before, x[t - 1], y[t - 1]) < before.stop_point_t;
      const bool is_ahead = ProjectionOnFence(now, x[t], y[t]) > now.stop_point_t;
      if (!was_behind || !is_ahead) continue;
      // The nearest lane is needed only now that a crossing on a red signal happened.
      if (nearest_lane < 0) nearest_lane = NearestLane(x[t], y[t]);
      if (lane_ids_[nearest_lane] == signal_lane_ids_[j]) {
        out[t] = 1;
        break;
      }
    }
  }
}

}  // namespace trajbench::metrics
