// The wire codec: exact round trips and the named count / finiteness errors.
#include "server/wire/scene_codec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace trajbench::wire {
namespace {

using ::testing::HasSubstr;

// Two agents of 3 history steps; the first has a history curve, the second none. One lane with a
// fitted piece and one crosswalk without pieces.
scene::SceneInput ExampleInput() {
  scene::SceneInput input;
  input.scene_id = "scene-7";
  input.source = scene::DatasetId::kWaymo;
  input.dt = 0.1;
  input.current_step = 10;
  input.num_history_steps = 3;
  for (int a = 0; a < 2; ++a) {
    scene::AgentHistory agent;
    agent.id = 40 + a;
    agent.native_id = "native-" + std::to_string(a);
    agent.type = a == 0 ? scene::AgentType::kVehicle : scene::AgentType::kPedestrian;
    agent.positions = scene::StepPoints(3, 2);
    agent.velocities = scene::StepPoints(3, 2);
    agent.headings = Eigen::VectorXd(3);
    agent.valid = scene::StepMask(3);
    for (int i = 0; i < 3; ++i) {
      agent.positions.row(i) << 1.25 * i + a, -0.5 * i + 0.1 * a;
      agent.velocities.row(i) << 12.5 + i, 0.375 * a;
      agent.headings(i) = 0.01 * i - 0.2 * a;
      agent.valid(i) = !(a == 1 && i == 0);
    }
    if (a == 0) {
      agent.history_curve.control_points = scene::ControlPoints(6, 2);
      for (int r = 0; r < 6; ++r) agent.history_curve.control_points.row(r) << 0.5 * r, 0.25 * r;
      agent.history_curve.s0 = -0.2;
      agent.history_curve.s1 = 0.0;
    } else {
      agent.history_curve.control_points.resize(0, 2);
    }
    input.agents.push_back(agent);
  }
  input.target_agents = {1, 0};
  scene::MapElement lane;
  lane.id = 900;
  lane.type = scene::MapElementType::kVehicleLane;
  lane.polyline = scene::Polyline({{0.0, 0.0}, {10.0, 0.0}, {20.0, 1.0}});
  scene::BernsteinPiece piece;
  piece.control_points = scene::ControlPoints(4, 2);
  piece.control_points << 0.0, 0.0, 3.0, 0.0, 7.0, 0.1, 10.0, 0.2;
  piece.s0 = 0.0;
  piece.s1 = 10.0;
  lane.pieces.push_back(piece);
  input.map.push_back(lane);
  scene::MapElement crosswalk;
  crosswalk.id = 901;
  crosswalk.type = scene::MapElementType::kCrosswalk;
  crosswalk.polyline = scene::Polyline({{5.0, -2.0}, {5.0, 2.0}});
  input.map.push_back(crosswalk);
  return input;
}

TEST(SceneCodecTest, SceneInputRoundTripIsExact) {
  const scene::SceneInput input = ExampleInput();
  trajbench::v1::SceneInput message;
  EncodeSceneInput(input, message);
  // 3 steps x 2 values interleaved: agent 0 positions (0, 0), (1.25, -0.5), (2.5, -1.0).
  ASSERT_EQ(message.agents(0).positions_size(), 6);
  EXPECT_EQ(message.agents(0).positions(2), 1.25);
  EXPECT_EQ(message.agents(0).positions(3), -0.5);
  EXPECT_EQ(message.source(), "wo");
  EXPECT_EQ(message.agents(1).type(), "pedestrian");
  EXPECT_EQ(message.map(0).type(), "vehicle_lane");

  const absl::StatusOr<scene::SceneInput> decoded = DecodeSceneInput(message);
  ASSERT_TRUE(decoded.ok()) << decoded.status();
  EXPECT_EQ(decoded->scene_id, input.scene_id);
  EXPECT_EQ(decoded->source, input.source);
  EXPECT_EQ(decoded->dt, input.dt);
  EXPECT_EQ(decoded->current_step, input.current_step);
  EXPECT_EQ(decoded->num_history_steps, input.num_history_steps);
  ASSERT_EQ(decoded->agents.size(), input.agents.size());
  for (size_t a = 0; a < input.agents.size(); ++a) {
    const scene::AgentHistory& want = input.agents[a];
    const scene::AgentHistory& got = decoded->agents[a];
    EXPECT_EQ(got.id, want.id);
    EXPECT_EQ(got.native_id, want.native_id);
    EXPECT_EQ(got.type, want.type);
    EXPECT_EQ(got.positions, want.positions);
    EXPECT_EQ(got.velocities, want.velocities);
    EXPECT_EQ(got.headings, want.headings);
    EXPECT_TRUE((got.valid == want.valid).all());
    EXPECT_EQ(got.history_curve.control_points, want.history_curve.control_points);
    EXPECT_EQ(got.history_curve.s0, want.history_curve.s0);
    EXPECT_EQ(got.history_curve.s1, want.history_curve.s1);
  }
  EXPECT_EQ(decoded->target_agents, input.target_agents);
  ASSERT_EQ(decoded->map.size(), 2u);
  EXPECT_EQ(decoded->map[0].id, 900);
  EXPECT_EQ(decoded->map[0].polyline.points(), input.map[0].polyline.points());
  ASSERT_EQ(decoded->map[0].pieces.size(), 1u);
  EXPECT_EQ(decoded->map[0].pieces[0].control_points, input.map[0].pieces[0].control_points);
  EXPECT_EQ(decoded->map[0].pieces[0].s1, 10.0);
  EXPECT_EQ(decoded->map[1].type, scene::MapElementType::kCrosswalk);
  EXPECT_TRUE(decoded->map[1].pieces.empty());
}

TEST(SceneCodecTest, ShortPositionsAreNamedWithTheExpectedCount) {
  trajbench::v1::SceneInput message;
  EncodeSceneInput(ExampleInput(), message);
  message.mutable_agents(1)->mutable_positions()->RemoveLast();
  const absl::StatusOr<scene::SceneInput> decoded = DecodeSceneInput(message);
  ASSERT_EQ(decoded.status().code(), absl::StatusCode::kInvalidArgument);
  // 3 steps x 2 values = 6 expected; one removed leaves 5.
  EXPECT_THAT(decoded.status().message(),
              HasSubstr("agents[1].positions: 5 values, 6 expected (3 steps x 2)"));
}

TEST(SceneCodecTest, WrongValidCountAndUnknownTypeAreNamed) {
  trajbench::v1::SceneInput message;
  EncodeSceneInput(ExampleInput(), message);
  message.mutable_agents(0)->add_valid(true);
  EXPECT_THAT(DecodeSceneInput(message).status().message(),
              HasSubstr("agents[0].valid: 4 values, 3 expected"));
  EncodeSceneInput(ExampleInput(), message);
  message.mutable_agents(0)->set_type("spaceship");
  EXPECT_THAT(DecodeSceneInput(message).status().message(), HasSubstr("agents[0].type"));
  EncodeSceneInput(ExampleInput(), message);
  message.mutable_map(0)->mutable_pieces(0)->add_control_points(1.0);
  // Degree 3: 4 control points x 2 = 8 values; one added gives 9.
  EXPECT_THAT(DecodeSceneInput(message).status().message(),
              HasSubstr("map[0].pieces[0].control_points: 9 values, 8 expected"));
  EncodeSceneInput(ExampleInput(), message);
  message.mutable_map(1)->add_points(3.0);
  EXPECT_THAT(DecodeSceneInput(message).status().message(), HasSubstr("map[1].points: 5 values"));
}

TEST(SceneCodecTest, TargetOutOfRangeFailsSceneValidation) {
  trajbench::v1::SceneInput message;
  EncodeSceneInput(ExampleInput(), message);
  message.add_target_agents(5);  // only 2 agents
  EXPECT_EQ(DecodeSceneInput(message).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(SceneCodecTest, RequestRoundTripAndChecks) {
  predictor::PredictRequest request;
  request.task = homogenize::Task::kSimAgents;
  request.horizon_steps = 80;
  request.dt = 0.1;
  request.num_modes = 32;
  request.output_agents = {3, 1, 2};
  request.seed = 0xFFFFFFFFFFFFULL;
  trajbench::v1::PredictRequest message;
  EncodePredictRequest(request, message);
  EXPECT_EQ(message.task(), trajbench::v1::TASK_SIM_AGENTS);
  const absl::StatusOr<predictor::PredictRequest> decoded = DecodePredictRequest(message);
  ASSERT_TRUE(decoded.ok()) << decoded.status();
  EXPECT_EQ(decoded->task, request.task);
  EXPECT_EQ(decoded->horizon_steps, 80);
  EXPECT_EQ(decoded->dt, 0.1);
  EXPECT_EQ(decoded->num_modes, 32);
  EXPECT_EQ(decoded->output_agents, request.output_agents);
  EXPECT_EQ(decoded->seed, request.seed);

  message.set_task(trajbench::v1::TASK_UNSPECIFIED);
  EXPECT_THAT(DecodePredictRequest(message).status().message(), HasSubstr("task"));
  EncodePredictRequest(request, message);
  message.set_horizon_steps(0);
  EXPECT_THAT(DecodePredictRequest(message).status().message(), HasSubstr("horizon_steps"));
  EncodePredictRequest(request, message);
  message.set_dt(std::numeric_limits<double>::quiet_NaN());
  EXPECT_THAT(DecodePredictRequest(message).status().message(), HasSubstr("request.dt"));
  EncodePredictRequest(request, message);
  message.set_output_agents(1, -1);
  EXPECT_THAT(DecodePredictRequest(message).status().message(),
              HasSubstr("request.output_agents[1]"));
}

// 2 modes x 1 agent x 2 steps x 3 channels = 12 values.
metrics::Prediction ExamplePrediction() {
  metrics::Prediction prediction;
  prediction.agents = {1};
  prediction.num_modes = 2;
  prediction.num_steps = 2;
  for (int i = 0; i < 12; ++i) prediction.values.push_back(0.5 * i - 1.0);
  prediction.probabilities = {0.75, 0.25};
  return prediction;
}

TEST(SceneCodecTest, PredictionRoundTripIsExact) {
  const metrics::Prediction prediction = ExamplePrediction();
  trajbench::v1::Prediction message;
  EncodePrediction(prediction, message);
  const absl::StatusOr<metrics::Prediction> decoded = DecodePrediction(message);
  ASSERT_TRUE(decoded.ok()) << decoded.status();
  EXPECT_EQ(decoded->agents, prediction.agents);
  EXPECT_EQ(decoded->num_modes, 2);
  EXPECT_EQ(decoded->num_steps, 2);
  EXPECT_EQ(decoded->values, prediction.values);
  EXPECT_EQ(decoded->probabilities, prediction.probabilities);
}

TEST(SceneCodecTest, PredictionCountsAndNaNAreNamed) {
  trajbench::v1::Prediction message;
  EncodePrediction(ExamplePrediction(), message);
  message.mutable_values()->RemoveLast();
  EXPECT_THAT(
      DecodePrediction(message).status().message(),
      HasSubstr("prediction.values: 11 values, 12 expected (2 modes x 1 agents x 2 steps x 3)"));
  EncodePrediction(ExamplePrediction(), message);
  message.set_values(7, std::nan(""));
  EXPECT_THAT(DecodePrediction(message).status().message(),
              HasSubstr("prediction.values[7]: not finite"));
  EncodePrediction(ExamplePrediction(), message);
  message.add_probabilities(0.0);
  EXPECT_THAT(DecodePrediction(message).status().message(),
              HasSubstr("prediction.probabilities: 3 values, 2 expected"));
  EncodePrediction(ExamplePrediction(), message);
  message.set_num_steps(-1);
  EXPECT_THAT(DecodePrediction(message).status().message(), HasSubstr("prediction.num_steps"));
}

// Counts whose product would overflow (2^31 - 1 modes x 2^30 steps x 3) are refused by name
// before any product is formed.
TEST(SceneCodecTest, HugeCountsAreRefusedBeforeMultiplying) {
  trajbench::v1::Prediction message;
  EncodePrediction(ExamplePrediction(), message);
  message.set_num_modes(2147483647);
  message.set_num_steps(1 << 30);
  EXPECT_THAT(DecodePrediction(message).status().message(),
              HasSubstr("prediction.num_modes: 2147483647, 0 to 1048576 expected"));
  trajbench::v1::SceneInput scene;
  scene.set_scene_id("s");
  scene.set_source("a2");
  scene.set_dt(0.1);
  scene.set_num_history_steps(1 << 30);
  scene.set_current_step((1 << 30) - 1);
  EXPECT_THAT(DecodeSceneInput(scene).status().message(),
              HasSubstr("num_history_steps 1073741824, 1 to 1048576 expected"));
}

}  // namespace
}  // namespace trajbench::wire
