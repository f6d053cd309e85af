// constant_velocity through its C table (dlopen of the built library).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "tests/unit/plugins/plugin_test_support.h"

namespace trajbench::plugin_test {
namespace {

constexpr double kDt = 0.1;

TEST(ConstantVelocityPlugin, HandshakeAndDescribe) {
  LoadedPlugin plugin(CONSTANT_VELOCITY_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  EXPECT_EQ(plugin.api()->abi_major, static_cast<uint32_t>(TRAJBENCH_PLUGIN_ABI_MAJOR));
  EXPECT_EQ(plugin.api()->struct_size, sizeof(trajbench_plugin_api));
  const trajbench_plugin_info info = plugin.Describe();
  EXPECT_STREQ(info.name, "constant_velocity");
  EXPECT_STREQ(info.version, "1.0");
  EXPECT_EQ(info.parameter_count, 0);
  EXPECT_EQ(info.supported_tasks,
            TRAJBENCH_TASK_MARGINAL | TRAJBENCH_TASK_JOINT | TRAJBENCH_TASK_SIM_AGENTS);
  EXPECT_EQ(info.num_modes, 1);
  EXPECT_NE(info.thread_safe, 0);
}

TEST(ConstantVelocityPlugin, RejectsUnknownConfigKey) {
  LoadedPlugin plugin(CONSTANT_VELOCITY_PATH, R"({"speed": 3})");
  EXPECT_FALSE(plugin.ok());
  EXPECT_EQ(plugin.create_status(), TRAJBENCH_INVALID_ARGUMENT);
  EXPECT_NE(plugin.error().find("speed"), std::string::npos) << plugin.error();
}

TEST(ConstantVelocityPlugin, UnsupportedTaskIsReported) {
  LoadedPlugin plugin(CONSTANT_VELOCITY_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(5, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {0, 0}, {1, 0});
  scene.targets = {0};
  Call call(8u, 10, kDt, 1, {0});
  EXPECT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_UNSUPPORTED);
  EXPECT_FALSE(call.message().empty());
}

// At (10, 5) with velocity (2, -1): step j is at t = (j + 1) 0.1 s, so at
// (10 + 2 t, 5 - t) = (10 + 0.2 (j + 1), 5 - 0.1 (j + 1)); heading stays atan2(-1, 2).
TEST(ConstantVelocityPlugin, MarginalExtrapolatesTheCurrentVelocity) {
  LoadedPlugin plugin(CONSTANT_VELOCITY_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(5, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {10, 5}, {2, -1});
  scene.targets = {0};
  Call call(TRAJBENCH_TASK_MARGINAL, 30, kDt, 6, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_EQ(call.num_modes(), 1);
  EXPECT_DOUBLE_EQ(call.probability(0), 1.0);
  EXPECT_EQ(call.buffer().num_agents, 1);
  EXPECT_EQ(call.buffer().num_steps, 30);
  for (int j = 0; j < 30; ++j) {
    EXPECT_NEAR(call.Position(0, 0, j).x(), 10 + 0.2 * (j + 1), 1e-12) << "step " << j;
    EXPECT_NEAR(call.Position(0, 0, j).y(), 5 - 0.1 * (j + 1), 1e-12) << "step " << j;
    EXPECT_NEAR(call.Heading(0, 0, j), std::atan2(-1.0, 2.0), 1e-12) << "step " << j;
  }
}

// An agent whose current step is invalid continues from its last valid step: valid until
// t = -0.2 s at (4, 0) moving (1, 0) m/s, so at output step 0 (t = 0.1 s) it is 0.3 s further,
// at (4.3, 0).
TEST(ConstantVelocityPlugin, InvalidCurrentStepContinuesFromLastValidStep) {
  LoadedPlugin plugin(CONSTANT_VELOCITY_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(5, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {4.2, 0}, {1, 0});
  scene.agents[0].valid[3] = 0;
  scene.agents[0].valid[4] = 0;
  scene.targets = {0};
  Call call(TRAJBENCH_TASK_MARGINAL, 5, kDt, 1, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  EXPECT_NEAR(call.Position(0, 0, 0).x(), 4.3, 1e-12);
  EXPECT_NEAR(call.Position(0, 0, 0).y(), 0.0, 1e-12);
}

TEST(ConstantVelocityPlugin, JointPredictsEveryOutputAgentInSlotOrder) {
  LoadedPlugin plugin(CONSTANT_VELOCITY_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(5, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {0, 0}, {1, 0});
  scene.AddMovingAgent(TRAJBENCH_AGENT_PEDESTRIAN, {0, 10}, {0, 1});
  scene.targets = {0, 1};
  Call call(TRAJBENCH_TASK_JOINT, 10, kDt, 6, {1, 0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_EQ(call.num_modes(), 1);
  // Slot 0 is agent 1: (0, 10 + t); slot 1 is agent 0: (t, 0); at step 9, t = 1 s.
  EXPECT_NEAR(call.Position(0, 0, 9).y(), 11.0, 1e-12);
  EXPECT_NEAR(call.Position(0, 1, 9).x(), 1.0, 1e-12);
}

TEST(ConstantVelocityPlugin, SimAgentsRepeatsOneRollout) {
  LoadedPlugin plugin(CONSTANT_VELOCITY_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(5, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {10, 5}, {2, -1});
  scene.AddMovingAgent(TRAJBENCH_AGENT_CYCLIST, {-3, 2}, {0, 4});
  scene.targets = {0};
  constexpr int kRollouts = 4;
  Call call(TRAJBENCH_TASK_SIM_AGENTS, 20, kDt, kRollouts, {0, 1});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_EQ(call.num_modes(), kRollouts);
  for (int r = 0; r < kRollouts; ++r) {
    for (int a = 0; a < 2; ++a) {
      for (int j = 0; j < 20; ++j) {
        EXPECT_EQ(std::memcmp(call.At(r, a, j), call.At(0, a, j), 3 * sizeof(double)), 0);
      }
    }
  }
  // Agent 1 at step 19 (t = 2 s): (-3, 2 + 4 * 2).
  EXPECT_NEAR(call.Position(kRollouts - 1, 1, 19).y(), 10.0, 1e-12);
}

}  // namespace
}  // namespace trajbench::plugin_test
