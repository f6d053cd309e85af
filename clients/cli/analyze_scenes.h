// Visits the raw scenes under the paths given to `trajbench analyze` (A2 scenario directories
// and WO shards, scene::FindRawSources), in a stable order, calling `visit` for each. Errors name
// the directory or shard; a `visit` error stops the walk.
#ifndef TRAJBENCH_CLIENTS_CLI_ANALYZE_SCENES_H_
#define TRAJBENCH_CLIENTS_CLI_ANALYZE_SCENES_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::cli {

// progress(done, total): total is the number of A2 scenes, 0 while WO shards are being read.
absl::Status ForEachRawScene(const std::vector<std::string>& paths,
                             const std::function<absl::Status(const scene::RawScene&)>& visit,
                             const std::function<void(int64_t, int64_t)>& progress);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_ANALYZE_SCENES_H_
