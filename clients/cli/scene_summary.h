// What `trajbench inspect` reports about a file: counts summed over every scene it holds. The
// same summary serves raw scenes (A2 / WO files), homogenized scenes (cache files) and Sim-Agents
// submissions; keys that do not apply to a kind stay empty and are left out of the JSON.
#ifndef TRAJBENCH_CLIENTS_CLI_SCENE_SUMMARY_H_
#define TRAJBENCH_CLIENTS_CLI_SCENE_SUMMARY_H_

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "datasets/scene/raw_scene.h"
#include "datasets/scene/scene.h"

namespace trajbench::cli {

struct SceneSummary {
  std::string kind;  // a2_scenario, wo_scenario, scene_cache, wo_sim_agents_submission, ...
  int64_t scenes = 0;
  std::optional<int64_t> tracks;
  std::optional<std::map<std::string, int64_t>> tracks_by_type;
  std::optional<int64_t> valid_states;
  std::optional<int64_t> targets;
  std::optional<std::map<std::string, int64_t>> map_elements_by_type;
  std::optional<int64_t> rollouts;
  std::vector<std::string> scenario_ids;
  // Kind-specific extras (cache header fields, submission metadata), printed under their keys.
  nlohmann::json extra = nlohmann::json::object();
};

// The type name `inspect` uses for a raw track: the dataset's own name, lower-case, without WO's
// "TYPE_" prefix (A2 "riderless_bicycle", WO TYPE_VEHICLE -> "vehicle").
std::string NativeTypeLabel(const scene::RawTrack& track);

// Adds one raw scene: tracks by native type, valid states, targets (A2 scored + focal tracks, WO
// tracks_to_predict), map elements by kind (lanes by lane type, crosswalks, road edges, road lines,
// stop signs, drivable areas, speed bumps, driveways).
void AddRawScene(const scene::RawScene& raw, SceneSummary& summary);

// Adds one homogenized scene: agents by shared type, valid history + future states, targets,
// protocol map elements plus evaluation-map road edges and drivable-area boundaries by type.
void AddScene(const scene::Scene& scene, SceneSummary& summary);

// The summary as one JSON object with the keys of the `inspect --json` contract.
nlohmann::json SummaryToJson(const SceneSummary& summary);

// A few human-readable lines.
std::string SummaryToText(const SceneSummary& summary);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_SCENE_SUMMARY_H_
