// Writes a scene cache: the homogenized scenes of one split and task in one file (layout in
// cache_layout.h), streamed record by record.
//
// Create opens `path` + ".tmp" and writes the leading block; Append validates a scene with
// scene::ValidateScene (and rejects a repeated scene id) before writing its record; Finish
// writes the index and the footer, flushes, and renames the file to `path`. A writer destroyed
// before Finish (or whose Finish failed) removes its ".tmp" file, so a half-written cache never
// appears under `path`. After an I/O error the writer refuses further calls.
// header.format_version and header.num_scenes are set by the writer.
#ifndef TRAJBENCH_DATASETS_CACHE_SCENE_CACHE_WRITER_H_
#define TRAJBENCH_DATASETS_CACHE_SCENE_CACHE_WRITER_H_

#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <unordered_set>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/cache/cache_header.h"
#include "datasets/scene/scene.h"

namespace trajbench::cache {

class SceneCacheWriter {
 public:
  static absl::StatusOr<std::unique_ptr<SceneCacheWriter>> Create(const std::string& path,
                                                                  CacheHeader header);
  ~SceneCacheWriter();
  SceneCacheWriter(const SceneCacheWriter&) = delete;
  SceneCacheWriter& operator=(const SceneCacheWriter&) = delete;

  absl::Status Append(const scene::Scene& scene);
  absl::Status Finish(const std::map<std::string, int64_t>& dropped = {});

  const CacheHeader& header() const { return header_; }

 private:
  SceneCacheWriter(std::string path, CacheHeader header, std::FILE* file);

  absl::Status Write(const std::string& bytes, const char* what);
  absl::Status CheckOpen() const;
  void Abandon();

  std::string path_;
  std::string tmp_path_;
  CacheHeader header_;
  std::FILE* file_;
  uint64_t offset_ = 0;
  bool failed_ = false;
  std::string index_entries_;
  std::unordered_set<std::string> scene_ids_;
};

}  // namespace trajbench::cache

#endif  // TRAJBENCH_DATASETS_CACHE_SCENE_CACHE_WRITER_H_
