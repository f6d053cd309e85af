#include "datasets/argoverse2/a2_agent_type.h"

#include <gtest/gtest.h>

namespace trajbench::argoverse2 {
namespace {

using scene::AgentType;

TEST(A2AgentTypeTest, DynamicTypes) {
  EXPECT_EQ(A2AgentType("vehicle"), AgentType::kVehicle);
  EXPECT_EQ(A2AgentType("pedestrian"), AgentType::kPedestrian);
  EXPECT_EQ(A2AgentType("cyclist"), AgentType::kCyclist);
  EXPECT_EQ(A2AgentType("motorcyclist"), AgentType::kMotorcyclist);
  EXPECT_EQ(A2AgentType("bus"), AgentType::kBus);
}

TEST(A2AgentTypeTest, StaticTypes) {
  for (const char* type : {"static", "background", "construction", "riderless_bicycle"}) {
    EXPECT_EQ(A2AgentType(type), AgentType::kStatic) << type;
  }
}

TEST(A2AgentTypeTest, UnknownAndOtherStrings) {
  for (const char* type : {"unknown", "", "Vehicle", "tram"}) {
    EXPECT_EQ(A2AgentType(type), AgentType::kUnknown) << type;
  }
}

}  // namespace
}  // namespace trajbench::argoverse2
