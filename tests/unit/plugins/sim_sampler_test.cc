// sim_sampler through its C table (dlopen of the built library).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>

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

// The host's seed for a scene: the run seed XOR the FNV-1a 64-bit hash of the scene id (offset
// basis 0xcbf29ce484222325, prime 0x100000001b3).
uint64_t HostSeed(uint64_t run_seed, const std::string& scene_id) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (char c : scene_id) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ull;
  }
  return run_seed ^ hash;
}

// Two scenes with the same content but different ids get different host seeds; the plugin must
// use them as given, so their noise differs (hashing the id again would cancel the host's mixing
// and give both scenes the same rollouts).
TEST(SimSamplerPlugin, HostSeedsOfDifferentScenesGiveDifferentRollouts) {
  LoadedPlugin plugin(SIM_SAMPLER_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene first_scene = FollowingScene();
  first_scene.id = "scene-a";
  TestScene second_scene = FollowingScene();
  second_scene.id = "scene-b";
  Call first(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, kRollouts, {0, 1, 2},
             HostSeed(7, first_scene.id));
  Call second(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, kRollouts, {0, 1, 2},
              HostSeed(7, second_scene.id));
  ASSERT_EQ(first.Run(plugin, first_scene.view()), TRAJBENCH_OK) << first.message();
  ASSERT_EQ(second.Run(plugin, second_scene.view()), TRAJBENCH_OK) << second.message();
  for (int r = 0; r < kRollouts; ++r) EXPECT_FALSE(SameOutput(first, second, r, r, 3)) << r;
}

// One scene, seeds 1 and 2: no rollout of one equals the same rollout of the other.
TEST(SimSamplerPlugin, OneSceneWithTwoSeedsDiffersInEveryRollout) {
  LoadedPlugin plugin(SIM_SAMPLER_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = FollowingScene();
  Call first(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, kRollouts, {0, 1, 2}, 1);
  Call second(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, kRollouts, {0, 1, 2}, 2);
  ASSERT_EQ(first.Run(plugin, scene.view()), TRAJBENCH_OK) << first.message();
  ASSERT_EQ(second.Run(plugin, scene.view()), TRAJBENCH_OK) << second.message();
  for (int r = 0; r < kRollouts; ++r) EXPECT_FALSE(SameOutput(first, second, r, r, 3)) << r;
}

// An agent's draws come from its own stream: removing the pedestrian (slot 2) leaves the two
// vehicles' rollouts unchanged. (Also order independence of the collision check: the pedestrian is
// 20 m off the lane, so it never binds either vehicle.)
TEST(SimSamplerPlugin, AnAgentsRolloutsDoNotDependOnOtherSlots) {
  LoadedPlugin plugin(SIM_SAMPLER_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = FollowingScene();
  Call all(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, kRollouts, {0, 1, 2}, 5);
  Call vehicles(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, kRollouts, {0, 1}, 5);
  ASSERT_EQ(all.Run(plugin, scene.view()), TRAJBENCH_OK) << all.message();
  ASSERT_EQ(vehicles.Run(plugin, scene.view()), TRAJBENCH_OK) << vehicles.message();
  for (int r = 0; r < kRollouts; ++r) {
    for (int slot = 0; slot < 2; ++slot) {
      for (int j = 0; j < kHorizon; ++j) {
        EXPECT_EQ(all.Position(r, slot, j), vehicles.Position(r, slot, j))
            << "rollout " << r << " slot " << slot << " step " << j;
      }
    }
  }
}

// Zero output agents: the requested 32 rollouts, each with probability 1/32, nothing else.
TEST(SimSamplerPlugin, ZeroOutputAgentsGivesTheRequestedRollouts) {
  LoadedPlugin plugin(SIM_SAMPLER_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = FollowingScene();
  Call call(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, kRollouts, {}, 3);
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_EQ(call.num_modes(), kRollouts);
  for (int r = 0; r < kRollouts; ++r) EXPECT_DOUBLE_EQ(call.probability(r), 1.0 / kRollouts);
}

// 4,097 output agents: one more than the sampler accepts.
TEST(SimSamplerPlugin, TooManyAgentsIsUnsupportedNamingTheCount) {
  LoadedPlugin plugin(SIM_SAMPLER_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(kHistory, kDt);
  std::vector<int32_t> slots;
  for (int a = 0; a < 4097; ++a) {
    slots.push_back(scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {10.0 * a, 0}, {1, 0}));
  }
  Call call(TRAJBENCH_TASK_SIM_AGENTS, 5, kDt, 2, slots, 3);
  EXPECT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_UNSUPPORTED);
  EXPECT_NE(call.message().find("4097"), std::string::npos) << call.message();
}

// 4,096 agents (the cap) in a 64 x 64 block, 10 m apart, all driving +x at 10 m/s with no map and
// no heading noise, so each keeps its row (rows are 10 m apart, beyond the 2 m band). By the gap
// rule a vehicle never gets closer than its 6 m safe gap to the one ahead in its row (it checks
// that one's position at the start of the step, and that one only moves forward), and the front
// vehicle of a row (largest x) is never bound: after 4.1 s at >= 0.5 x 10 m/s it is past
// 630 + 20.5 m.
TEST(SimSamplerPlugin, ManyAgentsKeepTheirGapsAndTheFrontRowMovesFreely) {
  LoadedPlugin plugin(SIM_SAMPLER_PATH, R"({"heading_sigma": 0})");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(kHistory, kDt);
  std::vector<int32_t> slots;
  for (int row = 0; row < 64; ++row) {
    for (int column = 0; column < 64; ++column) {
      slots.push_back(
          scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {10.0 * column, 10.0 * row}, {10, 0}));
    }
  }
  Call call(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, 2, slots, 3);
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  EXPECT_TRUE(call.AllWrittenFinite());
  double closest = std::numeric_limits<double>::infinity();
  for (int r = 0; r < 2; ++r) {
    for (int row = 0; row < 64; ++row) {
      for (int column = 0; column + 1 < 64; ++column) {
        for (int j = 0; j < kHorizon; ++j) {
          const Eigen::Vector2d rear = call.Position(r, row * 64 + column, j);
          const Eigen::Vector2d front = call.Position(r, row * 64 + column + 1, j);
          closest = std::min(closest, (front - rear).norm());
        }
      }
    }
  }
  EXPECT_GE(closest, 6.0 - 1e-9);
  for (int row = 0; row < 64; ++row) {
    EXPECT_GT(call.Position(0, row * 64 + 63, kHorizon - 1).x(), 630.0 + 0.5 * 41.0)
        << "row " << row;
  }
}

}  // namespace
}  // namespace trajbench::plugin_test
