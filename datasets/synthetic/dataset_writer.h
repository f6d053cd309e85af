// WriteSyntheticDataset: scenes 0 .. num_scenes - 1 of GenerateScene(options, i) written in the
// domain's native format. a2: one scenario directory per scene under out_dir
// (out_dir/<scenario_id>/scenario_<scenario_id>.parquet + log_map_archive_<scenario_id>.json,
// WriteA2ScenarioDir). wo: TFRecord shards out_dir/validation.tfrecord-<k>-of-<n> (five digits
// each, k from 0) of at most kWoScenesPerShard scenes in index order (WriteWoScenarioFile).
// out_dir is created when needed. `progress`, when set, is called after every generated scene
// with (done, total). InvalidArgument for num_scenes < 0; generation and file errors are passed
// on (they name the scene index or the path).
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_DATASET_WRITER_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_DATASET_WRITER_H_

#include <cstdint>
#include <functional>
#include <string>

#include "absl/status/status.h"
#include "datasets/synthetic/scene_generator.h"

namespace trajbench::synthetic {

inline constexpr int64_t kWoScenesPerShard = 100;

// The shard file name for shard k of n ("validation.tfrecord-00003-of-00010").
std::string WoShardName(int64_t k, int64_t n);

absl::Status WriteSyntheticDataset(const SyntheticOptions& options, int64_t num_scenes,
                                   const std::string& out_dir,
                                   const std::function<void(int64_t, int64_t)>& progress = {});

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_DATASET_WRITER_H_
