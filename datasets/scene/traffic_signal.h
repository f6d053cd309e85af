// Traffic-signal states of a lane, numbered exactly as WO's TrafficSignalLaneState.State
// (scenario.proto), so that a reader can store the wire value with a static_cast: values outside
// the list survive unchanged (the underlying type is fixed). A2 has no traffic signals.
#ifndef TRAJBENCH_DATASETS_SCENE_TRAFFIC_SIGNAL_H_
#define TRAJBENCH_DATASETS_SCENE_TRAFFIC_SIGNAL_H_

#include <cstdint>
#include <optional>
#include <string_view>

namespace trajbench::scene {

enum class TrafficSignalState : int32_t {
  kUnknown = 0,
  kArrowStop = 1,
  kArrowCaution = 2,
  kArrowGo = 3,
  kStop = 4,
  kCaution = 5,
  kGo = 6,
  kFlashingStop = 7,
  kFlashingCaution = 8,
};

// Lower-case stable name ("unknown", "arrow_stop", ..., "flashing_caution"); "invalid" for a value
// outside the list.
std::string_view TrafficSignalStateName(TrafficSignalState state);

// Inverse of TrafficSignalStateName for the nine listed states; nullopt otherwise.
std::optional<TrafficSignalState> ParseTrafficSignalState(std::string_view name);

// The states that forbid entering the lane in the Sim Agents traffic-light check: kArrowStop and
// kStop (not kFlashingStop).
bool IsStopState(TrafficSignalState state);

}  // namespace trajbench::scene

#endif  // TRAJBENCH_DATASETS_SCENE_TRAFFIC_SIGNAL_H_
