#include "datasets/cache/scene_codec.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/cache/column_codec.h"
#include "datasets/cache/wire.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::cache {
namespace {

using scene::BernsteinPiece;
using scene::ControlPoints;
using scene::MapElement;
using scene::StepMask;
using scene::StepPoints;

constexpr int64_t kIntMin = std::numeric_limits<int>::min();
constexpr int64_t kIntMax = std::numeric_limits<int>::max();

void PutMask(const StepMask& mask, WireWriter& out) {
  for (Eigen::Index begin = 0; begin < mask.size(); begin += 8) {
    uint8_t byte = 0;
    for (Eigen::Index bit = 0; bit < 8 && begin + bit < mask.size(); ++bit) {
      if (mask[begin + bit]) byte |= static_cast<uint8_t>(1u << bit);
    }
    out.PutU8(byte);
  }
}

absl::StatusOr<StepMask> ReadMask(size_t steps, WireReader& in, const char* field) {
  TRAJBENCH_ASSIGN_OR_RETURN(std::string_view bytes, in.ReadBytes((steps + 7) / 8, field));
  StepMask mask(static_cast<Eigen::Index>(steps));
  for (size_t t = 0; t < steps; ++t) {
    mask[static_cast<Eigen::Index>(t)] = (static_cast<uint8_t>(bytes[t / 8]) >> (t % 8)) & 1;
  }
  return mask;
}

// The per-step arrays of all agents, valid steps only, agent-major.
struct StepColumns {
  std::vector<double> x, y, vx, vy, heading;

  void Add(const StepPoints& positions, const StepPoints& velocities,
           const Eigen::VectorXd& headings, const StepMask& valid) {
    for (Eigen::Index t = 0; t < valid.size(); ++t) {
      if (!valid[t]) continue;
      x.push_back(positions(t, 0));
      y.push_back(positions(t, 1));
      vx.push_back(velocities(t, 0));
      vy.push_back(velocities(t, 1));
      heading.push_back(headings[t]);
    }
  }

  void Encode(WireWriter& out) const {
    for (const std::vector<double>* column : {&x, &y, &vx, &vy, &heading}) {
      EncodeColumn(*column, ColumnPrecision::kExact, out);
    }
  }

  absl::Status Decode(size_t count, WireReader& in) {
    TRAJBENCH_ASSIGN_OR_RETURN(x, DecodeColumn(count, in, "position x"));
    TRAJBENCH_ASSIGN_OR_RETURN(y, DecodeColumn(count, in, "position y"));
    TRAJBENCH_ASSIGN_OR_RETURN(vx, DecodeColumn(count, in, "velocity x"));
    TRAJBENCH_ASSIGN_OR_RETURN(vy, DecodeColumn(count, in, "velocity y"));
    TRAJBENCH_ASSIGN_OR_RETURN(heading, DecodeColumn(count, in, "heading"));
    return absl::OkStatus();
  }

  // Fills the arrays of one agent from the values starting at `*next`.
  void Scatter(const StepMask& valid, size_t* next, StepPoints& positions, StepPoints& velocities,
               Eigen::VectorXd& headings) const {
    const Eigen::Index steps = valid.size();
    positions = StepPoints::Zero(steps, 2);
    velocities = StepPoints::Zero(steps, 2);
    headings = Eigen::VectorXd::Zero(steps);
    for (Eigen::Index t = 0; t < steps; ++t) {
      if (!valid[t]) continue;
      const size_t i = (*next)++;
      positions(t, 0) = x[i];
      positions(t, 1) = y[i];
      velocities(t, 0) = vx[i];
      velocities(t, 1) = vy[i];
      headings[t] = heading[i];
    }
  }
};

size_t CountValid(const StepMask& mask) { return static_cast<size_t>(mask.count()); }

// Control points (x, y of every row) and intervals (s0, s1 interleaved) of a list of pieces.
struct PieceColumns {
  std::vector<double> x, y, intervals;

  void Add(const BernsteinPiece& piece) {
    for (Eigen::Index r = 0; r < piece.control_points.rows(); ++r) {
      x.push_back(piece.control_points(r, 0));
      y.push_back(piece.control_points(r, 1));
    }
    intervals.push_back(piece.s0);
    intervals.push_back(piece.s1);
  }

  void Encode(ColumnPrecision precision, WireWriter& out) const {
    EncodeColumn(x, precision, out);
    EncodeColumn(y, precision, out);
    EncodeColumn(intervals, ColumnPrecision::kExact, out);
  }

  absl::Status Decode(size_t rows, size_t pieces, WireReader& in) {
    TRAJBENCH_ASSIGN_OR_RETURN(x, DecodeColumn(rows, in, "control point x"));
    TRAJBENCH_ASSIGN_OR_RETURN(y, DecodeColumn(rows, in, "control point y"));
    TRAJBENCH_ASSIGN_OR_RETURN(intervals, DecodeColumn(2 * pieces, in, "piece interval"));
    return absl::OkStatus();
  }

  void Scatter(size_t rows, size_t* next_row, size_t* next_piece, BernsteinPiece& piece) const {
    piece.control_points = ControlPoints(static_cast<Eigen::Index>(rows), 2);
    for (size_t r = 0; r < rows; ++r) {
      piece.control_points(static_cast<Eigen::Index>(r), 0) = x[*next_row];
      piece.control_points(static_cast<Eigen::Index>(r), 1) = y[*next_row];
      ++*next_row;
    }
    piece.s0 = intervals[2 * *next_piece];
    piece.s1 = intervals[2 * *next_piece + 1];
    ++*next_piece;
  }
};

void EncodeElements(const std::vector<MapElement>& elements, WireWriter& out) {
  out.PutVarint(elements.size());
  std::vector<double> x, y;
  PieceColumns pieces;
  for (const MapElement& element : elements) {
    out.PutSignedVarint(element.id);
    out.PutU8(static_cast<uint8_t>(element.type));
    out.PutVarint(element.polyline.points().size());
    out.PutVarint(element.pieces.size());
    for (const BernsteinPiece& piece : element.pieces) {
      out.PutVarint(static_cast<uint64_t>(piece.control_points.rows()));
      pieces.Add(piece);
    }
    for (const Eigen::Vector2d& point : element.polyline.points()) {
      x.push_back(point.x());
      y.push_back(point.y());
    }
  }
  EncodeColumn(x, ColumnPrecision::kMillimetre, out);
  EncodeColumn(y, ColumnPrecision::kMillimetre, out);
  pieces.Encode(ColumnPrecision::kMillimetre, out);
}

absl::StatusOr<std::vector<MapElement>> DecodeElements(WireReader& in, const char* field) {
  // Every element takes at least 4 bytes (id, type, two counts).
  TRAJBENCH_ASSIGN_OR_RETURN(const size_t count, in.ReadCount(in.remaining() / 4, field));
  std::vector<MapElement> elements(count);
  std::vector<size_t> num_points(count);
  std::vector<std::vector<size_t>> piece_rows(count);
  size_t total_points = 0;
  size_t total_rows = 0;
  size_t total_pieces = 0;
  for (size_t e = 0; e < count; ++e) {
    TRAJBENCH_ASSIGN_OR_RETURN(elements[e].id, in.ReadSignedVarint("element id"));
    TRAJBENCH_ASSIGN_OR_RETURN(const uint8_t type, in.ReadU8("element type"));
    if (type >= scene::kNumMapElementTypes) {
      return in.Error("element type",
                      absl::StrCat("unknown map element type ", static_cast<int>(type)));
    }
    elements[e].type = static_cast<scene::MapElementType>(type);
    TRAJBENCH_ASSIGN_OR_RETURN(num_points[e], in.ReadCount(in.remaining(), "element points"));
    TRAJBENCH_ASSIGN_OR_RETURN(const size_t pieces, in.ReadCount(in.remaining(), "element pieces"));
    piece_rows[e].resize(pieces);
    for (size_t p = 0; p < pieces; ++p) {
      TRAJBENCH_ASSIGN_OR_RETURN(piece_rows[e][p], in.ReadCount(kMaxControlPoints, "piece rows"));
      total_rows += piece_rows[e][p];
    }
    total_points += num_points[e];
    total_pieces += pieces;
    if (total_points > in.remaining() || total_rows > in.remaining() ||
        total_pieces > in.remaining()) {
      return in.Error(field, absl::StrCat("element ", e, " needs more values than bytes left"));
    }
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<double> x,
                             DecodeColumn(total_points, in, "point x"));
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<double> y,
                             DecodeColumn(total_points, in, "point y"));
  PieceColumns pieces;
  TRAJBENCH_RETURN_IF_ERROR(pieces.Decode(total_rows, total_pieces, in));
  size_t next_point = 0;
  size_t next_row = 0;
  size_t next_piece = 0;
  for (size_t e = 0; e < count; ++e) {
    std::vector<Eigen::Vector2d> points(num_points[e]);
    for (Eigen::Vector2d& point : points) {
      point = Eigen::Vector2d(x[next_point], y[next_point]);
      ++next_point;
    }
    elements[e].polyline = scene::Polyline(std::move(points));
    elements[e].pieces.resize(piece_rows[e].size());
    for (size_t p = 0; p < piece_rows[e].size(); ++p) {
      pieces.Scatter(piece_rows[e][p], &next_row, &next_piece, elements[e].pieces[p]);
    }
  }
  return elements;
}

// Indices (targets, evaluated agents), each in [0, num_agents).
void PutIndices(const std::vector<int>& indices, WireWriter& out) {
  out.PutVarint(indices.size());
  for (int index : indices) out.PutSignedVarint(index);
}

absl::StatusOr<std::vector<int>> ReadIndices(size_t num_agents, WireReader& in, const char* field) {
  TRAJBENCH_ASSIGN_OR_RETURN(const size_t count, in.ReadCount(in.remaining(), field));
  std::vector<int> indices(count);
  for (int& index : indices) {
    TRAJBENCH_ASSIGN_OR_RETURN(
        const int64_t value, in.ReadSignedInRange(0, static_cast<int64_t>(num_agents) - 1, field));
    index = static_cast<int>(value);
  }
  return indices;
}

absl::Status CheckAgentSteps(size_t agents, size_t steps, WireReader& in, const char* field) {
  if (steps > kMaxSteps || (steps > 0 && agents > kMaxAgentSteps / steps)) {
    return in.Error(field, absl::StrCat(agents, " agents x ", steps, " steps exceed the limit ",
                                        kMaxAgentSteps));
  }
  return absl::OkStatus();
}

absl::Status Unencodable(const scene::SceneInput& input, const std::string& what) {
  return absl::InvalidArgumentError(
      absl::StrCat("scene '", input.scene_id, "': ", what, " exceeds the cache format limits"));
}

absl::Status CheckPieces(const scene::SceneInput& input, const std::string& field,
                         const std::vector<MapElement>& elements) {
  for (size_t e = 0; e < elements.size(); ++e) {
    for (size_t p = 0; p < elements[e].pieces.size(); ++p) {
      if (static_cast<size_t>(elements[e].pieces[p].control_points.rows()) > kMaxControlPoints) {
        return Unencodable(
            input, absl::StrCat(field, " element ", e, " piece ", p, ": ",
                                elements[e].pieces[p].control_points.rows(), " control points"));
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status CheckEncodable(const scene::Scene& scene) {
  const scene::SceneInput& input = scene.input;
  if (input.scene_id.size() > kMaxIdBytes) return Unencodable(input, "scene id length");
  const size_t agents = input.agents.size();
  for (const size_t steps : {static_cast<size_t>(input.num_history_steps),
                             static_cast<size_t>(scene.truth.num_future_steps)}) {
    if (steps > kMaxSteps || (steps > 0 && agents > kMaxAgentSteps / steps)) {
      return Unencodable(input, absl::StrCat(agents, " agents x ", steps, " steps"));
    }
  }
  for (size_t a = 0; a < agents; ++a) {
    if (input.agents[a].native_id.size() > kMaxIdBytes) {
      return Unencodable(input, absl::StrCat("agent ", a, " native id length"));
    }
    if (static_cast<size_t>(input.agents[a].history_curve.control_points.rows()) >
        kMaxControlPoints) {
      return Unencodable(input, absl::StrCat("agent ", a, " history curve rows"));
    }
  }
  TRAJBENCH_RETURN_IF_ERROR(CheckPieces(input, "map", input.map));
  TRAJBENCH_RETURN_IF_ERROR(CheckPieces(input, "road edges", scene.truth.map.road_edges));
  TRAJBENCH_RETURN_IF_ERROR(
      CheckPieces(input, "drivable area boundaries", scene.truth.map.drivable_area_boundaries));
  return CheckPieces(input, "signal lanes", scene.truth.map.signal_lanes);
}

std::string EncodeSceneInput(const scene::SceneInput& input) {
  std::string bytes;
  WireWriter out(&bytes);
  out.PutString(input.scene_id);
  out.PutU8(static_cast<uint8_t>(input.source));
  out.PutDouble(input.dt);
  out.PutSignedVarint(input.current_step);
  out.PutSignedVarint(input.num_history_steps);
  out.PutVarint(input.agents.size());
  StepColumns steps;
  PieceColumns curves;
  for (const scene::AgentHistory& agent : input.agents) {
    out.PutSignedVarint(agent.id);
    out.PutString(agent.native_id);
    out.PutU8(static_cast<uint8_t>(agent.type));
    PutMask(agent.valid, out);
    out.PutVarint(static_cast<uint64_t>(agent.history_curve.control_points.rows()));
    steps.Add(agent.positions, agent.velocities, agent.headings, agent.valid);
    if (agent.history_curve.control_points.rows() > 0) curves.Add(agent.history_curve);
  }
  PutIndices(input.target_agents, out);
  steps.Encode(out);
  curves.Encode(ColumnPrecision::kExact, out);
  EncodeElements(input.map, out);
  return bytes;
}

absl::StatusOr<scene::SceneInput> DecodeSceneInput(std::string_view bytes,
                                                   const std::string& where) {
  WireReader in(bytes, where);
  scene::SceneInput input;
  TRAJBENCH_ASSIGN_OR_RETURN(input.scene_id, in.ReadString(kMaxIdBytes, "scene id"));
  TRAJBENCH_ASSIGN_OR_RETURN(const uint8_t source, in.ReadU8("source"));
  if (source > static_cast<uint8_t>(scene::DatasetId::kWaymo)) {
    return in.Error("source", absl::StrCat("unknown dataset ", static_cast<int>(source)));
  }
  input.source = static_cast<scene::DatasetId>(source);
  TRAJBENCH_ASSIGN_OR_RETURN(input.dt, in.ReadDouble("dt"));
  TRAJBENCH_ASSIGN_OR_RETURN(const int64_t current_step,
                             in.ReadSignedInRange(kIntMin, kIntMax, "current step"));
  input.current_step = static_cast<int>(current_step);
  TRAJBENCH_ASSIGN_OR_RETURN(const int64_t history_steps,
                             in.ReadSignedInRange(1, kMaxSteps, "history steps"));
  input.num_history_steps = static_cast<int>(history_steps);
  const size_t steps = static_cast<size_t>(history_steps);
  // Every agent takes at least 4 bytes plus its mask.
  TRAJBENCH_ASSIGN_OR_RETURN(const size_t num_agents,
                             in.ReadCount(in.remaining() / (4 + (steps + 7) / 8), "agent count"));
  TRAJBENCH_RETURN_IF_ERROR(CheckAgentSteps(num_agents, steps, in, "agent count"));
  input.agents.resize(num_agents);
  std::vector<size_t> curve_rows(num_agents);
  size_t total_valid = 0;
  size_t total_rows = 0;
  size_t total_curves = 0;
  for (size_t a = 0; a < num_agents; ++a) {
    scene::AgentHistory& agent = input.agents[a];
    TRAJBENCH_ASSIGN_OR_RETURN(agent.id, in.ReadSignedVarint("agent id"));
    TRAJBENCH_ASSIGN_OR_RETURN(agent.native_id, in.ReadString(kMaxIdBytes, "agent native id"));
    TRAJBENCH_ASSIGN_OR_RETURN(const uint8_t type, in.ReadU8("agent type"));
    if (type >= scene::kNumAgentTypes) {
      return in.Error("agent type",
                      absl::StrCat("agent ", a, ": unknown agent type ", static_cast<int>(type)));
    }
    agent.type = static_cast<scene::AgentType>(type);
    TRAJBENCH_ASSIGN_OR_RETURN(agent.valid, ReadMask(steps, in, "history validity"));
    TRAJBENCH_ASSIGN_OR_RETURN(curve_rows[a],
                               in.ReadCount(kMaxControlPoints, "history curve rows"));
    total_valid += CountValid(agent.valid);
    total_rows += curve_rows[a];
    total_curves += curve_rows[a] > 0 ? 1 : 0;
  }
  TRAJBENCH_ASSIGN_OR_RETURN(input.target_agents, ReadIndices(num_agents, in, "target agents"));
  StepColumns columns;
  TRAJBENCH_RETURN_IF_ERROR(columns.Decode(total_valid, in));
  PieceColumns curves;
  TRAJBENCH_RETURN_IF_ERROR(curves.Decode(total_rows, total_curves, in));
  size_t next = 0;
  size_t next_row = 0;
  size_t next_curve = 0;
  for (size_t a = 0; a < num_agents; ++a) {
    scene::AgentHistory& agent = input.agents[a];
    columns.Scatter(agent.valid, &next, agent.positions, agent.velocities, agent.headings);
    if (curve_rows[a] > 0) {
      curves.Scatter(curve_rows[a], &next_row, &next_curve, agent.history_curve);
    }
  }
  TRAJBENCH_ASSIGN_OR_RETURN(input.map, DecodeElements(in, "map"));
  TRAJBENCH_RETURN_IF_ERROR(in.ExpectEnd());
  return input;
}

std::string EncodeSceneTruth(const scene::SceneTruth& truth) {
  std::string bytes;
  WireWriter out(&bytes);
  out.PutSignedVarint(truth.num_future_steps);
  out.PutVarint(truth.agents.size());
  StepColumns steps;
  std::vector<double> length, width, height;
  for (const scene::AgentFuture& agent : truth.agents) {
    PutMask(agent.valid, out);
    steps.Add(agent.positions, agent.velocities, agent.headings, agent.valid);
    length.push_back(agent.length);
    width.push_back(agent.width);
    height.push_back(agent.height);
  }
  steps.Encode(out);
  for (const std::vector<double>* column : {&length, &width, &height}) {
    EncodeColumn(*column, ColumnPrecision::kExact, out);
  }
  PutIndices(truth.evaluated_agents, out);
  EncodeElements(truth.map.road_edges, out);
  EncodeElements(truth.map.drivable_area_boundaries, out);
  EncodeElements(truth.map.signal_lanes, out);
  out.PutVarint(truth.map.traffic_lights.size());
  std::vector<double> stop_x, stop_y;
  for (const std::vector<scene::TrafficLightState>& step : truth.map.traffic_lights) {
    out.PutVarint(step.size());
    for (const scene::TrafficLightState& light : step) {
      out.PutSignedVarint(light.lane_id);
      out.PutSignedVarint(static_cast<int32_t>(light.state));
      out.PutU8(light.stop_point.has_value() ? 1 : 0);
      if (light.stop_point.has_value()) {
        stop_x.push_back(light.stop_point->x());
        stop_y.push_back(light.stop_point->y());
      }
    }
  }
  EncodeColumn(stop_x, ColumnPrecision::kExact, out);
  EncodeColumn(stop_y, ColumnPrecision::kExact, out);
  return bytes;
}

absl::StatusOr<scene::SceneTruth> DecodeSceneTruth(std::string_view bytes,
                                                   const std::string& where) {
  WireReader in(bytes, where);
  scene::SceneTruth truth;
  TRAJBENCH_ASSIGN_OR_RETURN(const int64_t future_steps,
                             in.ReadSignedInRange(1, kMaxSteps, "future steps"));
  truth.num_future_steps = static_cast<int>(future_steps);
  const size_t steps = static_cast<size_t>(future_steps);
  TRAJBENCH_ASSIGN_OR_RETURN(const size_t num_agents,
                             in.ReadCount(in.remaining() / ((steps + 7) / 8), "agent count"));
  TRAJBENCH_RETURN_IF_ERROR(CheckAgentSteps(num_agents, steps, in, "agent count"));
  truth.agents.resize(num_agents);
  size_t total_valid = 0;
  for (scene::AgentFuture& agent : truth.agents) {
    TRAJBENCH_ASSIGN_OR_RETURN(agent.valid, ReadMask(steps, in, "future validity"));
    total_valid += CountValid(agent.valid);
  }
  StepColumns columns;
  TRAJBENCH_RETURN_IF_ERROR(columns.Decode(total_valid, in));
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<double> length,
                             DecodeColumn(num_agents, in, "length"));
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<double> width,
                             DecodeColumn(num_agents, in, "width"));
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<double> height,
                             DecodeColumn(num_agents, in, "height"));
  size_t next = 0;
  for (size_t a = 0; a < num_agents; ++a) {
    scene::AgentFuture& agent = truth.agents[a];
    columns.Scatter(agent.valid, &next, agent.positions, agent.velocities, agent.headings);
    agent.length = length[a];
    agent.width = width[a];
    agent.height = height[a];
  }
  TRAJBENCH_ASSIGN_OR_RETURN(truth.evaluated_agents,
                             ReadIndices(num_agents, in, "evaluated agents"));
  TRAJBENCH_ASSIGN_OR_RETURN(truth.map.road_edges, DecodeElements(in, "road edges"));
  TRAJBENCH_ASSIGN_OR_RETURN(truth.map.drivable_area_boundaries,
                             DecodeElements(in, "drivable area boundaries"));
  TRAJBENCH_ASSIGN_OR_RETURN(truth.map.signal_lanes, DecodeElements(in, "signal lanes"));
  TRAJBENCH_ASSIGN_OR_RETURN(const size_t light_steps,
                             in.ReadCount(std::min(2 * kMaxSteps, in.remaining()), "light steps"));
  truth.map.traffic_lights.resize(light_steps);
  std::vector<scene::TrafficLightState*> with_stop;
  for (std::vector<scene::TrafficLightState>& step : truth.map.traffic_lights) {
    // Every light takes at least 3 bytes.
    TRAJBENCH_ASSIGN_OR_RETURN(const size_t lights,
                               in.ReadCount(in.remaining() / 3, "light count"));
    step.resize(lights);
    for (scene::TrafficLightState& light : step) {
      TRAJBENCH_ASSIGN_OR_RETURN(light.lane_id, in.ReadSignedVarint("lane id"));
      TRAJBENCH_ASSIGN_OR_RETURN(
          const int64_t state,
          in.ReadSignedInRange(std::numeric_limits<int32_t>::min(),
                               std::numeric_limits<int32_t>::max(), "signal state"));
      light.state = static_cast<scene::TrafficSignalState>(state);
      TRAJBENCH_ASSIGN_OR_RETURN(const uint8_t has_stop, in.ReadU8("stop point flag"));
      if (has_stop > 1)
        return in.Error("stop point flag", absl::StrCat("value ", static_cast<int>(has_stop)));
      if (has_stop == 1) with_stop.push_back(&light);
    }
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<double> stop_x,
                             DecodeColumn(with_stop.size(), in, "stop point x"));
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<double> stop_y,
                             DecodeColumn(with_stop.size(), in, "stop point y"));
  for (size_t i = 0; i < with_stop.size(); ++i) {
    with_stop[i]->stop_point = Eigen::Vector2d(stop_x[i], stop_y[i]);
  }
  TRAJBENCH_RETURN_IF_ERROR(in.ExpectEnd());
  return truth;
}

}  // namespace trajbench::cache
