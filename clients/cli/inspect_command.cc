#include "clients/cli/inspect_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <system_error>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "datasets/argoverse2/a2_scenario_reader.h"
#include "datasets/argoverse2/parquet_table.h"
#include "datasets/argoverse2/row_dump.h"
#include "datasets/cache/scene_cache_reader.h"
#include "datasets/scene/raw_sources.h"
#include "datasets/waymo/motion_submission.h"
#include "datasets/waymo/scenario_file.h"
#include "datasets/waymo/sim_agents_submission.h"

namespace trajbench::cli {
namespace {

namespace fs = std::filesystem;

absl::Status WithPath(const absl::Status& status, const std::string& path) {
  const std::string message(status.message());
  if (message.find(path) != std::string::npos) return status;
  return absl::Status(status.code(), absl::StrCat(path, ": ", message));
}

std::string FirstBytes(const std::string& path, size_t n) {
  std::ifstream file(path, std::ios::binary);
  std::string bytes(n, '\0');
  file.read(bytes.data(), static_cast<std::streamsize>(n));
  bytes.resize(static_cast<size_t>(file.gcount()));
  return bytes;
}

// The map JSON beside an A2 scenario parquet (log_map_archive_<id>.json for
// scenario_<id>.parquet), or "" when there is none.
std::string SiblingMapJson(const std::string& parquet_path) {
  const fs::path path(parquet_path);
  const std::string stem = path.stem().string();
  if (stem.rfind("scenario_", 0) != 0) return "";
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const fs::path map = dir / absl::StrCat("log_map_archive_", stem.substr(9), ".json");
  std::error_code error;
  return fs::is_regular_file(map, error) ? map.string() : "";
}

// Sets extra[key] = value, or "mixed" when an earlier path set another value.
void SetOrMix(SceneSummary& summary, const std::string& key, const nlohmann::json& value) {
  if (!summary.extra.contains(key)) {
    summary.extra[key] = value;
  } else if (summary.extra[key] != value) {
    summary.extra[key] = "mixed";
  }
}

void AddCounts(SceneSummary& summary, const std::string& key,
               const std::map<std::string, int64_t>& counts) {
  nlohmann::json& sum = summary.extra[key];
  if (sum.is_null()) sum = nlohmann::json::object();
  for (const auto& [name, n] : counts) sum[name] = sum.value(name, int64_t{0}) + n;
}

absl::Status InspectA2Submission(const argoverse2::ParquetTable& table, SceneSummary& summary) {
  absl::StatusOr<std::vector<std::optional<std::string>>> scenarios =
      argoverse2::StringColumn(table, "scenario_id");
  if (!scenarios.ok()) return scenarios.status();
  absl::StatusOr<std::vector<std::optional<std::string>>> tracks =
      argoverse2::StringColumn(table, "track_id");
  if (!tracks.ok()) return tracks.status();
  std::set<std::string> seen_scenarios;
  std::set<std::pair<std::string, std::string>> seen_tracks;
  for (size_t row = 0; row < scenarios->size(); ++row) {
    const std::string scenario = (*scenarios)[row].value_or("");
    if (seen_scenarios.insert(scenario).second) summary.scenario_ids.push_back(scenario);
    seen_tracks.emplace(scenario, (*tracks)[row].value_or(""));
  }
  summary.scenes += static_cast<int64_t>(seen_scenarios.size());
  summary.tracks = summary.tracks.value_or(0) + static_cast<int64_t>(seen_tracks.size());
  summary.extra["rows"] = summary.extra.value("rows", int64_t{0}) + table.num_rows;
  return absl::OkStatus();
}

absl::Status InspectParquet(const std::string& path, SceneSummary& summary,
                            std::set<std::string>& kinds) {
  absl::StatusOr<argoverse2::ParquetTable> table = argoverse2::ReadParquetFile(path);
  if (!table.ok()) return table.status();
  if (table->Find("track_id") != nullptr && table->Find("timestep") != nullptr) {
    const std::string map_path = SiblingMapJson(path);
    absl::StatusOr<scene::RawScene> raw =
        map_path.empty() ? argoverse2::RawSceneFromA2Table(*table, scene::RawMap{})
                         : argoverse2::ReadA2Scenario(path, map_path);
    if (!raw.ok()) return raw.status();
    kinds.insert("a2_scenario");
    AddRawScene(*raw, summary);
    return absl::OkStatus();
  }
  if (table->Find("predicted_trajectory_x") != nullptr) {
    kinds.insert("a2_submission");
    return InspectA2Submission(*table, summary);
  }
  kinds.insert("parquet");
  summary.extra["rows"] = summary.extra.value("rows", int64_t{0}) + table->num_rows;
  nlohmann::json columns = nlohmann::json::array();
  for (const argoverse2::ParquetColumn& column : table->columns) columns.push_back(column.name);
  SetOrMix(summary, "columns", columns);
  return absl::OkStatus();
}

absl::Status InspectWoShard(const std::string& path, SceneSummary& summary) {
  absl::StatusOr<waymo::WoScenarioFileReader> reader = waymo::WoScenarioFileReader::Open(path);
  if (!reader.ok()) return reader.status();
  scene::RawScene raw;
  while (true) {
    absl::StatusOr<bool> more = reader->Next(&raw);
    if (!more.ok()) return more.status();
    if (!*more) return absl::OkStatus();
    AddRawScene(raw, summary);
  }
}

// A binproto is a Sim-Agents submission unless it fails the Sim-Agents rules and passes the motion
// ones (the two messages share field numbers, so a parse alone cannot tell them apart). A file that
// satisfies neither is shown as a Sim-Agents submission with its validation error.
absl::Status InspectSubmission(const std::string& path, SceneSummary& summary,
                               std::set<std::string>& kinds) {
  absl::StatusOr<waymo::SimAgentsSubmission> submission = waymo::ReadSimAgentsSubmission(path);
  if (!submission.ok()) return submission.status();
  const absl::Status sim_agents_rules = waymo::ValidateSimAgentsSubmission(*submission);
  if (!sim_agents_rules.ok()) {
    absl::StatusOr<waymo::MotionSubmission> motion = waymo::ReadMotionSubmission(path);
    if (motion.ok() && waymo::ValidateMotionSubmission(*motion).ok()) {
      kinds.insert("wo_motion_submission");
      for (const waymo::MotionScenarioPredictions& scenario : motion->scenarios) {
        ++summary.scenes;
        summary.scenario_ids.push_back(scenario.scenario_id);
        summary.tracks = summary.tracks.value_or(0) + static_cast<int64_t>(scenario.objects.size());
      }
      return absl::OkStatus();
    }
    summary.extra["validation_error"] = std::string(sim_agents_rules.message());
  }
  kinds.insert("wo_sim_agents_submission");
  for (const waymo::SimAgentsScenarioRollouts& scenario : submission->scenario_rollouts) {
    ++summary.scenes;
    summary.scenario_ids.push_back(scenario.scenario_id);
    summary.rollouts =
        summary.rollouts.value_or(0) + static_cast<int64_t>(scenario.joint_scenes.size());
    if (!scenario.joint_scenes.empty()) {
      summary.tracks = summary.tracks.value_or(0) +
                       static_cast<int64_t>(scenario.joint_scenes.front().trajectories.size());
    }
  }
  return absl::OkStatus();
}

absl::Status InspectCache(const std::string& path, SceneSummary& summary) {
  absl::StatusOr<std::unique_ptr<cache::SceneCacheReader>> reader =
      cache::SceneCacheReader::Open(path);
  if (!reader.ok()) return reader.status();
  const cache::CacheHeader& header = (*reader)->header();
  SetOrMix(summary, "protocol", header.protocol);
  SetOrMix(summary, "task", header.task);
  SetOrMix(summary, "source", std::string(scene::DatasetIdName(header.source)));
  SetOrMix(summary, "split", header.split);
  SetOrMix(summary, "num_history_steps", header.num_history_steps);
  SetOrMix(summary, "horizon_steps", header.horizon_steps);
  AddCounts(summary, "dropped", header.dropped);
  for (int64_t i = 0; i < (*reader)->size(); ++i) {
    absl::StatusOr<scene::Scene> scene = (*reader)->Read(i);
    if (!scene.ok()) return scene.status();
    AddScene(*scene, summary);
  }
  return absl::OkStatus();
}

absl::Status InspectPath(const std::string& path, SceneSummary& summary,
                         std::set<std::string>& kinds) {
  std::error_code error;
  if (fs::is_directory(path, error)) {
    absl::StatusOr<scene::RawSources> sources = scene::FindRawSources({path});
    if (!sources.ok()) return sources.status();
    for (const std::string& dir : sources->a2_scenario_dirs) {
      absl::StatusOr<scene::RawScene> raw = argoverse2::ReadA2ScenarioDir(dir);
      if (!raw.ok()) return raw.status();
      kinds.insert("a2_scenario");
      AddRawScene(*raw, summary);
    }
    for (const std::string& shard : sources->wo_shards) {
      kinds.insert("wo_scenario");
      if (absl::Status status = InspectWoShard(shard, summary); !status.ok()) return status;
    }
    return absl::OkStatus();
  }
  if (!fs::is_regular_file(path, error)) {
    return absl::NotFoundError("no such file or directory");
  }
  const std::string name = fs::path(path).filename().string();
  if (FirstBytes(path, 4) == "PAR1" || fs::path(path).extension() == ".parquet") {
    return InspectParquet(path, summary, kinds);
  }
  if (name.find(".binproto") != std::string::npos) return InspectSubmission(path, summary, kinds);
  if (scene::IsWoShardName(path)) {
    kinds.insert("wo_scenario");
    return InspectWoShard(path, summary);
  }
  kinds.insert("scene_cache");
  return InspectCache(path, summary);
}

int RunInspect(const std::vector<std::string>& paths, bool json) {
  absl::StatusOr<SceneSummary> summary = InspectPaths(paths);
  if (!summary.ok()) {
    std::cerr << "trajbench inspect: " << summary.status().message() << "\n";
    return 1;
  }
  if (json) {
    std::cout << SummaryToJson(*summary).dump() << "\n";
  } else {
    std::cout << SummaryToText(*summary);
  }
  return 0;
}

int RunDumpRows(const std::string& path) {
  absl::StatusOr<argoverse2::ParquetTable> table = argoverse2::ReadParquetFile(path);
  if (!table.ok()) {
    std::cerr << "trajbench inspect: " << table.status().message() << "\n";
    return 1;
  }
  std::cout << argoverse2::CanonicalRowDump(*table);
  std::cout.flush();
  return std::cout.good() ? 0 : 1;
}

struct InspectRequest {
  std::vector<std::string> paths;
  std::string dump_rows;
  bool json = false;
};

}  // namespace

absl::StatusOr<SceneSummary> InspectPaths(const std::vector<std::string>& paths) {
  SceneSummary summary;
  std::set<std::string> kinds;
  for (const std::string& path : paths) {
    if (absl::Status status = InspectPath(path, summary, kinds); !status.ok()) {
      return WithPath(status, path);
    }
  }
  summary.kind = absl::StrJoin(kinds, "+");
  return summary;
}

void AddInspectCommand(CLI::App& app, int& exit_code) {
  auto request = std::make_shared<InspectRequest>();
  CLI::App* command =
      app.add_subcommand("inspect", "Summarize A2 / WO files, submissions or a scene cache");
  command->add_option("paths", request->paths, "Files or directories to inspect");
  command->add_flag("--json", request->json, "Print one JSON object");
  command->add_option("--dump-rows", request->dump_rows,
                      "Print the canonical row dump of a parquet file");
  command->callback([request, command, &exit_code] {
    if (!request->dump_rows.empty()) {
      if (!request->paths.empty() || request->json) {
        std::cerr << "trajbench inspect: --dump-rows takes one parquet file and no other "
                     "argument\n";
        exit_code = 2;
        return;
      }
      exit_code = RunDumpRows(request->dump_rows);
    } else if (request->paths.empty()) {
      std::cerr << "trajbench inspect: give a PATH or --dump-rows FILE\n" << command->help();
      exit_code = 2;
    } else {
      exit_code = RunInspect(request->paths, request->json);
    }
  });
}

}  // namespace trajbench::cli
