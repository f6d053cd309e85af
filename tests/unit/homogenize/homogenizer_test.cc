#include "datasets/homogenize/homogenizer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "datasets/poly/bernstein_curve.h"
#include "datasets/scene/scene.h"
#include "tests/unit/homogenize/raw_scene_builder.h"

namespace trajbench::homogenize {
namespace {

using builder::AddTrack;
using builder::AddTrackToPredict;
using builder::AddVehicle;
using builder::Invalidate;
using builder::Line;
using builder::MakeScene;
using builder::PositionAt;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::SizeIs;

const Eigen::Vector2d kFocalStart(5.0, -3.0);
const Eigen::Vector2d kFocalVelocity(8.0, 1.0);

// A2: 0 "AV", 1 focal vehicle 11, 2 scored pedestrian 12, 3 bus 13 seen only from step 50 on,
// 4 bus 14 invalid at steps 20..29, 5 "static" track with a non-integer id ("x").
scene::RawScene ArgoverseScene() {
  scene::RawScene raw = MakeScene(scene::DatasetId::kArgoverse2);
  AddTrack(&raw, "AV", -1, scene::AgentType::kVehicle, "vehicle", {0, 0}, {10, 0});
  AddTrack(&raw, "11", 11, scene::AgentType::kVehicle, "vehicle", kFocalStart, kFocalVelocity);
  AddTrack(&raw, "12", 12, scene::AgentType::kPedestrian, "pedestrian", {0, 8}, {1, 0.5});
  const int late = AddTrack(&raw, "13", 13, scene::AgentType::kBus, "bus", {40, 0}, {5, 0});
  const int gap = AddTrack(&raw, "14", 14, scene::AgentType::kBus, "bus", {-40, 4}, {5, 0});
  AddTrack(&raw, "x", -1, scene::AgentType::kStatic, "static", {3, 3}, {0, 0});
  for (int k = 0; k < 50; ++k) Invalidate(&raw, late, k);
  for (int k = 20; k < 30; ++k) Invalidate(&raw, gap, k);
  raw.ego_track_index = 0;
  raw.focal_track_index = 1;
  raw.tracks[1].a2_category = scene::A2TrackCategory::kFocalTrack;
  raw.tracks[2].a2_category = scene::A2TrackCategory::kScoredTrack;
  scene::RawPolygon& area = raw.map.drivable_areas.emplace_back();
  area.id = 77;
  area.polygon = builder::Points({{-100, -50}, {200, -50}, {200, 50}, {-100, 50}});
  scene::RawLane& lane = raw.map.lanes.emplace_back();
  lane.id = 5;
  lane.type = scene::MapElementType::kVehicleLane;
  lane.centerline = Line({-50, 0}, {150, 0}, 2);
  return raw;
}

// WO: 0 the ego (sdc), 1 a target vehicle, 2 a target cyclist whose size changes at step 49,
// 3 a pedestrian invalid at step 49; tracks_to_predict = 0, 1, 2. Signals: lane 8 stops until
// native step 59 and goes from 60 on, stop point x = step.
scene::RawScene WaymoScene() {
  scene::RawScene raw = MakeScene(scene::DatasetId::kWaymo);
  AddTrack(&raw, "100", 100, scene::AgentType::kVehicle, "TYPE_VEHICLE", {0, 0}, {10, 0});
  AddTrack(&raw, "101", 101, scene::AgentType::kVehicle, "TYPE_VEHICLE", kFocalStart,
           kFocalVelocity);
  AddTrack(&raw, "102", 102, scene::AgentType::kCyclist, "TYPE_CYCLIST", {0, 10}, {4, 0});
  AddTrack(&raw, "103", 103, scene::AgentType::kPedestrian, "TYPE_PEDESTRIAN", {0, -10}, {1, 0});
  raw.tracks[2].states[48].length = 1.7;
  raw.tracks[2].states[49].length = 1.9;
  raw.tracks[2].states[50].length = 2.1;
  raw.tracks[3].states[47].width = 0.7;
  Invalidate(&raw, 3, 48);
  Invalidate(&raw, 3, 49);
  raw.ego_track_index = 0;
  for (int track : {0, 1, 2}) AddTrackToPredict(&raw, track);
  for (int k = 0; k < builder::NumSteps(raw); ++k) {
    scene::RawSignalState signal;
    signal.lane = 8;
    signal.state = k < 60 ? scene::TrafficSignalState::kStop : scene::TrafficSignalState::kGo;
    signal.stop_point = Eigen::Vector3d(k, 1.0, 2.0);
    raw.dynamic_map_states.push_back({{signal}});
  }
  scene::RawLane& lane = raw.map.lanes.emplace_back();
  lane.id = 8;
  lane.type = scene::MapElementType::kVehicleLane;
  lane.wo_type = scene::WoLaneType::kSurfaceStreet;
  lane.centerline = Line({0, 0}, {100, 0}, 21);
  scene::RawRoadEdge& edge = raw.map.road_edges.emplace_back();
  edge.id = 9;
  edge.polyline = Line({0, -5}, {100, -5}, 3);
  raw.map.road_lines.resize(2);
  return raw;
}

HomogenizeOutcome HomogenizeValid(const scene::RawScene& raw, const HomogenizeOptions& options) {
  absl::StatusOr<HomogenizeOutcome> outcome = Homogenize(raw, options);
  EXPECT_TRUE(outcome.ok()) << outcome.status();
  if (!outcome.ok()) return {};
  if (outcome->scene.has_value()) {
    const absl::Status valid = scene::ValidateScene(*outcome->scene);
    EXPECT_TRUE(valid.ok()) << valid;
  }
  return *std::move(outcome);
}

void ExpectRowsFollowNativeSteps(const scene::Scene& scene, int agent, const Eigen::Vector2d& start,
                                 const Eigen::Vector2d& velocity, int num_future_steps) {
  const scene::AgentHistory& history = scene.input.agents[agent];
  ASSERT_EQ(history.positions.rows(), 50);
  for (int row = 0; row < 50; ++row) {
    EXPECT_TRUE(history.valid(row));
    EXPECT_NEAR(history.positions(row, 0), PositionAt(start, velocity, row).x(), 1e-9) << row;
    EXPECT_NEAR(history.positions(row, 1), PositionAt(start, velocity, row).y(), 1e-9) << row;
    EXPECT_DOUBLE_EQ(history.velocities(row, 0), velocity.x());
    EXPECT_DOUBLE_EQ(history.headings(row), std::atan2(velocity.y(), velocity.x()));
  }
  const scene::AgentFuture& future = scene.truth.agents[agent];
  ASSERT_EQ(future.positions.rows(), num_future_steps);
  for (int row = 0; row < num_future_steps; ++row) {
    const Eigen::Vector2d expected = PositionAt(start, velocity, 50 + row);
    EXPECT_TRUE(future.valid(row));
    EXPECT_NEAR(future.positions(row, 0), expected.x(), 1e-9) << row;
    EXPECT_NEAR(future.positions(row, 1), expected.y(), 1e-9) << row;
  }
}

TEST(HomogenizerTest, ArgoverseMarginalScene) {
  const HomogenizeOutcome outcome = HomogenizeValid(ArgoverseScene(), {});
  ASSERT_TRUE(outcome.scene.has_value()) << outcome.drop_reason;
  const scene::Scene& scene = *outcome.scene;
  EXPECT_EQ(scene.input.scene_id, "a2-test");
  EXPECT_EQ(scene.input.source, scene::DatasetId::kArgoverse2);
  EXPECT_EQ(scene.input.current_step, 49);
  EXPECT_EQ(scene.input.num_history_steps, 50);
  EXPECT_NEAR(scene.input.dt, 0.1, 1e-9);
  EXPECT_EQ(scene.truth.num_future_steps, 60);
  // Track 3 has no valid history step: agents are tracks 0, 1, 2, 4, 5.
  ASSERT_THAT(scene.input.agents, SizeIs(5));
  EXPECT_EQ(scene.input.agents[3].native_id, "14");
  EXPECT_EQ(outcome.ego_agent, 0);
  EXPECT_EQ(scene.input.agents[0].native_id, "AV");
  EXPECT_THAT(scene.input.target_agents, ElementsAre(1));
  EXPECT_THAT(scene.truth.evaluated_agents, ElementsAre(1));
  ExpectRowsFollowNativeSteps(scene, 1, kFocalStart, kFocalVelocity, 60);
  // The gap of track 14 is kept as invalid rows 20..29.
  for (int row = 0; row < 50; ++row) {
    EXPECT_EQ(scene.input.agents[3].valid(row), row < 20 || row >= 30) << row;
  }
  // Ids: "AV" keeps -1, "x" (also -1) gets -2.
  EXPECT_EQ(scene.input.agents[0].id, -1);
  EXPECT_EQ(scene.input.agents[4].id, -2);
  EXPECT_EQ(outcome.decisions.at("agents.id_reassigned"), 1);
  EXPECT_EQ(outcome.decisions.at("agents.removed_no_valid_history"), 1);
  EXPECT_EQ(outcome.decisions.at("agent_type.vehicle->vehicle"), 2);
  EXPECT_EQ(outcome.decisions.at("agent_type.pedestrian->pedestrian"), 1);
  EXPECT_EQ(outcome.decisions.at("agent_type.bus->bus"), 1);
  EXPECT_EQ(outcome.decisions.at("agent_type.static->static"), 1);
}

TEST(HomogenizerTest, ArgoverseBoxSizesAreTheTypeDefaults) {
  const HomogenizeOutcome outcome = HomogenizeValid(ArgoverseScene(), {});
  ASSERT_TRUE(outcome.scene.has_value());
  const std::vector<scene::AgentFuture>& futures = outcome.scene->truth.agents;
  // a2_box_sizes.h: vehicle 4.8 x 2.0 x 1.0, pedestrian 0.6 x 0.6 x 1.7, bus 12.0 x 2.5 x 2.5.
  EXPECT_DOUBLE_EQ(futures[1].length, 4.8);
  EXPECT_DOUBLE_EQ(futures[1].width, 2.0);
  EXPECT_DOUBLE_EQ(futures[1].height, 1.0);
  EXPECT_DOUBLE_EQ(futures[2].length, 0.6);
  EXPECT_DOUBLE_EQ(futures[2].height, 1.7);
  EXPECT_DOUBLE_EQ(futures[3].length, 12.0);
  EXPECT_DOUBLE_EQ(futures[3].width, 2.5);
}

TEST(HomogenizerTest, ArgoverseEvaluationMap) {
  const HomogenizeOutcome outcome = HomogenizeValid(ArgoverseScene(), {});
  ASSERT_TRUE(outcome.scene.has_value());
  const scene::EvaluationMap& map = outcome.scene->truth.map;
  ASSERT_THAT(map.drivable_area_boundaries, SizeIs(1));
  EXPECT_EQ(map.drivable_area_boundaries[0].id, 77);
  EXPECT_EQ(map.drivable_area_boundaries[0].type, scene::MapElementType::kDrivableAreaBoundary);
  EXPECT_EQ(map.drivable_area_boundaries[0].polyline.points()[2], Eigen::Vector2d(200, 50));
  // One rectangle: its road edge is its outline, every point on the rectangle's boundary.
  ASSERT_THAT(map.road_edges, SizeIs(1));
  EXPECT_EQ(map.road_edges[0].type, scene::MapElementType::kRoadEdge);
  EXPECT_GE(map.road_edges[0].polyline.size(), 4);
  for (const Eigen::Vector2d& p : map.road_edges[0].polyline.points()) {
    const bool on_x_side = std::abs(p.x() + 100) < 1e-9 || std::abs(p.x() - 200) < 1e-9;
    const bool on_y_side = std::abs(p.y() + 50) < 1e-9 || std::abs(p.y() - 50) < 1e-9;
    EXPECT_TRUE(on_x_side || on_y_side) << p.transpose();
  }
  EXPECT_NEAR(map.road_edges[0].polyline.Length(), 800.0, 1e-6);
  EXPECT_TRUE(map.signal_lanes.empty());
  EXPECT_TRUE(map.traffic_lights.empty());
  EXPECT_EQ(outcome.decisions.at("map.drivable_area.to_evaluation_map"), 1);
  EXPECT_EQ(outcome.decisions.at("map.road_edge.from_drivable_areas"), 1);
}

TEST(HomogenizerTest, ArgoverseJointTargetsAreScoredAndFocal) {
  HomogenizeOptions options;
  options.task = Task::kJoint;
  const HomogenizeOutcome outcome = HomogenizeValid(ArgoverseScene(), options);
  ASSERT_TRUE(outcome.scene.has_value());
  EXPECT_THAT(outcome.scene->input.target_agents, ElementsAre(1, 2));
  EXPECT_THAT(outcome.scene->truth.evaluated_agents, ElementsAre(1, 2));
  EXPECT_THAT(outcome.scene->input.agents, SizeIs(5));
}

TEST(HomogenizerTest, WaymoIsResplitAtStepFortyNine) {
  const HomogenizeOutcome outcome = HomogenizeValid(WaymoScene(), {});
  ASSERT_TRUE(outcome.scene.has_value()) << outcome.drop_reason;
  const scene::Scene& scene = *outcome.scene;
  EXPECT_EQ(scene.input.current_step, 49);
  EXPECT_EQ(scene.input.num_history_steps, 50);
  EXPECT_EQ(scene.truth.num_future_steps, 41);
  ASSERT_THAT(scene.input.agents, SizeIs(4));
  EXPECT_EQ(outcome.ego_agent, 0);
  // The ego (first of tracks_to_predict) is skipped: the target is track 1.
  EXPECT_THAT(scene.input.target_agents, ElementsAre(1));
  ExpectRowsFollowNativeSteps(scene, 1, kFocalStart, kFocalVelocity, 41);
  EXPECT_EQ(outcome.decisions.at("target.skipped_ego"), 1);
  EXPECT_EQ(outcome.decisions.at("agent_type.TYPE_CYCLIST->cyclist"), 1);
}

TEST(HomogenizerTest, WaymoBoxSizesAreTheCurrentOrLastValidOnes) {
  const HomogenizeOutcome outcome = HomogenizeValid(WaymoScene(), {});
  ASSERT_TRUE(outcome.scene.has_value());
  const std::vector<scene::AgentFuture>& futures = outcome.scene->truth.agents;
  EXPECT_DOUBLE_EQ(futures[1].length, builder::kBoxLength);
  EXPECT_DOUBLE_EQ(futures[1].width, builder::kBoxWidth);
  EXPECT_DOUBLE_EQ(futures[1].height, builder::kBoxHeight);
  EXPECT_DOUBLE_EQ(futures[2].length, 1.9);  // the size at native step 49
  EXPECT_DOUBLE_EQ(futures[3].width, 0.7);   // invalid at 48, 49: the size at 47
  EXPECT_DOUBLE_EQ(futures[3].length, builder::kBoxLength);
}

TEST(HomogenizerTest, WaymoEvaluationMapAndTrafficLights) {
  const HomogenizeOutcome outcome = HomogenizeValid(WaymoScene(), {});
  ASSERT_TRUE(outcome.scene.has_value());
  const scene::EvaluationMap& map = outcome.scene->truth.map;
  ASSERT_THAT(map.road_edges, SizeIs(1));
  EXPECT_EQ(map.road_edges[0].id, 9);
  EXPECT_EQ(map.road_edges[0].polyline.points()[2], Eigen::Vector2d(100, -5));
  ASSERT_THAT(map.signal_lanes, SizeIs(1));
  EXPECT_EQ(map.signal_lanes[0].id, 8);
  EXPECT_TRUE(map.drivable_area_boundaries.empty());
  ASSERT_THAT(map.traffic_lights, SizeIs(91));
  for (int step = 0; step < 91; ++step) {
    ASSERT_THAT(map.traffic_lights[step], SizeIs(1));
    const scene::TrafficLightState& light = map.traffic_lights[step][0];
    EXPECT_EQ(light.lane_id, 8);
    EXPECT_EQ(light.state,
              step < 60 ? scene::TrafficSignalState::kStop : scene::TrafficSignalState::kGo);
    ASSERT_TRUE(light.stop_point.has_value());
    EXPECT_EQ(*light.stop_point, Eigen::Vector2d(step, 1.0));
  }
  // The protocol map keeps the lane, not the road edge or the road lines.
  ASSERT_THAT(outcome.scene->input.map, SizeIs(1));
  EXPECT_EQ(outcome.scene->input.map[0].id, 8);
  EXPECT_EQ(outcome.decisions.at("map.road_line.removed"), 2);
  EXPECT_EQ(outcome.decisions.at("map.road_edge.to_evaluation_map"), 1);
}

TEST(HomogenizerTest, HorizonParameterShortensTheFutureAndTheLights) {
  HomogenizeOptions options;
  options.horizon_steps = 20;
  const HomogenizeOutcome outcome = HomogenizeValid(WaymoScene(), options);
  ASSERT_TRUE(outcome.scene.has_value());
  EXPECT_EQ(outcome.scene->truth.num_future_steps, 20);
  ExpectRowsFollowNativeSteps(*outcome.scene, 1, kFocalStart, kFocalVelocity, 20);
  EXPECT_THAT(outcome.scene->truth.map.traffic_lights, SizeIs(70));
  // A2 with the cross-dataset horizon of 41 steps.
  options.horizon_steps = 41;
  const HomogenizeOutcome a2 = HomogenizeValid(ArgoverseScene(), options);
  ASSERT_TRUE(a2.scene.has_value());
  ExpectRowsFollowNativeSteps(*a2.scene, 1, kFocalStart, kFocalVelocity, 41);
}

TEST(HomogenizerTest, HorizonBeyondTheSceneDrops) {
  HomogenizeOptions options;
  options.horizon_steps = 42;
  const HomogenizeOutcome outcome = HomogenizeValid(WaymoScene(), options);
  EXPECT_FALSE(outcome.scene.has_value());
  EXPECT_EQ(outcome.drop_reason, "too_few_steps");
  EXPECT_EQ(outcome.ego_agent, -1);
}

TEST(HomogenizerTest, WaymoWithoutFullyObservedTargetIsDropped) {
  scene::RawScene raw = WaymoScene();
  Invalidate(&raw, 1, 90);
  Invalidate(&raw, 2, 50);
  const HomogenizeOutcome outcome = HomogenizeValid(raw, {});
  EXPECT_FALSE(outcome.scene.has_value());
  EXPECT_EQ(outcome.drop_reason, "no_valid_marginal_target");
  EXPECT_EQ(outcome.decisions.at("target.skipped_not_fully_observed"), 2);
}

TEST(HomogenizerTest, WaymoJointKeepsEgoTargets) {
  HomogenizeOptions options;
  options.task = Task::kSimAgents;
  const HomogenizeOutcome outcome = HomogenizeValid(WaymoScene(), options);
  ASSERT_TRUE(outcome.scene.has_value());
  EXPECT_THAT(outcome.scene->input.target_agents, ElementsAre(0, 1, 2));
  EXPECT_THAT(outcome.scene->truth.evaluated_agents, ElementsAre(0, 1, 2));
}

TEST(HomogenizerTest, HistoryCurvesFollowTheObservations) {
  for (const scene::RawScene& raw : {ArgoverseScene(), WaymoScene()}) {
    const HomogenizeOutcome outcome = HomogenizeValid(raw, {});
    ASSERT_TRUE(outcome.scene.has_value());
    for (const scene::AgentHistory& agent : outcome.scene->input.agents) {
      const scene::BernsteinPiece& piece = agent.history_curve;
      ASSERT_EQ(piece.control_points.rows(), scene::kHistoryCurveDegree + 1) << agent.native_id;
      EXPECT_NEAR(piece.s1, 0.0, 1e-9);
      EXPECT_NEAR(piece.s0, -5.0, 1e-9);
      const poly::BernsteinCurve curve(piece.control_points, piece.s0, piece.s1);
      for (int row = 0; row < 50; ++row) {
        if (!agent.valid(row)) continue;
        const double t = 0.1 * (row - 49);
        const Eigen::Vector2d observed = agent.positions.row(row).transpose();
        // Constant-velocity tracks: the curve stays within 0.25 m of every observation, and
        // ends within 0.05 m of the current one.
        EXPECT_LT((curve.Position(t) - observed).norm(), row == 49 ? 0.05 : 0.25)
            << raw.scenario_id << " agent " << agent.native_id << " row " << row;
      }
    }
  }
}

TEST(HomogenizerTest, FitsCanBeSwitchedOff) {
  HomogenizeOptions options;
  options.fit_history_curves = false;
  options.fit_map_pieces = false;
  const HomogenizeOutcome outcome = HomogenizeValid(WaymoScene(), options);
  ASSERT_TRUE(outcome.scene.has_value());
  for (const scene::AgentHistory& agent : outcome.scene->input.agents) {
    EXPECT_EQ(agent.history_curve.control_points.rows(), 0);
  }
  for (const scene::MapElement& element : outcome.scene->input.map) {
    EXPECT_TRUE(element.pieces.empty());
  }
}

TEST(HomogenizerTest, InvalidInputIsAnError) {
  scene::RawScene raw = WaymoScene();
  raw.tracks[2].states.pop_back();
  absl::StatusOr<HomogenizeOutcome> outcome = Homogenize(raw, {});
  ASSERT_FALSE(outcome.ok());
  EXPECT_THAT(outcome.status().message(), HasSubstr("wo-test"));
  HomogenizeOptions options;
  options.num_history_steps = 0;
  outcome = Homogenize(WaymoScene(), options);
  ASSERT_FALSE(outcome.ok());
  EXPECT_THAT(outcome.status().message(), HasSubstr("num_history_steps 0"));
}

TEST(HomogenizerTest, WaymoSizedSceneIsValid) {
  // 80 vehicles, 300 lanes of 40 points: the scale of a WO scene.
  scene::RawScene raw = MakeScene(scene::DatasetId::kWaymo);
  for (int id = 0; id < 80; ++id) {
    AddVehicle(&raw, id, {3.0 * id, 2.0 * (id % 7)}, {0.2 * id, 1.0 - 0.05 * id});
  }
  raw.ego_track_index = 0;
  for (int track = 0; track < 8; ++track) AddTrackToPredict(&raw, track);
  for (int l = 0; l < 300; ++l) {
    scene::RawLane& lane = raw.map.lanes.emplace_back();
    lane.id = l;
    lane.type = scene::MapElementType::kVehicleLane;
    lane.wo_type = scene::WoLaneType::kSurfaceStreet;
    std::vector<Eigen::Vector2d> xy;
    for (int i = 0; i < 40; ++i) xy.emplace_back(i, 0.01 * l * i * i / 40.0 + l);
    lane.centerline = builder::Points(xy);
  }
  const HomogenizeOutcome outcome = HomogenizeValid(raw, {});
  ASSERT_TRUE(outcome.scene.has_value());
  EXPECT_THAT(outcome.scene->input.agents, SizeIs(80));
  EXPECT_THAT(outcome.scene->input.map, SizeIs(300));
  EXPECT_THAT(outcome.scene->truth.map.signal_lanes, SizeIs(300));
  EXPECT_THAT(outcome.scene->input.target_agents, ElementsAre(1));
}

}  // namespace
}  // namespace trajbench::homogenize
