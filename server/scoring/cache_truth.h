// Ground truth from scene caches (datasets/cache) for `trajbench score`: homogenized scenes found
// by scene id across one or more cache files, so that a submission made in the homogenized
// protocol (e.g. WO scenes re-split at step 49 with 41 future steps) is scored against the scenes
// it was made for.
//
// Open reads every cache's index; the caches must agree on the task and the horizon, and a scene
// id in two caches is InvalidArgument naming both files. Read is safe from several threads.
// IsSceneCacheFile says whether a path is a regular file that starts with the cache magic.
#ifndef TRAJBENCH_SERVER_SCORING_CACHE_TRUTH_H_
#define TRAJBENCH_SERVER_SCORING_CACHE_TRUTH_H_

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/cache/scene_cache_reader.h"
#include "datasets/scene/scene.h"

namespace trajbench::scoring {

bool IsSceneCacheFile(const std::string& path);

class CacheTruth {
 public:
  static absl::StatusOr<CacheTruth> Open(const std::vector<std::string>& paths);

  int64_t size() const { return static_cast<int64_t>(where_.size()); }
  std::vector<std::string> ids() const;
  bool Contains(const std::string& id) const { return where_.count(id) > 0; }
  const std::string& task() const { return task_; }
  int horizon_steps() const { return horizon_steps_; }
  // NotFound for an id no cache holds.
  absl::StatusOr<scene::Scene> Read(const std::string& id) const;

 private:
  std::vector<std::shared_ptr<cache::SceneCacheReader>> readers_;
  std::vector<std::string> paths_;
  std::map<std::string, std::pair<size_t, int64_t>> where_;  // id -> (reader, scene index)
  std::string task_;
  int horizon_steps_ = 0;
};

}  // namespace trajbench::scoring

#endif  // TRAJBENCH_SERVER_SCORING_CACHE_TRUTH_H_
