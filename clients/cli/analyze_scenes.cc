#include "clients/cli/analyze_scenes.h"

#include "absl/status/statusor.h"
#include "datasets/argoverse2/a2_scenario_reader.h"
#include "datasets/scene/raw_sources.h"
#include "datasets/waymo/scenario_file.h"

namespace trajbench::cli {

absl::Status ForEachRawScene(const std::vector<std::string>& paths,
                             const std::function<absl::Status(const scene::RawScene&)>& visit,
                             const std::function<void(int64_t, int64_t)>& progress) {
  absl::StatusOr<scene::RawSources> sources = scene::FindRawSources(paths);
  if (!sources.ok()) return sources.status();
  const auto a2_total = static_cast<int64_t>(sources->a2_scenario_dirs.size());
  int64_t done = 0;
  for (const std::string& dir : sources->a2_scenario_dirs) {
    absl::StatusOr<scene::RawScene> raw = argoverse2::ReadA2ScenarioDir(dir);
    if (!raw.ok()) return raw.status();
    const absl::Status status = visit(*raw);
    if (!status.ok()) return status;
    if (progress) progress(++done, sources->wo_shards.empty() ? a2_total : 0);
  }
  for (const std::string& shard : sources->wo_shards) {
    absl::StatusOr<waymo::WoScenarioFileReader> reader = waymo::WoScenarioFileReader::Open(shard);
    if (!reader.ok()) return reader.status();
    scene::RawScene raw;
    while (true) {
      absl::StatusOr<bool> more = reader->Next(&raw);
      if (!more.ok()) return more.status();
      if (!*more) break;
      const absl::Status status = visit(raw);
      if (!status.ok()) return status;
      if (progress) progress(++done, 0);
    }
  }
  return absl::OkStatus();
}

}  // namespace trajbench::cli
