#include "datasets/scene/traffic_signal.h"

#include <array>

namespace trajbench::scene {
namespace {

constexpr std::array<std::string_view, 9> kNames = {
    "unknown", "arrow_stop", "arrow_caution", "arrow_go",         "stop",
    "caution", "go",         "flashing_stop", "flashing_caution",
};

}  // namespace

std::string_view TrafficSignalStateName(TrafficSignalState state) {
  const auto index = static_cast<int32_t>(state);
  if (index < 0 || index >= static_cast<int32_t>(kNames.size())) return "invalid";
  return kNames[index];
}

std::optional<TrafficSignalState> ParseTrafficSignalState(std::string_view name) {
  for (int32_t i = 0; i < static_cast<int32_t>(kNames.size()); ++i) {
    if (kNames[i] == name) return static_cast<TrafficSignalState>(i);
  }
  return std::nullopt;
}

bool IsStopState(TrafficSignalState state) {
  return state == TrafficSignalState::kArrowStop || state == TrafficSignalState::kStop;
}

}  // namespace trajbench::scene
