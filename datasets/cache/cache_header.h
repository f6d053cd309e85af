// What a scene cache file says about itself: the protocol and task its scenes were homogenized
// for, the source dataset and split, the step counts, and the homogenizer's drop counts.
//
// EncodeCacheHeader writes the fields known when a cache is created (all but num_scenes and
// dropped, which SceneCacheWriter::Finish stores in the index); DecodeCacheHeader reads them
// back and fails with absl::DataLossError naming `where` on malformed bytes.
#ifndef TRAJBENCH_DATASETS_CACHE_CACHE_HEADER_H_
#define TRAJBENCH_DATASETS_CACHE_CACHE_HEADER_H_

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "datasets/scene/dataset_id.h"

namespace trajbench::cache {

// The format version this code writes and the only one it reads.
inline constexpr uint32_t kCacheFormatVersion = 1;

struct CacheHeader {
  uint32_t format_version = kCacheFormatVersion;  // set by the writer
  std::string protocol;                           // e.g. "trajbench-homogenize-1"
  std::string task;                               // "marginal" | "joint" | "sim-agents"
  scene::DatasetId source = scene::DatasetId::kArgoverse2;
  std::string split;  // e.g. "val", free text
  int32_t num_history_steps = 0;
  int32_t horizon_steps = 0;
  int64_t num_scenes = 0;                  // set by the writer at Finish
  std::map<std::string, int64_t> dropped;  // homogenizer drop counts (reason -> n)
  std::string created_by;                  // tool + version
};

std::string EncodeCacheHeader(const CacheHeader& header);

// The result has format_version kCacheFormatVersion (SceneCacheReader sets the file's) and no
// num_scenes or dropped (they come from the index).
absl::StatusOr<CacheHeader> DecodeCacheHeader(std::string_view bytes, const std::string& where);

}  // namespace trajbench::cache

#endif  // TRAJBENCH_DATASETS_CACHE_CACHE_HEADER_H_
