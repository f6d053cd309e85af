#include "server/scoring/cache_truth.h"

#include <filesystem>
#include <fstream>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "datasets/cache/cache_layout.h"

namespace trajbench::scoring {

bool IsSceneCacheFile(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return false;
  std::ifstream in(path, std::ios::binary);
  std::string magic(cache::kCacheMagic.size(), '\0');
  in.read(magic.data(), static_cast<std::streamsize>(magic.size()));
  return in.good() && magic == cache::kCacheMagic;
}

absl::StatusOr<CacheTruth> CacheTruth::Open(const std::vector<std::string>& paths) {
  CacheTruth truth;
  for (const std::string& path : paths) {
    absl::StatusOr<std::unique_ptr<cache::SceneCacheReader>> reader =
        cache::SceneCacheReader::Open(path);
    if (!reader.ok()) return reader.status();
    const cache::CacheHeader& header = (*reader)->header();
    if (truth.readers_.empty()) {
      truth.task_ = header.task;
      truth.horizon_steps_ = header.horizon_steps;
    } else if (header.task != truth.task_ || header.horizon_steps != truth.horizon_steps_) {
      return absl::InvalidArgumentError(absl::StrCat(
          path, ": task ", header.task, " at ", header.horizon_steps, " steps, but ",
          truth.paths_.front(), " is ", truth.task_, " at ", truth.horizon_steps_, " steps"));
    }
    const size_t r = truth.readers_.size();
    for (int64_t i = 0; i < (*reader)->size(); ++i) {
      const std::string& id = (*reader)->scene_id(i);
      const auto [it, inserted] = truth.where_.try_emplace(id, r, i);
      if (!inserted) {
        return absl::InvalidArgumentError(absl::StrCat(
            "scene '", id, "' is in two caches: ", truth.paths_[it->second.first], " and ", path));
      }
    }
    truth.paths_.push_back(path);
    truth.readers_.push_back(std::shared_ptr<cache::SceneCacheReader>(std::move(*reader)));
  }
  return truth;
}

std::vector<std::string> CacheTruth::ids() const {
  std::vector<std::string> ids;
  ids.reserve(where_.size());
  for (const auto& [id, place] : where_) ids.push_back(id);
  return ids;
}

absl::StatusOr<scene::Scene> CacheTruth::Read(const std::string& id) const {
  const auto it = where_.find(id);
  if (it == where_.end()) {
    return absl::NotFoundError(absl::StrCat("scene '", id, "' is in no truth cache"));
  }
  return readers_[it->second.first]->Read(it->second.second);
}

}  // namespace trajbench::scoring
