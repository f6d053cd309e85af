#include "datasets/scene/agent_type.h"

#include <gtest/gtest.h>

namespace trajbench::scene {
namespace {

TEST(AgentTypeTest, NamesAreTheDocumentedLowerCaseWords) {
  EXPECT_EQ(AgentTypeName(AgentType::kVehicle), "vehicle");
  EXPECT_EQ(AgentTypeName(AgentType::kPedestrian), "pedestrian");
  EXPECT_EQ(AgentTypeName(AgentType::kCyclist), "cyclist");
  EXPECT_EQ(AgentTypeName(AgentType::kMotorcyclist), "motorcyclist");
  EXPECT_EQ(AgentTypeName(AgentType::kBus), "bus");
  EXPECT_EQ(AgentTypeName(AgentType::kOther), "other");
  EXPECT_EQ(AgentTypeName(AgentType::kUnknown), "unknown");
  EXPECT_EQ(AgentTypeName(AgentType::kStatic), "static");
}

TEST(AgentTypeTest, ParseInvertsNameForEveryType) {
  for (int i = 0; i < kNumAgentTypes; ++i) {
    const auto type = static_cast<AgentType>(i);
    EXPECT_EQ(ParseAgentType(AgentTypeName(type)), type) << i;
  }
}

TEST(AgentTypeTest, ParseRejectsOtherStrings) {
  EXPECT_EQ(ParseAgentType("Vehicle"), std::nullopt);
  EXPECT_EQ(ParseAgentType("TYPE_VEHICLE"), std::nullopt);
  EXPECT_EQ(ParseAgentType(""), std::nullopt);
}

}  // namespace
}  // namespace trajbench::scene
