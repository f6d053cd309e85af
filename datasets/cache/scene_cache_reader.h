// Reads a scene cache written by SceneCacheWriter (layout in cache_layout.h) with random access
// by scene index.
//
// Open checks the leading block (magic, format version == kCacheFormatVersion, header CRC), the
// footer and the index (CRC, every record inside the records region, sizes consistent) and keeps
// the index in memory; records are read on demand with pread, so Read and ReadInput may be called
// from several threads at once. ReadInput reads and decodes only the SceneInput part.
// Every failure names the file and, for a record, the scene index and id: a bad magic or CRC, a
// truncated file, an index entry out of range, an absurd count or length (all are checked before
// anything is allocated), a version this code does not read (absl::FailedPreconditionError), an
// index i outside [0, size()) (absl::OutOfRangeError).
#ifndef TRAJBENCH_DATASETS_CACHE_SCENE_CACHE_READER_H_
#define TRAJBENCH_DATASETS_CACHE_SCENE_CACHE_READER_H_

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/cache/cache_header.h"
#include "datasets/scene/scene.h"

namespace trajbench::cache {

class SceneCacheReader {
 public:
  static absl::StatusOr<std::unique_ptr<SceneCacheReader>> Open(const std::string& path);
  ~SceneCacheReader();
  SceneCacheReader(const SceneCacheReader&) = delete;
  SceneCacheReader& operator=(const SceneCacheReader&) = delete;

  const CacheHeader& header() const { return header_; }
  int64_t size() const { return static_cast<int64_t>(entries_.size()); }
  // The id of scene i; i must be in [0, size()).
  const std::string& scene_id(int64_t i) const { return entries_[static_cast<size_t>(i)].id; }

  absl::StatusOr<scene::Scene> Read(int64_t i) const;
  absl::StatusOr<scene::SceneInput> ReadInput(int64_t i) const;

 private:
  struct Entry {
    std::string id;
    uint64_t offset = 0;
    uint32_t input_size = 0;
    uint32_t truth_size = 0;
  };

  SceneCacheReader(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}

  absl::Status ReadAt(uint64_t offset, size_t size, std::string* out, const char* what) const;
  absl::Status LoadLeading(uint64_t file_size);
  absl::Status LoadIndex(uint64_t file_size);
  // Reads the record prefix and the first `size` payload bytes of scene i.
  absl::StatusOr<std::string> ReadRecord(int64_t i, uint64_t payload_size,
                                         const std::string& where) const;
  absl::StatusOr<std::string> Where(int64_t i) const;

  std::string path_;
  int fd_;
  CacheHeader header_;
  uint64_t records_begin_ = 0;
  std::vector<Entry> entries_;
};

}  // namespace trajbench::cache

#endif  // TRAJBENCH_DATASETS_CACHE_SCENE_CACHE_READER_H_
