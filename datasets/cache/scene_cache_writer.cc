#include "datasets/cache/scene_cache_writer.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include "absl/strings/str_cat.h"
#include "datasets/cache/cache_layout.h"
#include "datasets/cache/crc32.h"
#include "datasets/cache/scene_codec.h"
#include "datasets/cache/scene_record.h"
#include "datasets/cache/wire.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::cache {
namespace {

absl::Status IoError(const std::string& path, const std::string& what) {
  return absl::InternalError(
      absl::StrCat("cache '", path, "': ", what, ": ", std::strerror(errno)));
}

}  // namespace

SceneCacheWriter::SceneCacheWriter(std::string path, CacheHeader header, std::FILE* file)
    : path_(std::move(path)),
      tmp_path_(absl::StrCat(path_, ".tmp")),
      header_(std::move(header)),
      file_(file) {}

SceneCacheWriter::~SceneCacheWriter() { Abandon(); }

void SceneCacheWriter::Abandon() {
  if (file_ == nullptr) return;
  std::fclose(file_);
  file_ = nullptr;
  std::remove(tmp_path_.c_str());
  failed_ = true;
}

absl::StatusOr<std::unique_ptr<SceneCacheWriter>> SceneCacheWriter::Create(const std::string& path,
                                                                           CacheHeader header) {
  header.format_version = kCacheFormatVersion;
  header.num_scenes = 0;
  header.dropped.clear();
  const std::string tmp_path = absl::StrCat(path, ".tmp");
  std::FILE* file = std::fopen(tmp_path.c_str(), "wb");
  if (file == nullptr) return IoError(path, absl::StrCat("cannot create '", tmp_path, "'"));
  std::unique_ptr<SceneCacheWriter> writer(new SceneCacheWriter(path, std::move(header), file));
  const std::string header_bytes = EncodeCacheHeader(writer->header_);
  std::string leading;
  WireWriter out(&leading);
  out.PutBytes(kCacheMagic);
  out.PutFixed32(kCacheFormatVersion);
  out.PutFixed32(static_cast<uint32_t>(header_bytes.size()));
  out.PutBytes(header_bytes);
  out.PutFixed32(Crc32(header_bytes));
  TRAJBENCH_RETURN_IF_ERROR(writer->Write(leading, "header"));
  return writer;
}

absl::Status SceneCacheWriter::CheckOpen() const {
  if (file_ == nullptr || failed_) {
    return absl::FailedPreconditionError(
        absl::StrCat("cache '", path_, "': writer is finished or failed"));
  }
  return absl::OkStatus();
}

absl::Status SceneCacheWriter::Write(const std::string& bytes, const char* what) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    const absl::Status status =
        IoError(path_, absl::StrCat("writing ", what, " at offset ", offset_));
    Abandon();
    return status;
  }
  offset_ += bytes.size();
  return absl::OkStatus();
}

absl::Status SceneCacheWriter::Append(const scene::Scene& scene) {
  TRAJBENCH_RETURN_IF_ERROR(CheckOpen());
  const int64_t index = header_.num_scenes;
  if (absl::Status status = scene::ValidateScene(scene); !status.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("cache '", path_, "' scene ", index, ": ", std::string(status.message())));
  }
  if (absl::Status status = CheckEncodable(scene); !status.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("cache '", path_, "' scene ", index, ": ", std::string(status.message())));
  }
  if (scene_ids_.contains(scene.input.scene_id)) {
    return absl::InvalidArgumentError(absl::StrCat("cache '", path_, "' scene ", index,
                                                   ": scene id '", scene.input.scene_id,
                                                   "' is already in the cache"));
  }
  const std::string record = EncodeScene(scene);
  TRAJBENCH_ASSIGN_OR_RETURN(const RecordPrefix prefix, ParseRecordPrefix(record, path_));
  const uint64_t record_offset = offset_;
  TRAJBENCH_RETURN_IF_ERROR(Write(record, "scene record"));
  WireWriter entry(&index_entries_);
  entry.PutString(scene.input.scene_id);
  entry.PutVarint(record_offset);
  entry.PutVarint(prefix.input_size);
  entry.PutVarint(prefix.truth_size);
  scene_ids_.insert(scene.input.scene_id);
  ++header_.num_scenes;
  return absl::OkStatus();
}

absl::Status SceneCacheWriter::Finish(const std::map<std::string, int64_t>& dropped) {
  TRAJBENCH_RETURN_IF_ERROR(CheckOpen());
  header_.dropped = dropped;
  std::string index;
  WireWriter out(&index);
  out.PutVarint(static_cast<uint64_t>(header_.num_scenes));
  out.PutVarint(dropped.size());
  for (const auto& [reason, count] : dropped) {
    out.PutString(reason);
    out.PutSignedVarint(count);
  }
  out.PutBytes(index_entries_);
  std::string footer;
  WireWriter footer_out(&footer);
  footer_out.PutFixed64(offset_);
  footer_out.PutFixed64(index.size());
  footer_out.PutFixed32(Crc32(index));
  footer_out.PutBytes(kFooterMagic);
  TRAJBENCH_RETURN_IF_ERROR(Write(index, "index"));
  TRAJBENCH_RETURN_IF_ERROR(Write(footer, "footer"));
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) {
    const absl::Status status = IoError(path_, "flushing");
    Abandon();
    return status;
  }
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) {
    const absl::Status status = IoError(path_, "closing");
    std::remove(tmp_path_.c_str());
    failed_ = true;
    return status;
  }
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    const absl::Status status = IoError(path_, absl::StrCat("renaming '", tmp_path_, "'"));
    std::remove(tmp_path_.c_str());
    failed_ = true;
    return status;
  }
  return absl::OkStatus();
}

}  // namespace trajbench::cache
