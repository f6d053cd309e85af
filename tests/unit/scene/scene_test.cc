#include "datasets/scene/scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

namespace trajbench::scene {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr int kHistory = 3;
constexpr int kFuture = 2;

AgentHistory History(int64_t id) {
  AgentHistory agent;
  agent.id = id;
  agent.native_id = std::to_string(id);
  agent.type = AgentType::kVehicle;
  agent.positions = StepPoints::Zero(kHistory, 2);
  agent.velocities = StepPoints::Zero(kHistory, 2);
  agent.headings = Eigen::VectorXd::Zero(kHistory);
  agent.valid = StepMask::Constant(kHistory, true);
  agent.history_curve.control_points = ControlPoints::Zero(kHistoryCurveDegree + 1, 2);
  agent.history_curve.s0 = -0.2;
  agent.history_curve.s1 = 0.0;
  return agent;
}

AgentFuture Future() {
  AgentFuture future;
  future.positions = StepPoints::Zero(kFuture, 2);
  future.velocities = StepPoints::Zero(kFuture, 2);
  future.headings = Eigen::VectorXd::Zero(kFuture);
  future.valid = StepMask::Constant(kFuture, true);
  future.length = 4.8;
  future.width = 2.0;
  future.height = 1.0;
  return future;
}

// Two agents (ids 7 and 9), 3 history and 2 future steps, one lane with one cubic piece.
Scene ValidScene() {
  Scene scene;
  scene.input.scene_id = "s1";
  scene.input.dt = 0.1;
  scene.input.current_step = 49;
  scene.input.num_history_steps = kHistory;
  scene.input.agents = {History(7), History(9)};
  scene.input.target_agents = {1};
  MapElement lane;
  lane.id = 100;
  lane.type = MapElementType::kVehicleLane;
  lane.polyline = Polyline({{0.0, 0.0}, {10.0, 0.0}});
  lane.pieces.push_back({ControlPoints::Zero(kMapPieceDegree + 1, 2), 0.0, 10.0});
  scene.input.map = {lane};
  scene.truth.num_future_steps = kFuture;
  scene.truth.agents = {Future(), Future()};
  scene.truth.evaluated_agents = {0, 1};
  return scene;
}

void ExpectInvalid(const Scene& scene, const std::string& fragment) {
  const absl::Status status = ValidateScene(scene);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << fragment;
  EXPECT_THAT(status.message(), AllOf(HasSubstr("scene 's1'"), HasSubstr(fragment)));
}

TEST(SceneTest, InputAndTruthAreDistinctTypes) {
  static_assert(!std::is_same_v<SceneInput, SceneTruth>);
  static_assert(!std::is_convertible_v<SceneTruth, SceneInput>);
  static_assert(!std::is_convertible_v<SceneInput, SceneTruth>);
}

TEST(SceneTest, ValidScenePasses) {
  const Scene scene = ValidScene();
  EXPECT_TRUE(ValidateSceneInput(scene.input).ok());
  EXPECT_TRUE(ValidateScene(scene).ok());
}

TEST(SceneTest, HistoryCurveMayBeAbsent) {
  Scene scene = ValidScene();
  scene.input.agents[0].history_curve = BernsteinPiece{};
  scene.input.agents[0].history_curve.control_points.resize(0, 2);
  EXPECT_TRUE(ValidateScene(scene).ok());
}

TEST(SceneTest, InvalidStepsMayHoldNonFiniteValues) {
  Scene scene = ValidScene();
  scene.input.agents[0].valid[1] = false;
  scene.input.agents[0].positions(1, 0) = std::nan("");
  scene.truth.agents[1].valid[0] = false;
  scene.truth.agents[1].headings[0] = std::nan("");
  EXPECT_TRUE(ValidateScene(scene).ok());
}

TEST(SceneTest, RejectsBadDt) {
  Scene scene = ValidScene();
  scene.input.dt = 0.0;
  ExpectInvalid(scene, "dt 0 must be finite and > 0");
}

TEST(SceneTest, RejectsHistoryCounts) {
  Scene no_history = ValidScene();
  no_history.input.num_history_steps = 0;
  ExpectInvalid(no_history, "num_history_steps 0 < 1");
  Scene early = ValidScene();
  early.input.current_step = 1;  // history would start at native step -1
  ExpectInvalid(early, "current_step 1 leaves no room for 3 history steps");
}

TEST(SceneTest, RejectsHistoryArrayOfWrongLength) {
  Scene positions = ValidScene();
  positions.input.agents[1].positions = StepPoints::Zero(kHistory - 1, 2);
  ExpectInvalid(positions, "agent 1 (id '9') history: positions has 2 rows, expected 3");
  Scene valid = ValidScene();
  valid.input.agents[0].valid = StepMask::Constant(kHistory + 1, true);
  ExpectInvalid(valid, "agent 0 (id '7') history: valid has 4 rows, expected 3");
}

TEST(SceneTest, RejectsNonFiniteValueAtValidHistoryStep) {
  Scene scene = ValidScene();
  scene.input.agents[0].headings[2] = std::numeric_limits<double>::infinity();
  ExpectInvalid(scene, "agent 0 (id '7') history step 2: valid step with a non-finite heading");
}

TEST(SceneTest, RejectsRepeatedAgentId) {
  Scene scene = ValidScene();
  scene.input.agents[1].id = 7;
  ExpectInvalid(scene, "repeats the id 7");
}

TEST(SceneTest, RejectsBadHistoryCurveInterval) {
  Scene scene = ValidScene();
  scene.input.agents[1].history_curve.s0 = 0.0;
  ExpectInvalid(scene, "agent 1 (id '9') history curve: interval [0, 0]");
}

TEST(SceneTest, RejectsTargetIndices) {
  Scene out_of_range = ValidScene();
  out_of_range.input.target_agents = {2};
  ExpectInvalid(out_of_range, "target_agents[0] = 2 is not an agent index (2 agents)");
  Scene repeated = ValidScene();
  repeated.input.target_agents = {1, 1};
  ExpectInvalid(repeated, "target_agents[1] repeats agent 1");
}

TEST(SceneTest, RejectsMapPieceWithoutControlPoints) {
  Scene scene = ValidScene();
  scene.input.map[0].pieces[0].control_points.resize(0, 2);
  ExpectInvalid(scene, "map element 0 (id 100) piece 0: no control points");
}

TEST(SceneTest, RejectsTruthAgentCountMismatch) {
  Scene scene = ValidScene();
  scene.truth.agents.pop_back();
  ExpectInvalid(scene, "truth has 1 agents, input has 2");
}

TEST(SceneTest, RejectsFutureArrayOfWrongLength) {
  Scene scene = ValidScene();
  scene.truth.agents[0].velocities = StepPoints::Zero(kFuture + 3, 2);
  ExpectInvalid(scene, "agent 0 (id '7') future: velocities has 5 rows, expected 2");
}

TEST(SceneTest, RejectsNoFutureSteps) {
  Scene scene = ValidScene();
  scene.truth.num_future_steps = 0;
  ExpectInvalid(scene, "num_future_steps 0 < 1");
}

TEST(SceneTest, RejectsNonFiniteFuturePosition) {
  Scene scene = ValidScene();
  scene.truth.agents[1].positions(1, 1) = std::nan("");
  ExpectInvalid(scene, "agent 1 (id '9') future step 1: valid step with a non-finite position");
}

TEST(SceneTest, RejectsNegativeBoxSize) {
  Scene scene = ValidScene();
  scene.truth.agents[1].width = -1.0;
  ExpectInvalid(scene, "agent 1 (id '9'): box width -1 must be finite and >= 0");
}

TEST(SceneTest, RejectsEvaluatedIndexOutOfRange) {
  Scene scene = ValidScene();
  scene.truth.evaluated_agents = {0, -1};
  ExpectInvalid(scene, "evaluated_agents[1] = -1 is not an agent index");
}

TEST(SceneTest, TrafficLightsCoverHistoryAndFuture) {
  Scene scene = ValidScene();
  scene.truth.map.traffic_lights.resize(kHistory + kFuture);
  EXPECT_TRUE(ValidateScene(scene).ok());
  scene.truth.map.traffic_lights.resize(kFuture);
  ExpectInvalid(scene, "traffic_lights has 2 steps, expected 0 or 5");
}

}  // namespace
}  // namespace trajbench::scene
