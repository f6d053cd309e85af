#include "datasets/argoverse2/a2_agent_type.h"

#include <array>
#include <string_view>

namespace trajbench::argoverse2 {
namespace {

using scene::AgentType;

struct NamedType {
  std::string_view name;
  AgentType type;
};

constexpr std::array<NamedType, 9> kTypes = {{
    {"vehicle", AgentType::kVehicle},
    {"pedestrian", AgentType::kPedestrian},
    {"cyclist", AgentType::kCyclist},
    {"motorcyclist", AgentType::kMotorcyclist},
    {"bus", AgentType::kBus},
    {"static", AgentType::kStatic},
    {"background", AgentType::kStatic},
    {"construction", AgentType::kStatic},
    {"riderless_bicycle", AgentType::kStatic},
}};

}  // namespace

AgentType A2AgentType(const std::string& a2_object_type) {
  for (const NamedType& named : kTypes) {
    if (named.name == a2_object_type) return named.type;
  }
  return AgentType::kUnknown;
}

}  // namespace trajbench::argoverse2
