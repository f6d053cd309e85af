// sim_sampler through its C table (dlopen of the built library).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "tests/unit/plugins/plugin_test_support.h"

namespace trajbench::plugin_test {
namespace {

constexpr double kDt = 0.1;
constexpr int kHistory = 10;
constexpr int kHorizon = 41;
constexpr int kRollouts = 32;

std::vector<Eigen::Vector2d> StraightLane() {
  std::vector<Eigen::Vector2d> points;
  for (int x = 0; x <= 200; x += 2) points.emplace_back(x, 0.0);
  return points;
}

// Two vehicles on one lane: the rear one at (10, 0) doing 15 m/s, the front one at (30, 0) doing
// 5 m/s. Without interaction the rear closes the 20 m gap at 10 m/s, i.e. after 2 s, well inside
// the 4.1 s horizon, so a sampler that ignores the other agent would put their centres together.
TestScene FollowingScene() {
  TestScene scene(kHistory, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {10, 0}, {15, 0});
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {30, 0}, {5, 0});
  scene.AddMovingAgent(TRAJBENCH_AGENT_PEDESTRIAN, {50, 20}, {0, 1.2});
  scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, StraightLane());
  scene.targets = {0};
  return scene;
}

bool SameOutput(const Call& a, const Call& b, int rollout_a, int rollout_b, int agents) {
  for (int slot = 0; slot < agents; ++slot) {
    for (int j = 0; j < kHorizon; ++j) {
      if (std::memcmp(a.At(rollout_a, slot, j), b.At(rollout_b, slot, j), 3 * sizeof(double)) !=
          0) {
        return false;
      }
    }
  }
  return true;
}

TEST(SimSamplerPlugin, HandshakeAndDescribe) {
  LoadedPlugin plugin(SIM_SAMPLER_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  EXPECT_EQ(plugin.api()->abi_major, static_cast<uint32_t>(TRAJBENCH_PLUGIN_ABI_MAJOR));
  const trajbench_plugin_info info = plugin.Describe();
  EXPECT_STREQ(info.name, "sim_sampler");
  EXPECT_STREQ(info.version, "1.0");
  EXPECT_EQ(info.supported_tasks, TRAJBENCH_TASK_SIM_AGENTS);
  EXPECT_NE(info.thread_safe, 0);
}

TEST(SimSamplerPlugin, MarginalIsUnsupported) {
  LoadedPlugin plugin(SIM_SAMPLER_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = FollowingScene();
  Call call(TRAJBENCH_TASK_MARGINAL, kHorizon, kDt, 6, {0});
  EXPECT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_UNSUPPORTED);
  EXPECT_NE(call.message().find("marginal"), std::string::npos) << call.message();
}

TEST(SimSamplerPlugin, DeterministicForASeedAndRolloutsDiffer) {
  LoadedPlugin plugin(SIM_SAMPLER_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = FollowingScene();
  Call first(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, kRollouts, {0, 1, 2}, 7);
  Call second(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, kRollouts, {0, 1, 2}, 7);
  Call other_seed(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, kRollouts, {0, 1, 2}, 8);
  ASSERT_EQ(first.Run(plugin, scene.view()), TRAJBENCH_OK) << first.message();
  ASSERT_EQ(second.Run(plugin, scene.view()), TRAJBENCH_OK) << second.message();
  ASSERT_EQ(other_seed.Run(plugin, scene.view()), TRAJBENCH_OK) << other_seed.message();
  ASSERT_EQ(first.num_modes(), kRollouts);
  for (int r = 0; r < kRollouts; ++r) EXPECT_TRUE(SameOutput(first, second, r, r, 3)) << r;
  EXPECT_FALSE(SameOutput(first, first, 0, 1, 3));
  EXPECT_FALSE(SameOutput(first, other_seed, 0, 0, 3));
  EXPECT_TRUE(first.AllWrittenFinite());
}

TEST(SimSamplerPlugin, FasterRearVehicleNeverReachesTheFrontOne) {
  LoadedPlugin plugin(SIM_SAMPLER_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = FollowingScene();
  Call call(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, kRollouts, {0, 1, 2}, 1);
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_EQ(call.num_modes(), kRollouts);
  double closest = std::numeric_limits<double>::infinity();
  for (int r = 0; r < kRollouts; ++r) {
    for (int j = 0; j < kHorizon; ++j) {
      closest = std::min(closest, (call.Position(r, 0, j) - call.Position(r, 1, j)).norm());
    }
  }
  EXPECT_GE(closest, 2.0);
  // The front vehicle still moves forward: after 4.1 s at >= 0.5 * 5 m/s it is past x = 40.
  for (int r = 0; r < kRollouts; ++r) EXPECT_GT(call.Position(r, 1, kHorizon - 1).x(), 40.0);
  EXPECT_TRUE(call.AllWrittenFinite());
}

}  // namespace
}  // namespace trajbench::plugin_test
