// Every baseline plugin on malformed views and requests: an error code with a message (or a
// documented fallback), never a crash or a non-finite output.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "tests/unit/plugins/plugin_test_support.h"

namespace trajbench::plugin_test {
namespace {

constexpr double kDt = 0.1;
constexpr int kHistory = 5;
constexpr int kHorizon = 10;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct PluginCase {
  const char* path;
  uint32_t task;  // a task the plugin serves
  int modes;
};

class MalformedViewTest : public ::testing::TestWithParam<PluginCase> {};

TestScene LaneScene() {
  TestScene scene(kHistory, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {10, 5}, {2, -1});
  // A lane through the agent's position (10, 5) at a heading 0.36 rad from the agent's.
  std::vector<Eigen::Vector2d> lane;
  for (int x = 0; x <= 60; x += 5) lane.emplace_back(x, 6.0 - 0.1 * x);
  scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, lane);
  scene.targets = {0};
  return scene;
}

TEST_P(MalformedViewTest, NaNVelocityAndHeadingAtTheCurrentStepStillGiveFiniteOutput) {
  LoadedPlugin plugin(GetParam().path, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = LaneScene();
  scene.agents[0].velocities[kHistory - 1] = Eigen::Vector2d(kNaN, kNaN);
  scene.agents[0].headings[kHistory - 1] = kNaN;
  Call call(GetParam().task, kHorizon, kDt, GetParam().modes, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  EXPECT_TRUE(call.AllWrittenFinite());
}

TEST_P(MalformedViewTest, AgentWithoutValidStepIsAnInvalidArgumentNamingIt) {
  LoadedPlugin plugin(GetParam().path, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = LaneScene();
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {0, 0}, {1, 0});
  scene.agents[1].id = 4242;
  for (uint8_t& v : scene.agents[1].valid) v = 0;
  Call call(GetParam().task, kHorizon, kDt, GetParam().modes, {0, 1});
  EXPECT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_INVALID_ARGUMENT);
  EXPECT_NE(call.message().find("4242"), std::string::npos) << call.message();
}

TEST_P(MalformedViewTest, NonFinitePositionAtAValidStepIsAnInvalidArgument) {
  LoadedPlugin plugin(GetParam().path, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = LaneScene();
  scene.agents[0].positions[kHistory - 1] = Eigen::Vector2d(kNaN, 0);
  Call call(GetParam().task, kHorizon, kDt, GetParam().modes, {0});
  EXPECT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_INVALID_ARGUMENT);
  EXPECT_FALSE(call.message().empty());
}

TEST_P(MalformedViewTest, OutputAgentOutsideTheSceneIsAnInvalidArgument) {
  LoadedPlugin plugin(GetParam().path, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = LaneScene();
  Call call(GetParam().task, kHorizon, kDt, GetParam().modes, {3});
  EXPECT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_INVALID_ARGUMENT);
  EXPECT_NE(call.message().find("agent index 3"), std::string::npos) << call.message();
}

TEST_P(MalformedViewTest, MissingAgentArrayIsAnInvalidArgument) {
  LoadedPlugin plugin(GetParam().path, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = LaneScene();
  trajbench_scene_input view = scene.view();
  view.positions = nullptr;
  Call call(GetParam().task, kHorizon, kDt, GetParam().modes, {0});
  EXPECT_EQ(call.Run(plugin, view), TRAJBENCH_INVALID_ARGUMENT);
  EXPECT_FALSE(call.message().empty());
}

TEST_P(MalformedViewTest, ZeroHorizonIsAnInvalidArgument) {
  LoadedPlugin plugin(GetParam().path, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = LaneScene();
  Call call(GetParam().task, 0, kDt, GetParam().modes, {0});
  EXPECT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_INVALID_ARGUMENT);
}

// A lane whose points are NaN and a history curve with NaN control points are ignored (lane
// skipped, curve replaced by the constant-velocity fallback).
TEST_P(MalformedViewTest, NaNMapPointsAndCurveAreIgnored) {
  LoadedPlugin plugin(GetParam().path, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = LaneScene();
  scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, {{kNaN, 0}, {kNaN, kNaN}});
  TestAgent& agent = scene.agents[0];
  agent.has_curve = true;
  agent.curve_s0 = -0.4;
  agent.curve_s1 = 0.0;
  agent.control_points.assign(6, Eigen::Vector2d(kNaN, 1));
  Call call(GetParam().task, kHorizon, kDt, GetParam().modes, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  EXPECT_TRUE(call.AllWrittenFinite());
}

// A scene dt of 1e-9 s (and 1e-12 s, where 1 s / dt no longer fits an int): the one-second
// acceleration window must be clamped to the history instead of walking ~1e9 steps or
// overflowing. The request's own dt stays 0.1 s.
TEST_P(MalformedViewTest, TinySceneDtReturnsFiniteOutput) {
  LoadedPlugin plugin(GetParam().path, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  for (double scene_dt : {1e-9, 1e-12}) {
    TestScene scene(kHistory, scene_dt);
    scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {10, 5}, {2, -1});
    Call call(GetParam().task, kHorizon, kDt, GetParam().modes, {0});
    ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
    EXPECT_TRUE(call.AllWrittenFinite()) << "scene dt " << scene_dt;
  }
}

// Positions and velocities of 1e150 (finite, far from overflow in every product the baselines
// form over a 1 s horizon): the output must be finite.
TEST_P(MalformedViewTest, HugeFinitePositionsAndVelocitiesGiveFiniteOutput) {
  LoadedPlugin plugin(GetParam().path, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = LaneScene();
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {1e150, 1e150}, {1e150, 1e150});
  scene.AddMovingAgent(TRAJBENCH_AGENT_PEDESTRIAN, {-1e150, 1e150}, {1e150, -1e150});
  Call call(GetParam().task, kHorizon, kDt, GetParam().modes, {0, 1, 2});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  EXPECT_TRUE(call.AllWrittenFinite());
}

// A velocity of 1e308 m/s overflows every extrapolation within 2 s (1e308 x 1.8 > DBL_MAX):
// the documented fallback holds the last known pose, so the output is still finite and the
// well-behaved agent in slot 0 is unaffected (also finite).
TEST_P(MalformedViewTest, OverflowingExtrapolationHoldsTheLastPose) {
  LoadedPlugin plugin(GetParam().path, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = LaneScene();
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {1e150, 1e150}, {1e308, 0});
  Call call(GetParam().task, 20, kDt, GetParam().modes, {0, 1});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  EXPECT_TRUE(call.AllWrittenFinite());
}

// Zero output agents is a valid request: status OK and probabilities summing to 1.
TEST_P(MalformedViewTest, ZeroOutputAgentsGivesOnlyProbabilities) {
  LoadedPlugin plugin(GetParam().path, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = LaneScene();
  Call call(GetParam().task, kHorizon, kDt, GetParam().modes, {});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_GE(call.num_modes(), 1);
  double sum = 0.0;
  for (int m = 0; m < call.num_modes(); ++m) sum += call.probability(m);
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Baselines, MalformedViewTest,
    ::testing::Values(PluginCase{CONSTANT_VELOCITY_PATH, TRAJBENCH_TASK_MARGINAL, 6},
                      PluginCase{POLY_KALMAN_PATH, TRAJBENCH_TASK_MARGINAL, 6},
                      PluginCase{LANE_FOLLOW_PATH, TRAJBENCH_TASK_JOINT, 6},
                      PluginCase{SIM_SAMPLER_PATH, TRAJBENCH_TASK_SIM_AGENTS, 8}));

// The NaN velocity falls back to the finite difference of the last two valid positions:
// (10, 5) - (9.8, 5.1) over 0.1 s = (2, -1), so step j is at (10 + 0.2 (j + 1), 5 - 0.1 (j + 1)).
TEST(MalformedView, ConstantVelocityUsesFiniteDifferenceForNaNVelocity) {
  LoadedPlugin plugin(CONSTANT_VELOCITY_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene = LaneScene();
  scene.agents[0].velocities[kHistory - 1] = Eigen::Vector2d(kNaN, kNaN);
  Call call(TRAJBENCH_TASK_MARGINAL, kHorizon, kDt, 1, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  for (int j = 0; j < kHorizon; ++j) {
    EXPECT_NEAR(call.Position(0, 0, j).x(), 10 + 0.2 * (j + 1), 1e-9) << "step " << j;
    EXPECT_NEAR(call.Position(0, 0, j).y(), 5 - 0.1 * (j + 1), 1e-9) << "step " << j;
  }
}

// The hold fallback, value by value: the agent at (1e150, 1e150) with velocity (1e308, 0) (view
// heading atan2(0, 1e308) = 0) reaches x = 1e150 + 1e308 x 1.8 = inf at step 17 of 20, so its
// whole trajectory is replaced by its last known pose (1e150, 1e150, heading 0) at every step.
TEST(MalformedView, ConstantVelocityHoldsTheLastPoseWhenTheExtrapolationOverflows) {
  LoadedPlugin plugin(CONSTANT_VELOCITY_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(kHistory, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {1e150, 1e150}, {1e308, 0});
  Call call(TRAJBENCH_TASK_MARGINAL, 20, kDt, 1, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  for (int j = 0; j < 20; ++j) {
    EXPECT_EQ(call.Position(0, 0, j), Eigen::Vector2d(1e150, 1e150)) << "step " << j;
    EXPECT_EQ(call.Heading(0, 0, j), 0.0) << "step " << j;
  }
}

// Huge but non-overflowing: x = 1e150 + 1e150 x 0.1 (j + 1) exactly as constant velocity says.
TEST(MalformedView, ConstantVelocityExtrapolatesHugeFiniteValues) {
  LoadedPlugin plugin(CONSTANT_VELOCITY_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(kHistory, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {1e150, 1e150}, {1e150, 1e150});
  Call call(TRAJBENCH_TASK_MARGINAL, kHorizon, kDt, 1, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  for (int j = 0; j < kHorizon; ++j) {
    const double expected = 1e150 * (1.0 + 0.1 * (j + 1));
    EXPECT_NEAR(call.Position(0, 0, j).x() / expected, 1.0, 1e-12) << "step " << j;
    EXPECT_NEAR(call.Position(0, 0, j).y() / expected, 1.0, 1e-12) << "step " << j;
  }
}

}  // namespace
}  // namespace trajbench::plugin_test
