// lane_follow through its C table (dlopen of the built library) on hand-built lane geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/unit/plugins/plugin_test_support.h"

namespace trajbench::plugin_test {
namespace {

constexpr double kDt = 0.1;
constexpr int kHorizon = 30;  // 3 s

// Lane A: the straight from (0, 0) to (20, 0), a point per metre.
std::vector<Eigen::Vector2d> Straight(double x0, double x1) {
  std::vector<Eigen::Vector2d> points;
  for (double x = x0; x <= x1 + 1e-9; x += 1.0) points.emplace_back(x, 0.0);
  return points;
}

// Lane B: a left quarter circle of radius 20 m starting at (20, 0) heading +x, centre (20, 20):
// the point at arc length u is (20 + 20 sin(u / 20), 20 - 20 cos(u / 20)). A point per degree.
std::vector<Eigen::Vector2d> LeftArc() {
  std::vector<Eigen::Vector2d> points;
  for (int degree = 0; degree <= 90; ++degree) {
    const double phi = degree * std::numbers::pi / 180.0;
    points.emplace_back(20.0 + 20.0 * std::sin(phi), 20.0 - 20.0 * std::cos(phi));
  }
  return points;
}

// The agent at (10, 0) moving 10 m/s along +x with constant history (acceleration 0) travels
// 10 m/s * 3 s = 30 m: 10 m to the end of the straight, then 20 m of arc, phi = 20 / 20 = 1 rad.
const Eigen::Vector2d kArcEnd(20.0 + 20.0 * std::sin(1.0), 20.0 - 20.0 * std::cos(1.0));
// On a straight continuation (lane C, (20, 0) to (60, 0)) the same 30 m end at (40, 0).
const Eigen::Vector2d kStraightEnd(40.0, 0.0);

int MostProbableMode(const Call& call) {
  int best = 0;
  for (int m = 1; m < call.num_modes(); ++m) {
    if (call.probability(m) > call.probability(best)) best = m;
  }
  return best;
}

double ProbabilitySum(const Call& call) {
  double sum = 0.0;
  for (int m = 0; m < call.num_modes(); ++m) sum += call.probability(m);
  return sum;
}

TEST(LaneFollowPlugin, HandshakeAndDescribe) {
  LoadedPlugin plugin(LANE_FOLLOW_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  EXPECT_EQ(plugin.api()->abi_major, static_cast<uint32_t>(TRAJBENCH_PLUGIN_ABI_MAJOR));
  const trajbench_plugin_info info = plugin.Describe();
  EXPECT_STREQ(info.name, "lane_follow");
  EXPECT_STREQ(info.version, "1.0");
  EXPECT_EQ(info.supported_tasks, TRAJBENCH_TASK_MARGINAL | TRAJBENCH_TASK_JOINT);
  EXPECT_EQ(info.num_modes, 6);
  EXPECT_NE(info.thread_safe, 0);
}

TEST(LaneFollowPlugin, ConfigModesOutOfRangeIsRejected) {
  LoadedPlugin plugin(LANE_FOLLOW_PATH, R"({"modes": 0})");
  EXPECT_EQ(plugin.create_status(), TRAJBENCH_INVALID_ARGUMENT);
  EXPECT_NE(plugin.error().find("modes"), std::string::npos) << plugin.error();
}

TEST(LaneFollowPlugin, SimAgentsIsUnsupported) {
  LoadedPlugin plugin(LANE_FOLLOW_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(10, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {10, 0}, {10, 0});
  scene.targets = {0};
  Call call(TRAJBENCH_TASK_SIM_AGENTS, kHorizon, kDt, 4, {0});
  EXPECT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_UNSUPPORTED);
  EXPECT_NE(call.message().find("sim-agents"), std::string::npos) << call.message();
}

TEST(LaneFollowPlugin, MostProbableModeFollowsTheCurve) {
  LoadedPlugin plugin(LANE_FOLLOW_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(10, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {10, 0}, {10, 0});
  scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, Straight(0, 20));
  scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, LeftArc());
  scene.targets = {0};
  Call call(TRAJBENCH_TASK_MARGINAL, kHorizon, kDt, 6, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_EQ(call.num_modes(), 6);
  EXPECT_NEAR(ProbabilitySum(call), 1.0, 1e-12);
  const int best = MostProbableMode(call);
  // The polyline (a chord per degree) differs from the circle by < 1 mm over this distance.
  EXPECT_LT((call.Position(best, 0, kHorizon - 1) - kArcEnd).norm(), 0.05);
  // The tangent of the arc at phi = 1 rad points at heading 1 rad.
  EXPECT_NEAR(call.Heading(best, 0, kHorizon - 1), 1.0, 0.02);
  EXPECT_TRUE(call.AllWrittenFinite());
}

TEST(LaneFollowPlugin, SplitGivesOneModePerSuccessor) {
  LoadedPlugin plugin(LANE_FOLLOW_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(10, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {10, 0}, {10, 0});
  scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, Straight(0, 20));
  scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, LeftArc());
  scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, Straight(20, 60));
  scene.targets = {0};
  Call call(TRAJBENCH_TASK_MARGINAL, kHorizon, kDt, 6, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_EQ(call.num_modes(), 6);
  EXPECT_NEAR(ProbabilitySum(call), 1.0, 1e-12);
  // Both branches are equally plausible and at the nominal speed, so they are the two best modes.
  EXPECT_NEAR(call.probability(0), call.probability(1), 1e-12);
  const Eigen::Vector2d end0 = call.Position(0, 0, kHorizon - 1);
  const Eigen::Vector2d end1 = call.Position(1, 0, kHorizon - 1);
  const bool arc_first = (end0 - kArcEnd).norm() < 0.05 && (end1 - kStraightEnd).norm() < 0.05;
  const bool straight_first = (end0 - kStraightEnd).norm() < 0.05 && (end1 - kArcEnd).norm() < 0.05;
  EXPECT_TRUE(arc_first || straight_first)
      << "mode 0 ends at " << end0.transpose() << ", mode 1 at " << end1.transpose();
}

// 1 m left of the straight, the lateral offset decays as exp(-t / 1.5 s): after 3 s it is
// exp(-2) = 0.1353 m while the agent advances 30 m along the lane (straight continuation C).
TEST(LaneFollowPlugin, LateralOffsetDecaysToTheCentreline) {
  LoadedPlugin plugin(LANE_FOLLOW_PATH, R"({"modes": 1})");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(10, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {10, 1}, {10, 0});
  scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, Straight(0, 60));
  scene.targets = {0};
  Call call(TRAJBENCH_TASK_MARGINAL, kHorizon, kDt, 6, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_EQ(call.num_modes(), 1);
  EXPECT_NEAR(call.Position(0, 0, kHorizon - 1).x(), 40.0, 1e-9);
  EXPECT_NEAR(call.Position(0, 0, kHorizon - 1).y(), std::exp(-2.0), 1e-9);
  EXPECT_NEAR(call.Heading(0, 0, kHorizon - 1), 0.0, 1e-12);
}

// 2 m before the start of a straight lane, the agent's arc length on it is -2 m (measured along the
// start tangent), so after 30 m of travel it is at x = 28, not pulled forward to the lane start.
TEST(LaneFollowPlugin, AgentBeforeTheLaneStartDoesNotJump) {
  LoadedPlugin plugin(LANE_FOLLOW_PATH, R"({"modes": 1})");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(10, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {-2, 0}, {10, 0});
  scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, Straight(0, 60));
  scene.targets = {0};
  Call call(TRAJBENCH_TASK_MARGINAL, kHorizon, kDt, 1, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  EXPECT_NEAR(call.Position(0, 0, 0).x(), -1.0, 1e-9);
  EXPECT_NEAR(call.Position(0, 0, kHorizon - 1).x(), 28.0, 1e-9);
  EXPECT_NEAR(call.Position(0, 0, kHorizon - 1).y(), 0.0, 1e-9);
}

// A pedestrian far from any lane: the most probable mode is constant velocity,
// (5 + 1 t, 30 + 0.5 t) at t = (j + 1) 0.1 s.
TEST(LaneFollowPlugin, PedestrianWithoutLaneMovesAtConstantVelocity) {
  LoadedPlugin plugin(LANE_FOLLOW_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(10, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_PEDESTRIAN, {5, 30}, {1, 0.5});
  scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, Straight(0, 20));
  scene.targets = {0};
  Call call(TRAJBENCH_TASK_MARGINAL, kHorizon, kDt, 6, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_EQ(call.num_modes(), 6);
  EXPECT_NEAR(ProbabilitySum(call), 1.0, 1e-12);
  const int best = MostProbableMode(call);
  for (int j = 0; j < kHorizon; ++j) {
    EXPECT_NEAR(call.Position(best, 0, j).x(), 5 + 0.1 * (j + 1), 1e-12) << "step " << j;
    EXPECT_NEAR(call.Position(best, 0, j).y(), 30 + 0.05 * (j + 1), 1e-12) << "step " << j;
  }
}

// Joint: scene mode k holds the k-th mode of each agent; the vehicle's mode 0 follows the arc,
// the pedestrian's mode 0 is constant velocity.
TEST(LaneFollowPlugin, JointCombinesEachAgentsModes) {
  LoadedPlugin plugin(LANE_FOLLOW_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(10, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {10, 0}, {10, 0});
  scene.AddMovingAgent(TRAJBENCH_AGENT_PEDESTRIAN, {5, 30}, {1, 0.5});
  scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, Straight(0, 20));
  scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, LeftArc());
  scene.targets = {0, 1};
  Call call(TRAJBENCH_TASK_JOINT, kHorizon, kDt, 6, {0, 1});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_EQ(call.num_modes(), 6);
  EXPECT_NEAR(ProbabilitySum(call), 1.0, 1e-12);
  EXPECT_LT((call.Position(0, 0, kHorizon - 1) - kArcEnd).norm(), 0.05);
  EXPECT_NEAR(call.Position(0, 1, kHorizon - 1).x(), 8.0, 1e-12);
  EXPECT_NEAR(call.Position(0, 1, kHorizon - 1).y(), 31.5, 1e-12);
}

// A ring road: a circle of radius 50 m around the origin cut into four counter-clockwise quarter
// arcs (a point per 2 degrees), each ending exactly where the next starts with the same heading,
// so the geometric successors form the cycle 0 -> 1 -> 2 -> 3 -> 0.
constexpr double kRingRadius = 50.0;
void AddRing(TestScene& scene) {
  for (int quarter = 0; quarter < 4; ++quarter) {
    std::vector<Eigen::Vector2d> points;
    for (int degree = 90 * quarter; degree <= 90 * (quarter + 1); degree += 2) {
      const double phi = degree * std::numbers::pi / 180.0;
      points.emplace_back(kRingRadius * std::cos(phi), kRingRadius * std::sin(phi));
    }
    scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, points);
  }
}

// The agent at 45 degrees on the ring drives counter-clockwise at 10 m/s with a constant history
// (acceleration 0). 60 s is 600 m, almost two laps: the search must stop (no lane twice) and the
// output stay finite. The nominal mode (speed factor 1, the only path, so the most probable) has
// covered (j + 1) m at step j: at j = 99, 100 m = 2 rad of arc, so it is at angle pi/4 + 2 on the
// circle (chords of 2 degrees are within 50 (1 - cos 1 deg) = 8 mm of it).
TEST(LaneFollowPlugin, RingRoadCycleTerminatesWithFiniteModes) {
  LoadedPlugin plugin(LANE_FOLLOW_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(10, kDt);
  const double start = std::numbers::pi / 4;
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE,
                       {kRingRadius * std::cos(start), kRingRadius * std::sin(start)},
                       {-10.0 * std::sin(start), 10.0 * std::cos(start)});
  AddRing(scene);
  constexpr int kLongHorizon = 600;
  Call call(TRAJBENCH_TASK_MARGINAL, kLongHorizon, kDt, 6, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_EQ(call.num_modes(), 6);
  EXPECT_TRUE(call.AllWrittenFinite());
  EXPECT_NEAR(ProbabilitySum(call), 1.0, 1e-12);
  const int best = MostProbableMode(call);
  const double angle = start + 100.0 / kRingRadius;
  EXPECT_NEAR(call.Position(best, 0, 99).x(), kRingRadius * std::cos(angle), 0.05);
  EXPECT_NEAR(call.Position(best, 0, 99).y(), kRingRadius * std::sin(angle), 0.05);
}

// No map at all: every mode is constant velocity with a speed variant. The nominal (most probable)
// mode of the vehicle at (0, 0) doing (10, 0) is at (10 * 0.1 (j + 1), 0) at step j.
TEST(LaneFollowPlugin, EmptyMapGivesConstantVelocityModes) {
  LoadedPlugin plugin(LANE_FOLLOW_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(10, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {0, 0}, {10, 0});
  Call call(TRAJBENCH_TASK_MARGINAL, kHorizon, kDt, 6, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  ASSERT_EQ(call.num_modes(), 6);
  const int best = MostProbableMode(call);
  for (int j = 0; j < kHorizon; ++j) {
    EXPECT_NEAR(call.Position(best, 0, j).x(), 1.0 * (j + 1), 1e-9) << "step " << j;
    EXPECT_NEAR(call.Position(best, 0, j).y(), 0.0, 1e-9) << "step " << j;
  }
  // Every mode moves along +x only (speed variants of the same direction).
  for (int m = 0; m < call.num_modes(); ++m) {
    EXPECT_NEAR(call.Position(m, 0, kHorizon - 1).y(), 0.0, 1e-9) << "mode " << m;
  }
}

// 20,001 disjoint 1 m lanes: one more than the lane graph accepts.
TEST(LaneFollowPlugin, TooManyLanesIsAnInvalidArgumentNamingTheCount) {
  LoadedPlugin plugin(LANE_FOLLOW_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(10, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {0, 0}, {10, 0});
  for (int lane = 0; lane < 20001; ++lane) {
    scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, {{3.0 * lane, 10.0}, {3.0 * lane + 1.0, 10.0}});
  }
  Call call(TRAJBENCH_TASK_MARGINAL, kHorizon, kDt, 6, {0});
  EXPECT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_INVALID_ARGUMENT);
  EXPECT_NE(call.message().find("20001"), std::string::npos) << call.message();
}

// A lane every 0.5 m along a 2 km straight, each 1 m long: every lane end lies within the 2 m join
// gap of several starts, and the search from the agent must still stay bounded and finite.
TEST(LaneFollowPlugin, DenseOverlappingLanesStayBounded) {
  LoadedPlugin plugin(LANE_FOLLOW_PATH, "{}");
  ASSERT_TRUE(plugin.ok()) << plugin.error();
  TestScene scene(10, kDt);
  scene.AddMovingAgent(TRAJBENCH_AGENT_VEHICLE, {0, 0}, {20, 0});
  for (int lane = 0; lane < 4000; ++lane) {
    scene.AddMapElement(TRAJBENCH_MAP_VEHICLE_LANE, {{0.5 * lane - 1.0, 0.0}, {0.5 * lane, 0.0}});
  }
  Call call(TRAJBENCH_TASK_MARGINAL, 80, kDt, 6, {0});
  ASSERT_EQ(call.Run(plugin, scene.view()), TRAJBENCH_OK) << call.message();
  EXPECT_TRUE(call.AllWrittenFinite());
  EXPECT_NEAR(ProbabilitySum(call), 1.0, 1e-12);
}

}  // namespace
}  // namespace trajbench::plugin_test
