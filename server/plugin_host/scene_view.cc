#include "server/plugin_host/scene_view.h"

#include <cstring>
#include <string>

#include "absl/strings/str_cat.h"

namespace trajbench::plugin_host {
namespace {

// Counts above this are refused by the reader, so that every size product fits in 64 bits.
constexpr int64_t kMaxCount = int64_t{1} << 24;

uint64_t AlignUp(uint64_t n) { return (n + 7) & ~uint64_t{7}; }

// The byte size each section must have, from the header's counts.
void ExpectedSectionBytes(const FlatSceneHeader& h, uint64_t bytes[kNumFlatSections]) {
  const uint64_t agents = static_cast<uint64_t>(h.num_agents);
  const uint64_t agent_steps = agents * static_cast<uint64_t>(h.num_history_steps);
  const uint64_t elements = static_cast<uint64_t>(h.num_map_elements);
  const uint64_t pieces = static_cast<uint64_t>(h.num_map_pieces);
  bytes[kSceneIdSection] = h.section_bytes[kSceneIdSection];  // free length, checked apart
  bytes[kPositionsSection] = agent_steps * 2 * sizeof(double);
  bytes[kVelocitiesSection] = agent_steps * 2 * sizeof(double);
  bytes[kHeadingsSection] = agent_steps * sizeof(double);
  bytes[kValidSection] = agent_steps;
  bytes[kAgentTypesSection] = agents * sizeof(int32_t);
  bytes[kAgentIdsSection] = agents * sizeof(int64_t);
  bytes[kHistoryPresentSection] = agents;
  bytes[kHistoryIntervalSection] = agents * 2 * sizeof(double);
  bytes[kHistoryControlPointsSection] =
      agents * static_cast<uint64_t>(h.history_curve_degree + 1) * 2 * sizeof(double);
  bytes[kTargetsSection] = static_cast<uint64_t>(h.num_targets) * sizeof(int32_t);
  bytes[kMapIdsSection] = elements * sizeof(int64_t);
  bytes[kMapTypesSection] = elements * sizeof(int32_t);
  bytes[kMapPointOffsetsSection] = (elements + 1) * sizeof(int32_t);
  bytes[kMapPointsSection] = static_cast<uint64_t>(h.num_map_points) * 2 * sizeof(double);
  bytes[kMapPieceOffsetsSection] = (elements + 1) * sizeof(int32_t);
  bytes[kMapPieceIntervalsSection] = pieces * 2 * sizeof(double);
  bytes[kMapPieceControlPointsSection] =
      pieces * static_cast<uint64_t>(h.map_piece_degree + 1) * 2 * sizeof(double);
}

template <typename T>
T* SectionData(uint8_t* base, const FlatSceneHeader& h, FlatSection s) {
  return reinterpret_cast<T*>(base + h.section_offset[s]);
}

template <typename T>
const T* SectionData(const uint8_t* base, const FlatSceneHeader& h, FlatSection s) {
  return reinterpret_cast<const T*>(base + h.section_offset[s]);
}

absl::Status Invalid(const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat("flat scene: ", what));
}

// Offsets array of n + 1 entries: starts at 0, never decreases, ends at `total`.
absl::Status CheckOffsets(const int32_t* offsets, int32_t n, int32_t total, const char* name) {
  if (offsets[0] != 0) return Invalid(absl::StrCat(name, "[0] = ", offsets[0], ", expected 0"));
  for (int32_t e = 0; e < n; ++e) {
    if (offsets[e + 1] < offsets[e]) {
      return Invalid(absl::StrCat(name, " decrease at element ", e));
    }
  }
  if (offsets[n] != total) {
    return Invalid(absl::StrCat(name, "[", n, "] = ", offsets[n], ", expected ", total));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status FlattenScene(const scene::SceneInput& input, std::vector<uint8_t>* buffer) {
  const int num_agents = static_cast<int>(input.agents.size());
  const int steps = input.num_history_steps;
  const std::string scene_label = absl::StrCat("scene '", input.scene_id, "'");
  if (steps < 1 || steps > kMaxCount || num_agents > kMaxCount) {
    return absl::InvalidArgumentError(absl::StrCat(scene_label, ": ", num_agents, " agents x ",
                                                   steps, " history steps cannot be sent"));
  }
  for (int a = 0; a < num_agents; ++a) {
    const scene::AgentHistory& agent = input.agents[a];
    if (agent.positions.rows() != steps || agent.velocities.rows() != steps ||
        agent.headings.size() != steps || agent.valid.size() != steps) {
      return absl::InvalidArgumentError(absl::StrCat(scene_label, ", agent ", a, " (id ", agent.id,
                                                     "): history arrays do not have ", steps,
                                                     " rows"));
    }
    const int rows = static_cast<int>(agent.history_curve.control_points.rows());
    if (rows != 0 && rows != scene::kHistoryCurveDegree + 1) {
      return absl::InvalidArgumentError(
          absl::StrCat(scene_label, ", agent ", a, " (id ", agent.id, "): history curve of degree ",
                       rows - 1, ", the plugin ABI carries degree ", scene::kHistoryCurveDegree));
    }
  }
  for (int t : input.target_agents) {
    if (t < 0 || t >= num_agents) {
      return absl::InvalidArgumentError(
          absl::StrCat(scene_label, ": target index ", t, " outside [0, ", num_agents, ")"));
    }
  }
  int64_t num_points = 0;
  int64_t num_pieces = 0;
  for (size_t e = 0; e < input.map.size(); ++e) {
    const scene::MapElement& element = input.map[e];
    for (const scene::BernsteinPiece& piece : element.pieces) {
      if (piece.control_points.rows() != scene::kMapPieceDegree + 1) {
        return absl::InvalidArgumentError(
            absl::StrCat(scene_label, ", map element ", element.id, ": piece of degree ",
                         piece.control_points.rows() - 1, ", the plugin ABI carries degree ",
                         scene::kMapPieceDegree));
      }
    }
    num_points += element.polyline.size();
    num_pieces += static_cast<int64_t>(element.pieces.size());
  }
  if (static_cast<int64_t>(input.map.size()) > kMaxCount || num_points > kMaxCount ||
      num_pieces > kMaxCount) {
    return absl::InvalidArgumentError(absl::StrCat(scene_label, ": map too large to send"));
  }

  FlatSceneHeader h;
  h.dt = input.dt;
  h.source_dataset = static_cast<int32_t>(input.source);
  h.num_agents = num_agents;
  h.num_history_steps = steps;
  h.history_curve_degree = scene::kHistoryCurveDegree;
  h.num_targets = static_cast<int32_t>(input.target_agents.size());
  h.num_map_elements = static_cast<int32_t>(input.map.size());
  h.num_map_points = static_cast<int32_t>(num_points);
  h.num_map_pieces = static_cast<int32_t>(num_pieces);
  h.map_piece_degree = scene::kMapPieceDegree;
  h.section_bytes[kSceneIdSection] = input.scene_id.size() + 1;
  uint64_t bytes[kNumFlatSections];
  ExpectedSectionBytes(h, bytes);
  uint64_t offset = AlignUp(sizeof(FlatSceneHeader));
  for (int s = 0; s < kNumFlatSections; ++s) {
    h.section_offset[s] = offset;
    h.section_bytes[s] = bytes[s];
    offset = AlignUp(offset + bytes[s]);
  }
  h.total_bytes = offset;
  buffer->assign(offset, 0);
  uint8_t* base = buffer->data();
  std::memcpy(base, &h, sizeof(h));
  std::memcpy(SectionData<char>(base, h, kSceneIdSection), input.scene_id.c_str(),
              input.scene_id.size() + 1);

  double* positions = SectionData<double>(base, h, kPositionsSection);
  double* velocities = SectionData<double>(base, h, kVelocitiesSection);
  double* headings = SectionData<double>(base, h, kHeadingsSection);
  uint8_t* valid = SectionData<uint8_t>(base, h, kValidSection);
  int32_t* types = SectionData<int32_t>(base, h, kAgentTypesSection);
  int64_t* ids = SectionData<int64_t>(base, h, kAgentIdsSection);
  uint8_t* present = SectionData<uint8_t>(base, h, kHistoryPresentSection);
  double* interval = SectionData<double>(base, h, kHistoryIntervalSection);
  double* curve = SectionData<double>(base, h, kHistoryControlPointsSection);
  const int curve_points = scene::kHistoryCurveDegree + 1;
  for (int a = 0; a < num_agents; ++a) {
    const scene::AgentHistory& agent = input.agents[a];
    for (int t = 0; t < steps; ++t) {
      const size_t i = static_cast<size_t>(a) * steps + t;
      positions[2 * i] = agent.positions(t, 0);
      positions[2 * i + 1] = agent.positions(t, 1);
      velocities[2 * i] = agent.velocities(t, 0);
      velocities[2 * i + 1] = agent.velocities(t, 1);
      headings[i] = agent.headings(t);
      valid[i] = agent.valid(t) ? 1 : 0;
    }
    types[a] = static_cast<int32_t>(agent.type);
    ids[a] = agent.id;
    if (agent.history_curve.control_points.rows() == curve_points) {
      present[a] = 1;
      interval[2 * a] = agent.history_curve.s0;
      interval[2 * a + 1] = agent.history_curve.s1;
      for (int k = 0; k < curve_points; ++k) {
        curve[(static_cast<size_t>(a) * curve_points + k) * 2] =
            agent.history_curve.control_points(k, 0);
        curve[(static_cast<size_t>(a) * curve_points + k) * 2 + 1] =
            agent.history_curve.control_points(k, 1);
      }
    }
  }
  int32_t* targets = SectionData<int32_t>(base, h, kTargetsSection);
  for (size_t i = 0; i < input.target_agents.size(); ++i) targets[i] = input.target_agents[i];

  int64_t* map_ids = SectionData<int64_t>(base, h, kMapIdsSection);
  int32_t* map_types = SectionData<int32_t>(base, h, kMapTypesSection);
  int32_t* point_offsets = SectionData<int32_t>(base, h, kMapPointOffsetsSection);
  double* points = SectionData<double>(base, h, kMapPointsSection);
  int32_t* piece_offsets = SectionData<int32_t>(base, h, kMapPieceOffsetsSection);
  double* piece_intervals = SectionData<double>(base, h, kMapPieceIntervalsSection);
  double* piece_points = SectionData<double>(base, h, kMapPieceControlPointsSection);
  const int piece_rows = scene::kMapPieceDegree + 1;
  int32_t point = 0;
  int32_t piece_index = 0;
  for (size_t e = 0; e < input.map.size(); ++e) {
    const scene::MapElement& element = input.map[e];
    map_ids[e] = element.id;
    map_types[e] = static_cast<int32_t>(element.type);
    point_offsets[e] = point;
    piece_offsets[e] = piece_index;
    for (const Eigen::Vector2d& p : element.polyline.points()) {
      points[2 * point] = p.x();
      points[2 * point + 1] = p.y();
      ++point;
    }
    for (const scene::BernsteinPiece& piece : element.pieces) {
      piece_intervals[2 * piece_index] = piece.s0;
      piece_intervals[2 * piece_index + 1] = piece.s1;
      for (int k = 0; k < piece_rows; ++k) {
        piece_points[(static_cast<size_t>(piece_index) * piece_rows + k) * 2] =
            piece.control_points(k, 0);
        piece_points[(static_cast<size_t>(piece_index) * piece_rows + k) * 2 + 1] =
            piece.control_points(k, 1);
      }
      ++piece_index;
    }
  }
  point_offsets[input.map.size()] = point;
  piece_offsets[input.map.size()] = piece_index;
  return absl::OkStatus();
}

absl::Status ViewFlatScene(std::span<const uint8_t> buffer, trajbench_scene_input* view) {
  if (reinterpret_cast<uintptr_t>(buffer.data()) % 8 != 0) {
    return Invalid("buffer is not 8-byte aligned");
  }
  if (buffer.size() < sizeof(FlatSceneHeader)) {
    return Invalid(absl::StrCat(buffer.size(), " bytes, shorter than the header"));
  }
  FlatSceneHeader h;
  std::memcpy(&h, buffer.data(), sizeof(h));
  if (h.magic != kFlatSceneMagic) return Invalid("bad magic number");
  if (h.total_bytes > buffer.size()) {
    return Invalid(
        absl::StrCat("header says ", h.total_bytes, " bytes, buffer has ", buffer.size()));
  }
  const int32_t counts[] = {h.num_agents,       h.num_history_steps, h.num_targets,
                            h.num_map_elements, h.num_map_points,    h.num_map_pieces};
  for (int32_t c : counts) {
    if (c < 0 || c > kMaxCount) return Invalid(absl::StrCat("count ", c, " out of range"));
  }
  if (h.history_curve_degree != scene::kHistoryCurveDegree ||
      h.map_piece_degree != scene::kMapPieceDegree) {
    return Invalid(absl::StrCat("curve degrees ", h.history_curve_degree, " and ",
                                h.map_piece_degree, ", expected ", scene::kHistoryCurveDegree,
                                " and ", scene::kMapPieceDegree));
  }
  uint64_t expected[kNumFlatSections];
  ExpectedSectionBytes(h, expected);
  for (int s = 0; s < kNumFlatSections; ++s) {
    const uint64_t offset = h.section_offset[s];
    const uint64_t bytes = h.section_bytes[s];
    if (bytes != expected[s]) {
      return Invalid(absl::StrCat("section ", s, " has ", bytes, " bytes, expected ", expected[s]));
    }
    if (offset % 8 != 0 || offset < sizeof(FlatSceneHeader) || offset > h.total_bytes ||
        bytes > h.total_bytes - offset) {
      return Invalid(absl::StrCat("section ", s, " at offset ", offset, " (", bytes,
                                  " bytes) lies outside the ", h.total_bytes, "-byte buffer"));
    }
  }
  const uint8_t* base = buffer.data();
  const uint64_t id_bytes = h.section_bytes[kSceneIdSection];
  const char* scene_id = SectionData<char>(base, h, kSceneIdSection);
  if (id_bytes == 0 || scene_id[id_bytes - 1] != '\0') {
    return Invalid("scene id is not NUL-terminated");
  }
  const int32_t* targets = SectionData<int32_t>(base, h, kTargetsSection);
  for (int32_t i = 0; i < h.num_targets; ++i) {
    if (targets[i] < 0 || targets[i] >= h.num_agents) {
      return Invalid(absl::StrCat("target ", i, " = agent index ", targets[i], " outside [0, ",
                                  h.num_agents, ")"));
    }
  }
  const int32_t* point_offsets = SectionData<int32_t>(base, h, kMapPointOffsetsSection);
  const int32_t* piece_offsets = SectionData<int32_t>(base, h, kMapPieceOffsetsSection);
  if (absl::Status s =
          CheckOffsets(point_offsets, h.num_map_elements, h.num_map_points, "map point offsets");
      !s.ok()) {
    return s;
  }
  if (absl::Status s =
          CheckOffsets(piece_offsets, h.num_map_elements, h.num_map_pieces, "map piece offsets");
      !s.ok()) {
    return s;
  }

  *view = trajbench_scene_input{};
  view->struct_size = sizeof(trajbench_scene_input);
  view->scene_id = scene_id;
  view->source_dataset = h.source_dataset;
  view->dt = h.dt;
  view->num_agents = h.num_agents;
  view->num_history_steps = h.num_history_steps;
  view->positions = SectionData<double>(base, h, kPositionsSection);
  view->velocities = SectionData<double>(base, h, kVelocitiesSection);
  view->headings = SectionData<double>(base, h, kHeadingsSection);
  view->valid = SectionData<uint8_t>(base, h, kValidSection);
  view->agent_types = SectionData<int32_t>(base, h, kAgentTypesSection);
  view->agent_ids = SectionData<int64_t>(base, h, kAgentIdsSection);
  view->history_curve_degree = h.history_curve_degree;
  view->history_curve_present = SectionData<uint8_t>(base, h, kHistoryPresentSection);
  view->history_curve_interval = SectionData<double>(base, h, kHistoryIntervalSection);
  view->history_control_points = SectionData<double>(base, h, kHistoryControlPointsSection);
  view->num_targets = h.num_targets;
  view->target_agents = targets;
  view->num_map_elements = h.num_map_elements;
  view->map_ids = SectionData<int64_t>(base, h, kMapIdsSection);
  view->map_types = SectionData<int32_t>(base, h, kMapTypesSection);
  view->map_point_offsets = point_offsets;
  view->map_points = SectionData<double>(base, h, kMapPointsSection);
  view->map_piece_degree = h.map_piece_degree;
  view->map_piece_offsets = piece_offsets;
  view->map_piece_intervals = SectionData<double>(base, h, kMapPieceIntervalsSection);
  view->map_piece_control_points = SectionData<double>(base, h, kMapPieceControlPointsSection);
  return absl::OkStatus();
}

}  // namespace trajbench::plugin_host
