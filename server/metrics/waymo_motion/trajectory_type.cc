#include "server/metrics/waymo_motion/trajectory_type.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "datasets/scene/se2.h"

namespace trajbench::metrics {
namespace {

constexpr double kMaxSpeedForStationary = 2.0;
constexpr double kMaxDisplacementForStationary = 3.0;
constexpr double kMaxLateralDisplacementForStraight = 2.5;
constexpr double kMinLongitudinalDisplacementForUTurn = 0.0;
constexpr double kMaxAbsHeadingChangeForStraight = std::numbers::pi / 6.0;

}  // namespace

std::string_view TrajectoryTypeName(TrajectoryType type) {
  switch (type) {
    case TrajectoryType::kStationary:
      return "STATIONARY";
    case TrajectoryType::kStraight:
      return "STRAIGHT";
    case TrajectoryType::kStraightRight:
      return "STRAIGHT_RIGHT";
    case TrajectoryType::kStraightLeft:
      return "STRAIGHT_LEFT";
    case TrajectoryType::kRightUTurn:
      return "RIGHT_U_TURN";
    case TrajectoryType::kRightTurn:
      return "RIGHT_TURN";
    case TrajectoryType::kLeftUTurn:
      return "LEFT_U_TURN";
    case TrajectoryType::kLeftTurn:
      return "LEFT_TURN";
  }
  return "UNKNOWN";
}

std::optional<TrajectoryType> ClassifyTrajectory(const scene::RawTrack& track, int current_step) {
  const int num_states = static_cast<int>(track.states.size());
  if (current_step < 0 || current_step >= num_states || !track.states[current_step].valid) {
    return std::nullopt;
  }
  int last_valid = -1;
  for (int i = num_states - 1; i > current_step; --i) {
    if (track.states[i].valid) {
      last_valid = i;
      break;
    }
  }
  if (last_valid < 0) {
    return std::nullopt;
  }
  const scene::RawState& start = track.states[current_step];
  const scene::RawState& end = track.states[last_valid];
  const double delta_x = end.x - start.x;
  const double delta_y = end.y - start.y;
  const double displacement = std::hypot(delta_x, delta_y);
  const double heading_change = scene::WrapAngle(end.heading - start.heading);
  const double cos_heading = std::cos(start.heading);
  const double sin_heading = std::sin(start.heading);
  const double along = cos_heading * delta_x + sin_heading * delta_y;
  const double left = -sin_heading * delta_x + cos_heading * delta_y;
  const double max_speed = std::max(std::hypot(start.vx, start.vy), std::hypot(end.vx, end.vy));

  if (max_speed < kMaxSpeedForStationary && displacement < kMaxDisplacementForStationary) {
    return TrajectoryType::kStationary;
  }
  if (std::abs(heading_change) < kMaxAbsHeadingChangeForStraight) {
    if (std::abs(left) < kMaxLateralDisplacementForStraight) {
      return TrajectoryType::kStraight;
    }
    return left < 0.0 ? TrajectoryType::kStraightRight : TrajectoryType::kStraightLeft;
  }
  if (left < 0.0) {
    return along < kMinLongitudinalDisplacementForUTurn ? TrajectoryType::kRightUTurn
                                                        : TrajectoryType::kRightTurn;
  }
  return along < kMinLongitudinalDisplacementForUTurn ? TrajectoryType::kLeftUTurn
                                                      : TrajectoryType::kLeftTurn;
}

TrajectoryType TrajectoryBucket(TrajectoryType type) {
  return type == TrajectoryType::kRightUTurn ? TrajectoryType::kRightTurn : type;
}

}  // namespace trajbench::metrics
