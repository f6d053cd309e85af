// poly_kalman through its C table (dlopen of the built library).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/plugins/plugin_test_support.h"

namespace trajbench::plugin_test {
namespace {

constexpr double kDt = 0.1;
constexpr int kHistory = 10;  // s in [-0.9, 0]
constexpr int kHorizon = 30;

// A straight constant-speed history curve: degree-5 Bernstein control points equally spaced on a
// line, P_n = P_0 + (n / 5) (P_5 - P_0). Since sum_n (n / 5) b_{n,5}(tau) = tau (linear precision),
// c(tau) = P_0 + tau (P_5 - P_0): a line traversed at (P_5 - P_0) / (s1 - s0).
// With P_5 = (20, 10) at s1 = 0 and P_0 = (11, 5.5) at s0 = -0.9: velocity (9, 4.5) / 0.9 = (10,
// 5).
void AddStraightCurveAgent(TestScene& scene) {
  const int a = scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {20, 10}, {10, 5});
  TestAgent& agent = scene.agents[a];
  // The view's own velocity says something else: the prediction must come from the curve.
  for (Eigen::Vector2d& v : agent.velocities) v = Eigen::Vector2d(3, 0);
  agent.has_curve = true;
  agent.curve_s0 = -0.9;
  agent.curve_s1 = 0.0;
  for (int n = 0; n <= 5; ++n) agent.control_points.emplace_back(11 + 1.8 * n, 5.5 + 0.9 * n);
}

TEST(PolyKalmanPlugin, HandshakeAndDescribe) {
  LoadedPlugin plugin(POLY_KALMAN_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  EXPECT_EQ(plugin.api()->abi_major, static_cast<uint32_t>(TRAJBENCH_PLUGIN_ABI_MAJOR));
  const trajbench_plugin_info info = plugin.Describe();
  EXPECT_STREQ(info.name, "poly_kalman");
  EXPECT_STREQ(info.version, "1.0");
  EXPECT_EQ(info.supported_tasks, TRAJBENCH_TASK_MARGINAL | TRAJBENCH_TASK_JOINT);
  EXPECT_EQ(info.num_modes, 6);
  EXPECT_NE(info.thread_safe, 0);
}

TEST(PolyKalmanPlugin, BadConfigIsRejected) {
  LoadedPlugin plugin(POLY_KALMAN_PATH, R"({"speed_sigma": -1})");
  EXPECT_EQ(plugin.create_status(), TRAJBENCH_INVALID_ARGUMENT);
  EXPECT_NE(plugin.error().find("speed_sigma"), std::string::npos) << plugin.error();
}

TEST(PolyKalmanPlugin, SimAgentsIsUnsupported) {
  LoadedPlugin plugin(POLY_KALMAN_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(kHistory, kDt);
  AddStraightCurveAgent(scene);
  scene.targets = {0};
  Call call(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, 2, {0});
  EXPECT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_UNSUPPORTED);
  EXPECT_FALSE(call.message().empty());
}

// Mode 0 (no perturbation) continues the line at (10, 5) m/s:
// (20 + 10 t, 10 + 5 t) at t = (j + 1) 0.1 s, heading atan2(5, 10).
// Weights exp(-(u^2 + w^2) / 2) of (0,0) (1,0) (-1,0) (0,1) (0,-1) (1,1): 1, four times e^-0.5,
// e^-1, so p_0 = 1 / (1 + 4 e^-0.5 + e^-1).
TEST(PolyKalmanPlugin, StraightCurveContinuesTheLine) {
  LoadedPlugin plugin(POLY_KALMAN_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(kHistory, kDt);
  AddStraightCurveAgent(scene);
  scene.targets = {0};
  Call call(TRAJBENCH_TASK_MARGINAL, kHorizon, kDt, 6, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_EQ(call.num_modes(), 6);
  double sum = 0.0;
  for (int m = 0; m < 6; ++m) sum += call.probability(m);
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_NEAR(call.probability(0), 1.0 / (1.0 + 4.0 * std::exp(-0.5) + std::exp(-1.0)), 1e-12);
  for (int j = 0; j < kHorizon; ++j) {
    const double t = (j + 1) * kDt;
    EXPECT_NEAR(call.Position(0, 0, j).x(), 20 + 10 * t, 1e-9) << "step " << j;
    EXPECT_NEAR(call.Position(0, 0, j).y(), 10 + 5 * t, 1e-9) << "step " << j;
    EXPECT_NEAR(call.Heading(0, 0, j), std::atan2(5.0, 10.0), 1e-9) << "step " << j;
  }
  // Mode 1 is +1 speed_sigma (1 m/s) along the same line: after 3 s, (sqrt(125) + 1) * 3 m from
  // (20, 10).
  const Eigen::Vector2d end = call.Position(1, 0, kHorizon - 1) - Eigen::Vector2d(20, 10);
  EXPECT_NEAR(end.norm(), (std::sqrt(125.0) + 1.0) * 3.0, 1e-9);
  EXPECT_TRUE(call.AllWrittenFinite());
}

// Without a curve the agent moves at the view's velocity, here (3, 0): mode 0 at (20 + 3 t, 10).
TEST(PolyKalmanPlugin, NoCurveFallsBackToConstantVelocity) {
  LoadedPlugin plugin(POLY_KALMAN_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(kHistory, kDt);
  AddStraightCurveAgent(scene);
  scene.agents[0].has_curve = false;
  for (double& h : scene.agents[0].headings) h = 0.0;
  scene.targets = {0};
  Call call(TRAJBENCH_TASK_JOINT, kHorizon, kDt, 6, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  for (int j = 0; j < kHorizon; ++j) {
    const double t = (j + 1) * kDt;
    EXPECT_NEAR(call.Position(0, 0, j).x(), 20 + 3 * t, 1e-9) << "step " << j;
    EXPECT_NEAR(call.Position(0, 0, j).y(), 10, 1e-9) << "step " << j;
  }
}

// A curve whose interval is 1e-300 s long: its derivatives (scaled by 1 / (s1 - s0)) overflow, so
// the plugin must ignore it and fall back to the view's last step, here (0, 0) moving (10, 0) with
// no acceleration: mode 0 (no perturbation) is at (10 * 0.1 (j + 1), 0) = (j + 1, 0).
TEST(PolyKalmanPlugin, DegenerateCurveIntervalFallsBackToTheView) {
  LoadedPlugin plugin(POLY_KALMAN_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(kHistory, kDt);
  const int a = scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {0, 0}, {10, 0});
  TestAgent& agent = scene.agents[a];
  agent.has_curve = true;
  agent.curve_s0 = 0.0;
  agent.curve_s1 = 1e-300;
  for (int n = 0; n <= 5; ++n) agent.control_points.emplace_back(n, 0.5 * n);
  Call call(TRAJBENCH_TASK_MARGINAL, kHorizon, kDt, 6, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  EXPECT_TRUE(call.AllWrittenFinite());
  for (int j = 0; j < kHorizon; ++j) {
    EXPECT_NEAR(call.Position(0, 0, j).x(), j + 1.0, 1e-9) << "step " << j;
    EXPECT_NEAR(call.Position(0, 0, j).y(), 0.0, 1e-9) << "step " << j;
  }
}

}  // namespace
}  // namespace trajbench::plugin_test
