#include "server/metrics/realism/sim_agents_inputs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace trajbench::metrics {
namespace {

using scene::RawScene;

scene::RawTrack Track(int64_t id, scene::AgentType type, const std::vector<bool>& valid,
                      double x0) {
  scene::RawTrack track;
  track.numeric_id = id;
  track.native_id = std::to_string(id);
  track.native_type = "TYPE_VEHICLE";
  track.type = type;
  for (size_t t = 0; t < valid.size(); ++t) {
    scene::RawState state;
    state.valid = valid[t];
    state.x = x0 + static_cast<double>(t);
    state.y = 2.0;
    state.z = 0.5;
    state.heading = 0.25;
    state.length = 4.0 + static_cast<double>(t);  // the current step's size must be kept
    state.width = 2.0;
    state.height = 1.5;
    track.states.push_back(state);
  }
  return track;
}

// WO scene of 5 steps (current step 1): track 10 (ego) and track 30 (to predict) are valid at step
// 1, track 20 is not. One road edge, one surface-street and one freeway lane, 6 signal states.
RawScene WoScene() {
  RawScene raw;
  raw.dataset = scene::DatasetId::kWaymo;
  raw.scenario_id = "wo-small";
  raw.timestamps_seconds = {0.0, 0.1, 0.2, 0.3, 0.4};
  raw.current_step = 1;
  raw.tracks.push_back(Track(10, scene::AgentType::kVehicle, {true, true, true, true, true}, 0.0));
  raw.tracks.push_back(
      Track(20, scene::AgentType::kPedestrian, {true, false, true, true, true}, 10.0));
  raw.tracks.push_back(
      Track(30, scene::AgentType::kCyclist, {false, true, true, false, true}, 20.0));
  raw.ego_track_index = 0;
  raw.tracks_to_predict.push_back({2, scene::WoDifficulty::kLevel1});
  scene::RawRoadEdge edge;
  edge.polyline = {Eigen::Vector3d(-50, -5, 0), Eigen::Vector3d(50, -5, 0)};
  raw.map.road_edges.push_back(edge);
  scene::RawLane street;
  street.id = 7;
  street.wo_type = scene::WoLaneType::kSurfaceStreet;
  street.centerline = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 0, 0)};
  scene::RawLane freeway = street;
  freeway.id = 8;
  freeway.wo_type = scene::WoLaneType::kFreeway;
  raw.map.lanes = {street, freeway};
  raw.dynamic_map_states.resize(5);
  scene::RawSignalState signal;
  signal.lane = 7;
  signal.state = scene::TrafficSignalState::kStop;
  signal.stop_point = Eigen::Vector3d(5, 0, 0);
  raw.dynamic_map_states[3].lane_states.push_back(signal);
  return raw;
}

TEST(SimAgentsLogFromRawSceneTest, WoObjectsEvaluationBoxesAndMap) {
  const absl::StatusOr<SimAgentsLog> log = SimAgentsLogFromRawScene(WoScene(), 1, 2);
  ASSERT_TRUE(log.ok()) << log.status();
  EXPECT_EQ(log->scenario_id, "wo-small");
  EXPECT_EQ(log->num_steps(), 4);
  // 10 Hz timestamps: the reference's fixed step of 0.1 s.
  EXPECT_EQ(log->dt, 0.1f);
  ASSERT_EQ(log->num_objects(), 2);  // track 20 is invalid at the current step
  EXPECT_EQ(log->objects[0].id, 10);
  EXPECT_EQ(log->objects[1].id, 30);
  EXPECT_TRUE(log->objects[0].evaluated);  // the ego
  EXPECT_TRUE(log->objects[1].evaluated);  // to predict
  EXPECT_EQ(log->objects[1].type, scene::AgentType::kCyclist);
  // 4 steps each; x = 20 + t, validity F T T F; the box of step 1 (length 4 + 1).
  EXPECT_EQ(log->objects[1].x, (std::vector<float>{20, 21, 22, 23}));
  EXPECT_EQ(log->objects[1].valid, (std::vector<uint8_t>{0, 1, 1, 0}));
  EXPECT_EQ(log->objects[1].z, (std::vector<float>{0.5f, 0.5f, 0.5f, 0.5f}));
  EXPECT_EQ(log->objects[1].length, 5.0f);
  EXPECT_EQ(log->objects[1].width, 2.0f);
  EXPECT_EQ(log->objects[1].height, 1.5f);
  ASSERT_EQ(log->road_edges.size(), 1u);
  EXPECT_EQ(log->road_edges[0][1], Eigen::Vector3f(50, -5, 0));
  ASSERT_EQ(log->signal_lanes.size(), 1u);  // the surface street only
  EXPECT_EQ(log->signal_lanes[0].id, 7);
  ASSERT_EQ(log->signal_states.size(), 4u);  // 5 stored states sliced to the 4 steps
  ASSERT_EQ(log->signal_states[3].size(), 1u);
  EXPECT_EQ(log->signal_states[3][0].state, scene::TrafficSignalState::kStop);
  EXPECT_EQ(log->signal_states[3][0].stop_point, Eigen::Vector3f(5, 0, 0));
}

TEST(SimAgentsLogFromRawSceneTest, OnlyEgoAndTracksToPredictAreEvaluated) {
  RawScene raw = WoScene();
  raw.tracks_to_predict.clear();
  const absl::StatusOr<SimAgentsLog> log = SimAgentsLogFromRawScene(raw, 1, 2);
  ASSERT_TRUE(log.ok()) << log.status();
  EXPECT_TRUE(log->objects[0].evaluated);
  EXPECT_FALSE(log->objects[1].evaluated);
}

TEST(SimAgentsLogFromRawSceneTest, ShortSceneAndMissingRoadEdgeAreInvalid) {
  const absl::StatusOr<SimAgentsLog> short_log = SimAgentsLogFromRawScene(WoScene(), 1, 4);
  EXPECT_EQ(short_log.status().code(), absl::StatusCode::kInvalidArgument);
  // Needs 1 + 1 + 4 = 6 steps; the scene has 5.
  EXPECT_NE(short_log.status().message().find("6"), std::string_view::npos) << short_log.status();
  EXPECT_NE(short_log.status().message().find("5"), std::string_view::npos) << short_log.status();
  RawScene raw = WoScene();
  raw.map.road_edges.clear();
  EXPECT_EQ(SimAgentsLogFromRawScene(raw, 1, 2).status().code(),
            absl::StatusCode::kInvalidArgument);
}

// A2: default boxes (vehicle 4.8 x 2.0 x 1.0) and road edges from the drivable area (one closed
// square loop of 5 points).
TEST(SimAgentsLogFromRawSceneTest, A2BoxesAndRoadEdgesFromDrivableArea) {
  RawScene raw = WoScene();
  raw.dataset = scene::DatasetId::kArgoverse2;
  raw.tracks[0].native_type = "vehicle";
  raw.map.road_edges.clear();
  raw.map.lanes.clear();
  raw.dynamic_map_states.clear();
  scene::RawPolygon area;
  area.polygon = {Eigen::Vector3d(-50, -50, 0), Eigen::Vector3d(50, -50, 0),
                  Eigen::Vector3d(50, 50, 0), Eigen::Vector3d(-50, 50, 0)};
  raw.map.drivable_areas.push_back(area);
  const absl::StatusOr<SimAgentsLog> log = SimAgentsLogFromRawScene(raw, 1, 2);
  ASSERT_TRUE(log.ok()) << log.status();
  EXPECT_EQ(log->objects[0].length, 4.8f);
  EXPECT_EQ(log->objects[0].width, 2.0f);
  EXPECT_EQ(log->objects[0].height, 1.0f);
  ASSERT_EQ(log->road_edges.size(), 1u);
  EXPECT_EQ(log->road_edges[0].size(), 5u);
  EXPECT_TRUE(log->signal_states.empty());
}

// Homogenized scene: 2 history rows, 2 future rows; agent 1 is invalid at the current row.
scene::Scene SmallScene() {
  scene::Scene scene;
  scene.input.scene_id = "homogenized";
  scene.input.dt = 0.1;
  scene.input.current_step = 1;
  scene.input.num_history_steps = 2;
  scene.truth.num_future_steps = 2;
  for (int a = 0; a < 3; ++a) {
    scene::AgentHistory past;
    past.id = 100 + a;
    past.native_id = std::to_string(100 + a);
    past.type = scene::AgentType::kVehicle;
    past.positions = scene::StepPoints(2, 2);
    past.positions << 0.0 + a, 1.0, 1.0 + a, 1.0;
    past.velocities = scene::StepPoints::Zero(2, 2);
    past.headings = Eigen::VectorXd::Constant(2, 0.5);
    past.valid = scene::StepMask::Constant(2, a != 1);
    scene.input.agents.push_back(past);
    scene::AgentFuture future;
    future.positions = scene::StepPoints(2, 2);
    future.positions << 2.0 + a, 1.0, 3.0 + a, 1.0;
    future.velocities = scene::StepPoints::Zero(2, 2);
    future.headings = Eigen::VectorXd::Constant(2, 0.5);
    future.valid = scene::StepMask::Constant(2, true);
    future.length = 4.0;
    future.width = 2.0;
    future.height = 1.5;
    scene.truth.agents.push_back(future);
  }
  scene.input.target_agents = {0};
  scene.truth.evaluated_agents = {2};
  scene::MapElement edge;
  edge.type = scene::MapElementType::kRoadEdge;
  edge.polyline = scene::Polyline({Eigen::Vector2d(-10, -5), Eigen::Vector2d(10, -5)});
  scene.truth.map.road_edges.push_back(edge);
  return scene;
}

TEST(SimAgentsLogFromSceneTest, HistoryThenFutureWithZeroZ) {
  const absl::StatusOr<SimAgentsLog> log = SimAgentsLogFromScene(SmallScene());
  ASSERT_TRUE(log.ok()) << log.status();
  EXPECT_EQ(log->current_step, 1);
  EXPECT_EQ(log->num_future_steps, 2);
  ASSERT_EQ(log->num_objects(), 2);
  EXPECT_EQ(log->objects[0].id, 100);
  EXPECT_EQ(log->objects[1].id, 102);
  EXPECT_FALSE(log->objects[0].evaluated);
  EXPECT_TRUE(log->objects[1].evaluated);
  EXPECT_EQ(log->objects[1].x, (std::vector<float>{2, 3, 4, 5}));
  EXPECT_EQ(log->objects[1].z, (std::vector<float>{0, 0, 0, 0}));
  EXPECT_EQ(log->objects[1].length, 4.0f);
  ASSERT_EQ(log->road_edges.size(), 1u);
  EXPECT_EQ(log->road_edges[0][0], Eigen::Vector3f(-10, -5, 0));
}

// Rollouts of a Prediction: agents in output order [2, 0], 2 modes, matched by id.
TEST(RolloutsFromPredictionTest, MatchesAgentsById) {
  const scene::Scene scene = SmallScene();
  const absl::StatusOr<SimAgentsLog> log = SimAgentsLogFromScene(scene);
  ASSERT_TRUE(log.ok()) << log.status();
  Prediction prediction;
  prediction.agents = {2, 0};
  prediction.num_modes = 2;
  prediction.num_steps = 2;
  prediction.probabilities = {0.5, 0.5};
  prediction.values.resize(2 * 2 * 2 * kPredictionChannels);
  for (int m = 0; m < 2; ++m) {
    for (int a = 0; a < 2; ++a) {
      for (int t = 0; t < 2; ++t) {
        const size_t i = prediction.Index(m, a, t);
        prediction.values[i] = 100.0 * m + 10.0 * a + t;  // x encodes (mode, slot, step)
        prediction.values[i + 1] = -1.0;
        prediction.values[i + 2] = 0.25;
      }
    }
  }
  const absl::StatusOr<SimAgentsRollouts> rollouts =
      RolloutsFromPrediction(scene.input, prediction, *log);
  ASSERT_TRUE(rollouts.ok()) << rollouts.status();
  EXPECT_EQ(rollouts->num_rollouts, 2);
  // Log object 0 is agent 0 = slot 1; log object 1 is agent 2 = slot 0.
  EXPECT_EQ(rollouts->x[rollouts->Index(1, 0, 1)], 111.0f);
  EXPECT_EQ(rollouts->x[rollouts->Index(0, 1, 0)], 0.0f);
  EXPECT_EQ(rollouts->z[rollouts->Index(1, 1, 1)], 0.0f);
  EXPECT_EQ(rollouts->heading[rollouts->Index(1, 1, 1)], 0.25f);
  prediction.agents = {2, 1};  // agent 0 (id 100) is simulated but not predicted
  const absl::StatusOr<SimAgentsRollouts> missing =
      RolloutsFromPrediction(scene.input, prediction, *log);
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(missing.status().message().find("100"), std::string_view::npos) << missing.status();
}

waymo::SimAgentsScenarioRollouts Submission(const SimAgentsLog& log, int num_rollouts) {
  waymo::SimAgentsScenarioRollouts submission;
  submission.scenario_id = log.scenario_id;
  for (int r = 0; r < num_rollouts; ++r) {
    waymo::SimAgentsJointScene joint;
    // Reverse order: matching is by id.
    for (int o = log.num_objects() - 1; o >= 0; --o) {
      waymo::SimAgentsTrajectory trajectory;
      trajectory.object_id = static_cast<int32_t>(log.objects[static_cast<size_t>(o)].id);
      for (int t = 0; t < log.num_future_steps; ++t) {
        trajectory.x.push_back(static_cast<float>(1000 * r + 10 * o + t));
        trajectory.y.push_back(1.0f);
        trajectory.z.push_back(2.0f);
        trajectory.heading.push_back(0.5f);
      }
      joint.trajectories.push_back(trajectory);
    }
    submission.joint_scenes.push_back(joint);
  }
  return submission;
}

TEST(RolloutsFromSubmissionTest, MatchesObjectsById) {
  const absl::StatusOr<SimAgentsLog> log = SimAgentsLogFromRawScene(WoScene(), 1, 2);
  ASSERT_TRUE(log.ok()) << log.status();
  const absl::StatusOr<SimAgentsRollouts> rollouts =
      RolloutsFromSubmission(Submission(*log, 3), *log);
  ASSERT_TRUE(rollouts.ok()) << rollouts.status();
  EXPECT_EQ(rollouts->num_rollouts, 3);
  EXPECT_EQ(rollouts->num_objects, 2);
  EXPECT_EQ(rollouts->x[rollouts->Index(2, 1, 1)], 2011.0f);
  EXPECT_EQ(rollouts->z[rollouts->Index(2, 1, 1)], 2.0f);
}

TEST(RolloutsFromSubmissionTest, ErrorsNameScenarioRolloutObjectAndStep) {
  const absl::StatusOr<SimAgentsLog> log = SimAgentsLogFromRawScene(WoScene(), 1, 2);
  ASSERT_TRUE(log.ok()) << log.status();
  const auto expect_error = [&](const waymo::SimAgentsScenarioRollouts& submission,
                                const std::vector<std::string>& parts) {
    const absl::StatusOr<SimAgentsRollouts> rollouts = RolloutsFromSubmission(submission, *log);
    ASSERT_EQ(rollouts.status().code(), absl::StatusCode::kInvalidArgument);
    for (const std::string& part : parts) {
      EXPECT_NE(rollouts.status().message().find(part), std::string_view::npos)
          << part << " not in " << rollouts.status();
    }
  };
  waymo::SimAgentsScenarioRollouts missing = Submission(*log, 2);
  missing.joint_scenes[1].trajectories.pop_back();  // drops object 10
  expect_error(missing, {"wo-small", "rollout 1", "10", "missing"});
  waymo::SimAgentsScenarioRollouts extra = Submission(*log, 2);
  extra.joint_scenes[0].trajectories[0].object_id = 20;  // not simulated
  expect_error(extra, {"rollout 0", "20"});
  waymo::SimAgentsScenarioRollouts short_trajectory = Submission(*log, 2);
  short_trajectory.joint_scenes[1].trajectories[0].heading.pop_back();
  expect_error(short_trajectory, {"rollout 1", "30"});
  waymo::SimAgentsScenarioRollouts not_finite = Submission(*log, 2);
  not_finite.joint_scenes[0].trajectories[1].y[1] = std::numeric_limits<float>::quiet_NaN();
  expect_error(not_finite, {"rollout 0", "object 10", "step 1"});
  waymo::SimAgentsScenarioRollouts other = Submission(*log, 1);
  other.scenario_id = "elsewhere";
  expect_error(other, {"elsewhere", "wo-small"});
}

}  // namespace
}  // namespace trajbench::metrics
