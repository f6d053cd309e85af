#include "server/wire/scene_codec.h"

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::wire {
namespace {

constexpr int kPointValues = 2;

void EncodePoints(const scene::StepPoints& points, google::protobuf::RepeatedField<double>& out) {
  out.Reserve(static_cast<int>(points.rows()) * kPointValues);
  for (Eigen::Index row = 0; row < points.rows(); ++row) {
    out.Add(points(row, 0));
    out.Add(points(row, 1));
  }
}

absl::Status CheckCount(const std::string& field, int actual, int expected,
                        const std::string& derivation) {
  if (actual == expected) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat(field, ": ", actual, " values, ", expected, " expected", derivation));
}

absl::StatusOr<scene::StepPoints> DecodePoints(const google::protobuf::RepeatedField<double>& in,
                                               int steps, const std::string& field) {
  TRAJBENCH_RETURN_IF_ERROR(
      CheckCount(field, in.size(), steps * kPointValues, absl::StrCat(" (", steps, " steps x 2)")));
  scene::StepPoints points(steps, 2);
  for (int row = 0; row < steps; ++row) {
    points(row, 0) = in.Get(row * kPointValues);
    points(row, 1) = in.Get(row * kPointValues + 1);
  }
  return points;
}

absl::StatusOr<std::vector<Eigen::Vector2d>> DecodePointList(
    const google::protobuf::RepeatedField<double>& in, const std::string& field) {
  if (in.size() % kPointValues != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, ": ", in.size(), " values, an even count expected (x, y pairs)"));
  }
  std::vector<Eigen::Vector2d> points;
  points.reserve(static_cast<size_t>(in.size() / kPointValues));
  for (int i = 0; i < in.size(); i += kPointValues) {
    const Eigen::Vector2d point(in.Get(i), in.Get(i + 1));
    if (!point.allFinite()) {
      return absl::InvalidArgumentError(
          absl::StrCat(field, "[", i / kPointValues, "]: not finite"));
    }
    points.push_back(point);
  }
  return points;
}

void EncodePiece(const scene::BernsteinPiece& piece, trajbench::v1::BernsteinPiece& out) {
  out.Clear();
  out.mutable_control_points()->Reserve(static_cast<int>(piece.control_points.rows()) *
                                        kPointValues);
  for (Eigen::Index row = 0; row < piece.control_points.rows(); ++row) {
    out.add_control_points(piece.control_points(row, 0));
    out.add_control_points(piece.control_points(row, 1));
  }
  out.set_s0(piece.s0);
  out.set_s1(piece.s1);
}

// `degree` fixes the control-point count; a piece without control points is allowed when
// `allow_empty` (a history curve that was not computed).
absl::StatusOr<scene::BernsteinPiece> DecodePiece(const trajbench::v1::BernsteinPiece& message,
                                                  int degree, bool allow_empty,
                                                  const std::string& field) {
  scene::BernsteinPiece piece;
  piece.s0 = message.s0();
  piece.s1 = message.s1();
  if (allow_empty && message.control_points().empty()) {
    piece.control_points.resize(0, 2);
    return piece;
  }
  const int rows = degree + 1;
  TRAJBENCH_RETURN_IF_ERROR(CheckCount(absl::StrCat(field, ".control_points"),
                                       message.control_points_size(), rows * kPointValues,
                                       absl::StrCat(" (degree ", degree, ": ", rows, " x 2)")));
  piece.control_points.resize(rows, 2);
  for (int row = 0; row < rows; ++row) {
    piece.control_points(row, 0) = message.control_points(row * kPointValues);
    piece.control_points(row, 1) = message.control_points(row * kPointValues + 1);
  }
  return piece;
}

// Counts (steps, modes, agents) are bounded so that every product of them fits in int64_t.
constexpr int kMaxCount = 1 << 20;

absl::Status CheckIndexCount(const std::string& field, int count) {
  if (count >= 0 && count <= kMaxCount) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat(field, ": ", count, ", 0 to ", kMaxCount, " expected"));
}

}  // namespace

trajbench::v1::Task EncodeTask(homogenize::Task task) {
  switch (task) {
    case homogenize::Task::kMarginal:
      return trajbench::v1::TASK_MARGINAL;
    case homogenize::Task::kJoint:
      return trajbench::v1::TASK_JOINT;
    case homogenize::Task::kSimAgents:
      return trajbench::v1::TASK_SIM_AGENTS;
  }
  return trajbench::v1::TASK_UNSPECIFIED;
}

absl::StatusOr<homogenize::Task> DecodeTask(trajbench::v1::Task task) {
  switch (task) {
    case trajbench::v1::TASK_MARGINAL:
      return homogenize::Task::kMarginal;
    case trajbench::v1::TASK_JOINT:
      return homogenize::Task::kJoint;
    case trajbench::v1::TASK_SIM_AGENTS:
      return homogenize::Task::kSimAgents;
    default:
      break;
  }
  return absl::InvalidArgumentError(
      absl::StrCat("task: ", static_cast<int>(task), " is not a known task"));
}

void EncodeSceneInput(const scene::SceneInput& input, trajbench::v1::SceneInput& out) {
  out.Clear();
  out.set_scene_id(input.scene_id);
  out.set_source(std::string(scene::DatasetIdName(input.source)));
  out.set_dt(input.dt);
  out.set_current_step(input.current_step);
  out.set_num_history_steps(input.num_history_steps);
  out.mutable_agents()->Reserve(static_cast<int>(input.agents.size()));
  for (const scene::AgentHistory& agent : input.agents) {
    trajbench::v1::AgentHistory& message = *out.add_agents();
    message.set_id(agent.id);
    message.set_native_id(agent.native_id);
    message.set_type(std::string(scene::AgentTypeName(agent.type)));
    EncodePoints(agent.positions, *message.mutable_positions());
    EncodePoints(agent.velocities, *message.mutable_velocities());
    message.mutable_headings()->Reserve(static_cast<int>(agent.headings.size()));
    for (Eigen::Index i = 0; i < agent.headings.size(); ++i)
      message.add_headings(agent.headings(i));
    message.mutable_valid()->Reserve(static_cast<int>(agent.valid.size()));
    for (Eigen::Index i = 0; i < agent.valid.size(); ++i) message.add_valid(agent.valid(i));
    EncodePiece(agent.history_curve, *message.mutable_history_curve());
  }
  for (const int target : input.target_agents) out.add_target_agents(target);
  out.mutable_map()->Reserve(static_cast<int>(input.map.size()));
  for (const scene::MapElement& element : input.map) {
    trajbench::v1::MapElement& message = *out.add_map();
    message.set_id(element.id);
    message.set_type(std::string(scene::MapElementTypeName(element.type)));
    message.mutable_points()->Reserve(element.polyline.size() * kPointValues);
    for (const Eigen::Vector2d& point : element.polyline.points()) {
      message.add_points(point.x());
      message.add_points(point.y());
    }
    for (const scene::BernsteinPiece& piece : element.pieces) {
      EncodePiece(piece, *message.add_pieces());
    }
  }
}

absl::StatusOr<scene::SceneInput> DecodeSceneInput(const trajbench::v1::SceneInput& message) {
  scene::SceneInput input;
  input.scene_id = message.scene_id();
  const std::optional<scene::DatasetId> source = scene::ParseDatasetId(message.source());
  if (!source.has_value()) {
    return absl::InvalidArgumentError(absl::StrCat("scene ", message.scene_id(), ": source \"",
                                                   message.source(), "\" is not a known dataset"));
  }
  input.source = *source;
  input.dt = message.dt();
  input.current_step = message.current_step();
  input.num_history_steps = message.num_history_steps();
  const int steps = input.num_history_steps;
  if (steps < 1 || steps > kMaxCount) {
    return absl::InvalidArgumentError(absl::StrCat("scene ", message.scene_id(),
                                                   ": num_history_steps ", steps, ", 1 to ",
                                                   kMaxCount, " expected"));
  }
  input.agents.reserve(static_cast<size_t>(message.agents_size()));
  for (int a = 0; a < message.agents_size(); ++a) {
    const trajbench::v1::AgentHistory& agent_message = message.agents(a);
    const std::string field = absl::StrCat("agents[", a, "]");
    scene::AgentHistory agent;
    agent.id = agent_message.id();
    agent.native_id = agent_message.native_id();
    const std::optional<scene::AgentType> type = scene::ParseAgentType(agent_message.type());
    if (!type.has_value()) {
      return absl::InvalidArgumentError(
          absl::StrCat(field, ".type: \"", agent_message.type(), "\" is not a known agent type"));
    }
    agent.type = *type;
    TRAJBENCH_ASSIGN_OR_RETURN(agent.positions, DecodePoints(agent_message.positions(), steps,
                                                             absl::StrCat(field, ".positions")));
    TRAJBENCH_ASSIGN_OR_RETURN(agent.velocities, DecodePoints(agent_message.velocities(), steps,
                                                              absl::StrCat(field, ".velocities")));
    TRAJBENCH_RETURN_IF_ERROR(CheckCount(absl::StrCat(field, ".headings"),
                                         agent_message.headings_size(), steps,
                                         absl::StrCat(" (", steps, " steps)")));
    agent.headings.resize(steps);
    for (int i = 0; i < steps; ++i) agent.headings(i) = agent_message.headings(i);
    TRAJBENCH_RETURN_IF_ERROR(CheckCount(absl::StrCat(field, ".valid"), agent_message.valid_size(),
                                         steps, absl::StrCat(" (", steps, " steps)")));
    agent.valid.resize(steps);
    for (int i = 0; i < steps; ++i) agent.valid(i) = agent_message.valid(i);
    TRAJBENCH_ASSIGN_OR_RETURN(
        agent.history_curve,
        DecodePiece(agent_message.history_curve(), scene::kHistoryCurveDegree,
                    /*allow_empty=*/true, absl::StrCat(field, ".history_curve")));
    input.agents.push_back(std::move(agent));
  }
  input.target_agents.assign(message.target_agents().begin(), message.target_agents().end());
  input.map.reserve(static_cast<size_t>(message.map_size()));
  for (int e = 0; e < message.map_size(); ++e) {
    const trajbench::v1::MapElement& element_message = message.map(e);
    const std::string field = absl::StrCat("map[", e, "]");
    scene::MapElement element;
    element.id = element_message.id();
    const std::optional<scene::MapElementType> type =
        scene::ParseMapElementType(element_message.type());
    if (!type.has_value()) {
      return absl::InvalidArgumentError(absl::StrCat(field, ".type: \"", element_message.type(),
                                                     "\" is not a known map element type"));
    }
    element.type = *type;
    TRAJBENCH_ASSIGN_OR_RETURN(
        std::vector<Eigen::Vector2d> points,
        DecodePointList(element_message.points(), absl::StrCat(field, ".points")));
    element.polyline = scene::Polyline(std::move(points));
    element.pieces.reserve(static_cast<size_t>(element_message.pieces_size()));
    for (int p = 0; p < element_message.pieces_size(); ++p) {
      TRAJBENCH_ASSIGN_OR_RETURN(
          scene::BernsteinPiece piece,
          DecodePiece(element_message.pieces(p), scene::kMapPieceDegree, /*allow_empty=*/false,
                      absl::StrCat(field, ".pieces[", p, "]")));
      element.pieces.push_back(std::move(piece));
    }
    input.map.push_back(std::move(element));
  }
  TRAJBENCH_RETURN_IF_ERROR(scene::ValidateSceneInput(input));
  return input;
}

void EncodePredictRequest(const predictor::PredictRequest& request,
                          trajbench::v1::PredictRequest& out) {
  out.Clear();
  out.set_task(EncodeTask(request.task));
  out.set_horizon_steps(request.horizon_steps);
  out.set_dt(request.dt);
  out.set_num_modes(request.num_modes);
  for (const int agent : request.output_agents) out.add_output_agents(agent);
  out.set_seed(request.seed);
}

absl::StatusOr<predictor::PredictRequest> DecodePredictRequest(
    const trajbench::v1::PredictRequest& message) {
  predictor::PredictRequest request;
  TRAJBENCH_ASSIGN_OR_RETURN(request.task, DecodeTask(message.task()));
  if (message.horizon_steps() < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("request.horizon_steps: ", message.horizon_steps(), ", >= 1 expected"));
  }
  request.horizon_steps = message.horizon_steps();
  if (!std::isfinite(message.dt()) || message.dt() <= 0.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("request.dt: ", message.dt(), ", finite and > 0 expected"));
  }
  request.dt = message.dt();
  if (message.num_modes() < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("request.num_modes: ", message.num_modes(), ", >= 1 expected"));
  }
  request.num_modes = message.num_modes();
  for (int i = 0; i < message.output_agents_size(); ++i) {
    if (message.output_agents(i) < 0) {
      return absl::InvalidArgumentError(absl::StrCat(
          "request.output_agents[", i, "]: ", message.output_agents(i), ", >= 0 expected"));
    }
  }
  request.output_agents.assign(message.output_agents().begin(), message.output_agents().end());
  request.seed = message.seed();
  return request;
}

void EncodePrediction(const metrics::Prediction& prediction, trajbench::v1::Prediction& out) {
  out.Clear();
  for (const int agent : prediction.agents) out.add_agents(agent);
  out.set_num_modes(prediction.num_modes);
  out.set_num_steps(prediction.num_steps);
  out.mutable_values()->Add(prediction.values.begin(), prediction.values.end());
  out.mutable_probabilities()->Add(prediction.probabilities.begin(),
                                   prediction.probabilities.end());
}

absl::StatusOr<metrics::Prediction> DecodePrediction(const trajbench::v1::Prediction& message) {
  TRAJBENCH_RETURN_IF_ERROR(CheckIndexCount("prediction.num_modes", message.num_modes()));
  TRAJBENCH_RETURN_IF_ERROR(CheckIndexCount("prediction.num_steps", message.num_steps()));
  TRAJBENCH_RETURN_IF_ERROR(CheckIndexCount("prediction.agents", message.agents_size()));
  const int64_t expected_values = static_cast<int64_t>(message.num_modes()) *
                                  message.agents_size() * message.num_steps() *
                                  metrics::kPredictionChannels;
  if (message.values_size() != expected_values) {
    return absl::InvalidArgumentError(
        absl::StrCat("prediction.values: ", message.values_size(), " values, ", expected_values,
                     " expected (", message.num_modes(), " modes x ", message.agents_size(),
                     " agents x ", message.num_steps(), " steps x 3)"));
  }
  if (message.probabilities_size() != message.num_modes()) {
    return absl::InvalidArgumentError(
        absl::StrCat("prediction.probabilities: ", message.probabilities_size(), " values, ",
                     message.num_modes(), " expected (one per mode)"));
  }
  for (int i = 0; i < message.values_size(); ++i) {
    if (!std::isfinite(message.values(i))) {
      return absl::InvalidArgumentError(absl::StrCat("prediction.values[", i, "]: not finite"));
    }
  }
  for (int i = 0; i < message.probabilities_size(); ++i) {
    if (!std::isfinite(message.probabilities(i))) {
      return absl::InvalidArgumentError(
          absl::StrCat("prediction.probabilities[", i, "]: not finite"));
    }
  }
  metrics::Prediction prediction;
  prediction.agents.assign(message.agents().begin(), message.agents().end());
  prediction.num_modes = message.num_modes();
  prediction.num_steps = message.num_steps();
  prediction.values.assign(message.values().begin(), message.values().end());
  prediction.probabilities.assign(message.probabilities().begin(), message.probabilities().end());
  return prediction;
}

}  // namespace trajbench::wire
