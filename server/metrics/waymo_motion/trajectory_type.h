// The trajectory-type classifier of the WO motion metrics: the mAP is computed per type bucket and
// averaged over the buckets that hold samples.
//
// ClassifyTrajectory compares the state at `current_step` with the last valid state after it
// (searching the whole track, whatever the measurement horizon). It returns nullopt when the
// current state is invalid, no later state is valid, or current_step is outside the track.
// Quantities, with the thresholds of the current public reference (facts of its classifier,
// which replaced an older 5 m / 5 m / -5 m set):
//   displacement d = end - start, rotated into the start heading: dx along, dy to the left;
//   heading change = wrap(end heading - start heading);
//   max speed = max(|v| at start, |v| at end).
//   1. max speed < 2.0 m/s and |d| < 3.0 m                         -> kStationary
//   2. |heading change| < pi / 6: |dy| < 2.5 m -> kStraight, else dy < 0 ? kStraightRight
//                                                                        : kStraightLeft
//   3. dy < 0: dx < 0 m -> kRightUTurn, else kRightTurn
//   4. dx < 0 m -> kLeftUTurn, else kLeftTurn
// TrajectoryBucket merges kRightUTurn into kRightTurn (the reference's buckets), so seven buckets
// can hold samples.
#ifndef TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_TRAJECTORY_TYPE_H_
#define TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_TRAJECTORY_TYPE_H_

#include <optional>
#include <string_view>

#include "datasets/scene/raw_scene.h"

namespace trajbench::metrics {

enum class TrajectoryType {
  kStationary = 0,
  kStraight = 1,
  kStraightRight = 2,
  kStraightLeft = 3,
  kRightUTurn = 4,
  kRightTurn = 5,
  kLeftUTurn = 6,
  kLeftTurn = 7,
};

inline constexpr int kNumTrajectoryTypes = 8;

// Upper-case name as in the reference ("STATIONARY", "STRAIGHT_LEFT", "RIGHT_U_TURN", ...).
std::string_view TrajectoryTypeName(TrajectoryType type);

std::optional<TrajectoryType> ClassifyTrajectory(const scene::RawTrack& track, int current_step);

TrajectoryType TrajectoryBucket(TrajectoryType type);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_TRAJECTORY_TYPE_H_
