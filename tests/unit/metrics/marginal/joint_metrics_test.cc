#include "server/metrics/marginal/joint_metrics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tests/unit/metrics/marginal/scene_builder.h"

namespace trajbench::metrics {
namespace {

using test_scenes::Line;
using test_scenes::MakePrediction;
using test_scenes::MakeScene;
using test_scenes::SetFuture;
using test_scenes::SetMode;
using ::testing::HasSubstr;

constexpr int kSteps = 4;

const MetricValue& Entry(const SceneMetrics& metrics, const std::string& key) {
  static const MetricValue kMissing{std::numeric_limits<double>::quiet_NaN(), 1.0};
  const auto it = metrics.values.find(key);
  EXPECT_NE(it, metrics.values.end()) << "missing " << key;
  return it == metrics.values.end() ? kMissing : it->second;
}

std::vector<Eigen::Vector2d> Constant(double x, double y) { return Line(kSteps, x, y, 0, 0); }

// Three evaluated agents over 4 steps: truth of agent 0 at the origin, agent 1 at (10, 0), agent 2
// at (0, 10) with its last step invalid (3 valid steps). 11 valid agent-steps in all. The
// prediction lists the agents as {2, 0, 1} (slots differ from scene indices).
// Mode 0 (p 0.2): every agent 1 m off at every step.
//   scene ADE 11/11 = 1; scene FDE mean(1, 1) = 1.
// Mode 1 (p 0.5, the top mode): agent 0 3 m off, agents 1 and 2 exact.
//   scene ADE 12/11; scene FDE mean(3, 0) = 1.5; actor 0 misses (3 > 2).
// Mode 2 (p 0.3): agent 0 4, 4, 4, 0 m off (ADE 3, FDE 0); agent 1 4, 4, 4, 0.5 m off (ADE 3.125,
//   FDE 0.5); agent 2 exact. Scene ADE 24.5/11; scene FDE 0.25; mean actor ADE 3.0625; no miss.
struct ThreeAgents {
  scene::Scene scene = MakeScene("joint", 3, kSteps);
  Prediction prediction = MakePrediction({2, 0, 1}, kSteps, {0.2, 0.5, 0.3});
  ThreeAgents() {
    SetFuture(scene, 1, Constant(10, 0));
    SetFuture(scene, 2, Constant(0, 10));
    scene.truth.agents[2].valid(kSteps - 1) = false;
    // Slots: 0 = agent 2, 1 = agent 0, 2 = agent 1.
    SetMode(prediction, 0, 1, Constant(1, 0));
    SetMode(prediction, 0, 2, Constant(11, 0));
    SetMode(prediction, 0, 0, Constant(1, 10));
    SetMode(prediction, 1, 1, Constant(0, -3));
    SetMode(prediction, 1, 2, Constant(10, 0));
    SetMode(prediction, 1, 0, Constant(0, 10));
    SetMode(prediction, 2, 1, {{4, 0}, {4, 0}, {4, 0}, {0, 0}});
    SetMode(prediction, 2, 2, {{10, 4}, {10, 4}, {10, 4}, {10.5, 0}});
    SetMode(prediction, 2, 0, Constant(0, 10));
  }
};

TEST(ScoreJoint, ThesisSceneErrorsPickTheBestModeForTheWholeScene) {
  const ThreeAgents f;
  const absl::StatusOr<SceneMetrics> metrics = ScoreJoint(f.scene, f.prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_NEAR(Entry(*metrics, "minSADE1").value(), 12.0 / 11.0, 1e-12);
  EXPECT_NEAR(Entry(*metrics, "minSFDE1").value(), 1.5, 1e-12);
  // Independent minima: ADE from mode 0, FDE from mode 2.
  EXPECT_NEAR(Entry(*metrics, "minSADE6").value(), 1.0, 1e-12);
  EXPECT_NEAR(Entry(*metrics, "minSFDE6").value(), 0.25, 1e-12);
}

TEST(ScoreJoint, A2MultiWorldMetricsUseTheLowestMeanFdeWorld) {
  const ThreeAgents f;
  const absl::StatusOr<SceneMetrics> metrics = ScoreJoint(f.scene, f.prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  // Best world = mode 2 (mean FDE 0.25); its mean actor ADE (agents 0 and 1) is 3.0625.
  EXPECT_NEAR(Entry(*metrics, "avgMinFDE6").value(), 0.25, 1e-12);
  EXPECT_NEAR(Entry(*metrics, "avgMinADE6").value(), 3.0625, 1e-12);
  // Brier: 0.25 + (1 - 0.3)^2 = 0.74.
  EXPECT_NEAR(Entry(*metrics, "avgBrierMinFDE6").value(), 0.74, 1e-12);
  // actorMR is pooled: 0 missed of 2 actors (agent 2 has no valid last step).
  EXPECT_EQ(Entry(*metrics, "actorMR6").sum, 0.0);
  EXPECT_EQ(Entry(*metrics, "actorMR6").weight, 2.0);
}

TEST(ScoreJoint, ActorMissesAreCountedInTheBestWorld) {
  // Keep only modes 0 and 1: the best world is mode 0 (mean FDE 1 < 1.5), nobody misses; with
  // the threshold at 0.5 both actors (FDE 1) miss.
  ThreeAgents f;
  Prediction two = MakePrediction({2, 0, 1}, kSteps, {0.4, 0.6});
  std::copy(f.prediction.values.begin(), f.prediction.values.begin() + 2 * 3 * kSteps * 3,
            two.values.begin());
  JointOptions options;
  options.miss_threshold = 0.5;
  const absl::StatusOr<SceneMetrics> metrics = ScoreJoint(f.scene, two, options);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_EQ(Entry(*metrics, "actorMR6").sum, 2.0);
  EXPECT_EQ(Entry(*metrics, "actorMR6").weight, 2.0);
  EXPECT_NEAR(Entry(*metrics, "avgMinFDE6").value(), 1.0, 1e-12);
  EXPECT_NEAR(Entry(*metrics, "avgBrierMinFDE6").value(), 1.0 + 0.36, 1e-12);
}

TEST(ScoreJoint, NoCollisionInTheFixtureAndDiversityOverAllModes) {
  const ThreeAgents f;
  const absl::StatusOr<SceneMetrics> metrics = ScoreJoint(f.scene, f.prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  // 3 modes x 3 agents, every pair of centres >= 3 m apart at every step.
  EXPECT_EQ(Entry(*metrics, "collision_rate").sum, 0.0);
  EXPECT_EQ(Entry(*metrics, "collision_rate").weight, 9.0);
  // Finals. Agent 0: (1, 0), (0, -3), (0, 0): distances sqrt(10), 1, 3.
  // Agent 1: (11, 0), (10, 0), (10.5, 0): 1, 0.5, 0.5. Agent 2: (1, 10), (0, 10), (0, 10): 1, 1, 0.
  // Means (sqrt(10) + 4) / 3, 2 / 3, 2 / 3; over agents (sqrt(10) + 8) / 9.
  EXPECT_NEAR(Entry(*metrics, "diversity").value(), (std::sqrt(10.0) + 8.0) / 9.0, 1e-12);
  // No road edges in the scene: no off-road rate.
  EXPECT_EQ(metrics->values.count("offroad_rate"), 0u);
}

TEST(ScoreJoint, CollisionsNeedTheSameStepAndStrictlyLessThanOneMetre) {
  // Agents 0 and 1 evaluated, agent 2 predicted but not evaluated; 3 steps.
  scene::Scene scene = MakeScene("collide", 3, 3);
  scene.truth.evaluated_agents = {0, 1};
  Prediction prediction = MakePrediction({0, 1, 2}, 3, {0.5, 0.5});
  // Mode 0: agent 1 comes within 0.99 m of agent 0 at step 1 -> both collide.
  SetMode(prediction, 0, 0, {{0, 0}, {0, 0}, {0, 0}});
  SetMode(prediction, 0, 1, {{5, 5}, {0.99, 0}, {5, 5}});
  SetMode(prediction, 0, 2, {{20, 20}, {20, 20}, {20, 20}});
  // Mode 1: agent 1 exactly 1 m from agent 0 at step 1 (no), then at agent 0's earlier position
  // at step 2 while agent 0 has moved (no); agent 2 comes within 0.5 m of agent 0 at step 2 ->
  // agent 0 collides. Agent 2 is not evaluated, so it adds no pair.
  SetMode(prediction, 1, 0, {{0, 0}, {0, 0}, {-5, 0}});
  SetMode(prediction, 1, 1, {{5, 5}, {1, 0}, {0, 0}});
  SetMode(prediction, 1, 2, {{20, 20}, {20, 20}, {-5, 0.5}});
  const absl::StatusOr<SceneMetrics> metrics = ScoreJoint(scene, prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_EQ(Entry(*metrics, "collision_rate").sum, 3.0);
  EXPECT_EQ(Entry(*metrics, "collision_rate").weight, 4.0);
}

TEST(ScoreJoint, OnlyTheTopSixModesCountForCollisions) {
  // 7 modes; the least probable one (mode 6) has the two agents on top of each other.
  scene::Scene scene = MakeScene("seven", 2, 2);
  Prediction prediction = MakePrediction({0, 1}, 2, {0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.1});
  for (int m = 0; m < 6; ++m) SetMode(prediction, m, 1, {{5, 0}, {5, 0}});
  const absl::StatusOr<SceneMetrics> metrics = ScoreJoint(scene, prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_EQ(Entry(*metrics, "collision_rate").sum, 0.0);
  EXPECT_EQ(Entry(*metrics, "collision_rate").weight, 12.0);
}

// A road edge along +x through the origin; the road is on its left (y > 0).
scene::MapElement RoadEdgeAlongX(double x0, double x1) {
  scene::MapElement edge;
  edge.type = scene::MapElementType::kRoadEdge;
  edge.polyline = scene::Polyline({Eigen::Vector2d(x0, 0.0), Eigen::Vector2d(x1, 0.0)});
  return edge;
}

void SetHeading(Prediction& prediction, int mode, int slot, double heading) {
  for (int t = 0; t < prediction.num_steps; ++t) {
    prediction.values[prediction.Index(mode, slot, t) + 2] = heading;
  }
}

TEST(ScoreJoint, OffroadWhenABoxCornerCrossesTheRoadEdge) {
  // Boxes 4 m long, 2 m wide. Mode 0: agent 0 at (0, 5), heading 0: corners at y 4 and 6, on the
  // road; agent 1 reaches (10, 0.5) at step 2: corners at y -0.5, off. Mode 1: agent 0 at
  // (0, 1.5) heading pi/2: the long side spans y -0.5 .. 3.5, off (with heading 0 it would span
  // y 0.5 .. 2.5, on the road); agent 1 stays at (10, 5), on. 2 of 4 pairs are off road.
  scene::Scene scene = MakeScene("offroad", 2, 3);
  scene.truth.map.road_edges.push_back(RoadEdgeAlongX(-100.0, 100.0));
  Prediction prediction = MakePrediction({0, 1}, 3, {0.5, 0.5});
  SetMode(prediction, 0, 0, Line(3, 0, 5, 0, 0));
  SetMode(prediction, 0, 1, {{10, 5}, {10, 3}, {10, 0.5}});
  SetMode(prediction, 1, 0, Line(3, 0, 1.5, 0, 0));
  SetHeading(prediction, 1, 0, 1.5707963267948966);
  SetMode(prediction, 1, 1, Line(3, 10, 5, 0, 0));
  const absl::StatusOr<SceneMetrics> metrics = ScoreJoint(scene, prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_EQ(Entry(*metrics, "offroad_rate").sum, 2.0);
  EXPECT_EQ(Entry(*metrics, "offroad_rate").weight, 4.0);
}

TEST(ScoreJoint, NoUsableRoadEdgeMeansNoOffroadRate) {
  scene::Scene scene = MakeScene("one-point", 2, 3);
  scene::MapElement stub;
  stub.type = scene::MapElementType::kRoadEdge;
  stub.polyline = scene::Polyline({Eigen::Vector2d(0.0, 0.0)});
  scene.truth.map.road_edges.push_back(stub);
  Prediction prediction = MakePrediction({0, 1}, 3, {1.0});
  SetMode(prediction, 0, 1, Line(3, 10, 0, 0, 0));
  const absl::StatusOr<SceneMetrics> metrics = ScoreJoint(scene, prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_EQ(metrics->values.count("offroad_rate"), 0u);
  EXPECT_EQ(metrics->values.count("collision_rate"), 1u);
}

TEST(ScoreJoint, MissingEvaluatedAgentIsRejected) {
  const ThreeAgents f;
  const Prediction partial = MakePrediction({0, 1}, kSteps, {1.0});
  const absl::StatusOr<SceneMetrics> metrics = ScoreJoint(f.scene, partial);
  ASSERT_EQ(metrics.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(metrics.status().message(), HasSubstr("missing agent 2 (id 102)"));
}

TEST(ScoreJoint, NonFiniteValueNamesSceneAgentAndStep) {
  ThreeAgents f;
  f.prediction.values[f.prediction.Index(2, 1, 2) + 1] = std::numeric_limits<double>::quiet_NaN();
  const absl::StatusOr<SceneMetrics> metrics = ScoreJoint(f.scene, f.prediction);
  ASSERT_EQ(metrics.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(metrics.status().message(), HasSubstr("joint"));
  EXPECT_THAT(metrics.status().message(), HasSubstr("agent 0 (id 100)"));
  EXPECT_THAT(metrics.status().message(), HasSubstr("step 2"));
}

TEST(ScoreJoint, NoEvaluatedAgentIsRejected) {
  ThreeAgents f;
  f.scene.truth.evaluated_agents.clear();
  EXPECT_EQ(ScoreJoint(f.scene, f.prediction).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(ScoreJoint, NoValidLastStepLeavesOnlyTheAverageErrors) {
  ThreeAgents f;
  for (int a = 0; a < 3; ++a) f.scene.truth.agents[a].valid(kSteps - 1) = false;
  const absl::StatusOr<SceneMetrics> metrics = ScoreJoint(f.scene, f.prediction);
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  // Mode 1 (top) over the 9 valid agent-steps: agent 0 3 m x 3 -> 9 / 9 = 1.
  EXPECT_NEAR(Entry(*metrics, "minSADE1").value(), 1.0, 1e-12);
  for (const char* key :
       {"minSFDE1", "minSFDE6", "avgMinFDE6", "avgMinADE6", "actorMR6", "avgBrierMinFDE6"}) {
    EXPECT_EQ(metrics->values.count(key), 0u) << key;
  }
}

}  // namespace
}  // namespace trajbench::metrics
