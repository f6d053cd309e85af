#include "datasets/scene/raw_sources.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace trajbench::scene {
namespace {

namespace fs = std::filesystem;

bool IsA2ScenarioFileName(const std::string& name) {
  return name.rfind("scenario_", 0) == 0 && name.size() > 8 &&
         name.compare(name.size() - 8, 8, ".parquet") == 0;
}

}  // namespace

bool IsA2ScenarioDir(const std::string& dir) {
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error)) {
    if (entry.is_regular_file(error) && IsA2ScenarioFileName(entry.path().filename().string())) {
      return true;
    }
  }
  return false;
}

bool IsWoShardName(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  const size_t at = name.find(".tfrecord");
  if (at == std::string::npos) return false;
  const size_t end = at + 9;
  return end == name.size() || name[end] == '-';
}

absl::StatusOr<RawSources> FindRawSources(const std::vector<std::string>& paths) {
  RawSources sources;
  for (const std::string& path : paths) {
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (error || !fs::exists(status)) {
      return absl::NotFoundError(absl::StrCat(path, ": no such file or directory"));
    }
    const size_t before = sources.a2_scenario_dirs.size() + sources.wo_shards.size();
    if (fs::is_regular_file(status)) {
      if (!IsWoShardName(path)) {
        return absl::InvalidArgumentError(
            absl::StrCat(path, ": not a WO shard (*.tfrecord*) or an A2 scenario directory"));
      }
      sources.wo_shards.push_back(path);
      continue;
    }
    if (IsA2ScenarioDir(path)) {
      sources.a2_scenario_dirs.push_back(path);
      continue;
    }
    for (fs::recursive_directory_iterator it(path, error), end; !error && it != end;
         it.increment(error)) {
      const std::string entry = it->path().string();
      if (it->is_directory(error) && IsA2ScenarioDir(entry)) {
        sources.a2_scenario_dirs.push_back(entry);
        it.disable_recursion_pending();
      } else if (it->is_regular_file(error) && IsWoShardName(entry)) {
        sources.wo_shards.push_back(entry);
      }
    }
    if (error) return absl::UnavailableError(absl::StrCat(path, ": ", error.message()));
    if (sources.a2_scenario_dirs.size() + sources.wo_shards.size() == before) {
      return absl::NotFoundError(
          absl::StrCat(path, ": holds no A2 scenario directory and no WO *.tfrecord* shard"));
    }
  }
  for (std::vector<std::string>* found : {&sources.a2_scenario_dirs, &sources.wo_shards}) {
    for (std::string& entry : *found) {
      std::error_code error;
      const fs::path canonical = fs::weakly_canonical(entry, error);
      if (!error) entry = canonical.string();
    }
    std::sort(found->begin(), found->end());
    found->erase(std::unique(found->begin(), found->end()), found->end());
  }
  return sources;
}

}  // namespace trajbench::scene
