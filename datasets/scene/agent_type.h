// The homogenized agent taxonomy shared by A2 and WO (thesis 4.3): every dataset-native type maps
// onto exactly one of these.
#ifndef TRAJBENCH_DATASETS_SCENE_AGENT_TYPE_H_
#define TRAJBENCH_DATASETS_SCENE_AGENT_TYPE_H_

#include <optional>
#include <string_view>

namespace trajbench::scene {

enum class AgentType {
  kVehicle,
  kPedestrian,
  kCyclist,
  kMotorcyclist,
  kBus,
  kOther,
  kUnknown,
  kStatic,
};

inline constexpr int kNumAgentTypes = 8;

// Lower-case stable name ("vehicle", "pedestrian", ...), used in files, JSON and the wire format.
std::string_view AgentTypeName(AgentType type);

// Inverse of AgentTypeName; nullopt for any other string.
std::optional<AgentType> ParseAgentType(std::string_view name);

}  // namespace trajbench::scene

#endif  // TRAJBENCH_DATASETS_SCENE_AGENT_TYPE_H_
