#include "clients/cli/scene_summary.h"

#include <algorithm>
#include <cctype>

#include "absl/strings/str_cat.h"
#include "datasets/scene/agent_type.h"
#include "datasets/scene/map_type.h"

namespace trajbench::cli {
namespace {

using Counts = std::optional<std::map<std::string, int64_t>>;

void Count(Counts& counts, const std::string& key, int64_t n = 1) {
  if (!counts) counts.emplace();
  if (n > 0) (*counts)[key] += n;
}

std::string MapTypeLabel(scene::MapElementType type) {
  return std::string(scene::MapElementTypeName(type));
}

int64_t CountValid(const scene::StepMask& mask) { return mask.count(); }

}  // namespace

std::string NativeTypeLabel(const scene::RawTrack& track) {
  std::string label = track.native_type;
  if (label.rfind("TYPE_", 0) == 0) label = label.substr(5);
  std::transform(label.begin(), label.end(), label.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return label;
}

void AddRawScene(const scene::RawScene& raw, SceneSummary& summary) {
  ++summary.scenes;
  if (!summary.tracks_by_type) summary.tracks_by_type.emplace();
  if (!summary.map_elements_by_type) summary.map_elements_by_type.emplace();
  summary.scenario_ids.push_back(raw.scenario_id);
  int64_t valid = 0;
  for (const scene::RawTrack& track : raw.tracks) {
    Count(summary.tracks_by_type, NativeTypeLabel(track));
    valid += std::count_if(track.states.begin(), track.states.end(),
                           [](const scene::RawState& state) { return state.valid; });
  }
  summary.tracks = summary.tracks.value_or(0) + static_cast<int64_t>(raw.tracks.size());
  summary.valid_states = summary.valid_states.value_or(0) + valid;
  summary.targets =
      summary.targets.value_or(0) + static_cast<int64_t>(scene::ScoredTrackIndices(raw).size());
  const scene::RawMap& map = raw.map;
  for (const scene::RawLane& lane : map.lanes)
    Count(summary.map_elements_by_type, MapTypeLabel(lane.type));
  Count(summary.map_elements_by_type, "crosswalk", static_cast<int64_t>(map.crosswalks.size()));
  Count(summary.map_elements_by_type, "road_edge", static_cast<int64_t>(map.road_edges.size()));
  Count(summary.map_elements_by_type, "road_line", static_cast<int64_t>(map.road_lines.size()));
  Count(summary.map_elements_by_type, "stop_sign", static_cast<int64_t>(map.stop_signs.size()));
  Count(summary.map_elements_by_type, "drivable_area",
        static_cast<int64_t>(map.drivable_areas.size()));
  Count(summary.map_elements_by_type, "speed_bump", static_cast<int64_t>(map.speed_bumps.size()));
  Count(summary.map_elements_by_type, "driveway", static_cast<int64_t>(map.driveways.size()));
}

void AddScene(const scene::Scene& scene, SceneSummary& summary) {
  ++summary.scenes;
  if (!summary.tracks_by_type) summary.tracks_by_type.emplace();
  if (!summary.map_elements_by_type) summary.map_elements_by_type.emplace();
  summary.scenario_ids.push_back(scene.input.scene_id);
  int64_t valid = 0;
  for (size_t i = 0; i < scene.input.agents.size(); ++i) {
    const scene::AgentHistory& agent = scene.input.agents[i];
    Count(summary.tracks_by_type, std::string(scene::AgentTypeName(agent.type)));
    valid += CountValid(agent.valid);
    if (i < scene.truth.agents.size()) valid += CountValid(scene.truth.agents[i].valid);
  }
  summary.tracks = summary.tracks.value_or(0) + static_cast<int64_t>(scene.input.agents.size());
  summary.valid_states = summary.valid_states.value_or(0) + valid;
  summary.targets =
      summary.targets.value_or(0) + static_cast<int64_t>(scene.input.target_agents.size());
  for (const scene::MapElement& element : scene.input.map) {
    Count(summary.map_elements_by_type, MapTypeLabel(element.type));
  }
  for (const scene::MapElement& element : scene.truth.map.road_edges) {
    Count(summary.map_elements_by_type, MapTypeLabel(element.type));
  }
  for (const scene::MapElement& element : scene.truth.map.drivable_area_boundaries) {
    Count(summary.map_elements_by_type, MapTypeLabel(element.type));
  }
}

nlohmann::json SummaryToJson(const SceneSummary& summary) {
  nlohmann::json json = nlohmann::json::object();
  json["kind"] = summary.kind;
  json["scenes"] = summary.scenes;
  if (summary.tracks) json["tracks"] = *summary.tracks;
  if (summary.tracks_by_type) json["tracks_by_type"] = *summary.tracks_by_type;
  if (summary.valid_states) json["valid_states"] = *summary.valid_states;
  if (summary.targets) json["targets"] = *summary.targets;
  if (summary.map_elements_by_type) json["map_elements_by_type"] = *summary.map_elements_by_type;
  if (summary.rollouts) json["rollouts"] = *summary.rollouts;
  json["scenario_ids"] = summary.scenario_ids;
  for (const auto& [key, value] : summary.extra.items()) json[key] = value;
  return json;
}

std::string SummaryToText(const SceneSummary& summary) {
  std::string text = absl::StrCat(summary.kind, ": ", summary.scenes, " scene(s)\n");
  if (summary.tracks) {
    absl::StrAppend(&text, "tracks: ", *summary.tracks, " (");
    bool first = true;
    for (const auto& [type, n] : summary.tracks_by_type.value_or(Counts::value_type{})) {
      absl::StrAppend(&text, first ? "" : ", ", type, " ", n);
      first = false;
    }
    absl::StrAppend(&text, ")\n");
  }
  if (summary.valid_states) absl::StrAppend(&text, "valid states: ", *summary.valid_states, "\n");
  if (summary.targets) absl::StrAppend(&text, "targets: ", *summary.targets, "\n");
  if (summary.map_elements_by_type) {
    absl::StrAppend(&text, "map elements:");
    for (const auto& [type, n] : *summary.map_elements_by_type) {
      absl::StrAppend(&text, " ", type, " ", n);
    }
    absl::StrAppend(&text, "\n");
  }
  if (summary.rollouts) absl::StrAppend(&text, "rollouts: ", *summary.rollouts, "\n");
  for (const auto& [key, value] : summary.extra.items()) {
    absl::StrAppend(&text, key, ": ", value.dump(), "\n");
  }
  const size_t shown = std::min<size_t>(summary.scenario_ids.size(), 5);
  absl::StrAppend(&text, "scenario ids:");
  for (size_t i = 0; i < shown; ++i) absl::StrAppend(&text, " ", summary.scenario_ids[i]);
  if (summary.scenario_ids.size() > shown) {
    absl::StrAppend(&text, " ... (", summary.scenario_ids.size() - shown, " more)");
  }
  absl::StrAppend(&text, "\n");
  return text;
}

}  // namespace trajbench::cli
