#include "datasets/scene/agent_type.h"

#include <array>

namespace trajbench::scene {
namespace {

constexpr std::array<std::string_view, kNumAgentTypes> kNames = {
    "vehicle", "pedestrian", "cyclist", "motorcyclist", "bus", "other", "unknown", "static",
};

}  // namespace

std::string_view AgentTypeName(AgentType type) { return kNames[static_cast<int>(type)]; }

std::optional<AgentType> ParseAgentType(std::string_view name) {
  for (int i = 0; i < kNumAgentTypes; ++i) {
    if (kNames[i] == name) return static_cast<AgentType>(i);
  }
  return std::nullopt;
}

}  // namespace trajbench::scene
