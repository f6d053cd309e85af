// Finds the raw dataset files under the paths a user names (`inspect`, `import`, the truth of
// `score`): A2 scenario directories (holding scenario_<id>.parquet) and WO TFRecord shards
// (*.tfrecord*). A path may be a scenario directory, a shard, or a directory searched recursively
// for either. Results are canonical paths, sorted and without repeats (overlapping paths name each
// scene once), so that every run visits the scenes in the same order.
#ifndef TRAJBENCH_DATASETS_SCENE_RAW_SOURCES_H_
#define TRAJBENCH_DATASETS_SCENE_RAW_SOURCES_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace trajbench::scene {

struct RawSources {
  std::vector<std::string> a2_scenario_dirs;
  std::vector<std::string> wo_shards;
};

// Whether `dir` holds an A2 scenario file (scenario_*.parquet).
bool IsA2ScenarioDir(const std::string& dir);

// Whether the file name looks like a WO scenario shard ("*.tfrecord" or "*.tfrecord-*").
bool IsWoShardName(const std::string& path);

// Fails naming the path: NotFound when it does not exist or is a directory holding neither kind,
// InvalidArgument when it is a regular file that is not a shard.
absl::StatusOr<RawSources> FindRawSources(const std::vector<std::string>& paths);

}  // namespace trajbench::scene

#endif  // TRAJBENCH_DATASETS_SCENE_RAW_SOURCES_H_
