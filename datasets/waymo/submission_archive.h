// Streams the shards of a WO challenge submission (Sim Agents or motion) out of an archive (the
// .tar.gz the challenge uploads), entry by entry, without unpacking anything to disk.
//
// SubmissionArchiveReader owns one open archive (tar, optionally compressed by any filter that
// libarchive detects: gzip, bzip2, xz, zstd, ...). Next() returns true and fills `*entry` with the
// name and the bytes of the next regular entry whose base name is a shard name
// (IsSubmissionShardName), false at the end of the archive, or an error; every other entry
// (directories, READMEs, macOS "._" resource forks) is skipped without being read. At most
// `max_entry_bytes` bytes of an entry are held: a larger entry is ResourceExhausted naming the
// archive and the entry (its declared size is checked before anything is allocated, and the bytes
// read are counted when no size is declared). Malformed content (a corrupt compression stream, a
// damaged tar header, a truncated entry) is DataLoss naming the archive (and the entry when one is
// being read); a missing file carries NotFound. After an error the reader is stuck: every later
// Next() returns the same error. Not thread-safe; movable, not copyable.
#ifndef TRAJBENCH_DATASETS_WAYMO_SUBMISSION_ARCHIVE_H_
#define TRAJBENCH_DATASETS_WAYMO_SUBMISSION_ARCHIVE_H_

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/waymo/sim_agents_submission.h"

struct archive;

namespace trajbench::waymo {

// Whether the base name of `path` is a submission shard: "*.binproto" or
// "*.binproto-NNNNN-of-NNNNN" (any number of digits), and not a "._" resource fork.
bool IsSubmissionShardName(std::string_view path);

// Whether `path` names an archive by its extension: .tar, .tar.gz, .tgz, .tar.bz2, .tar.xz,
// .tar.zst.
bool IsSubmissionArchiveName(std::string_view path);

struct SubmissionArchiveEntry {
  std::string name;  // the path inside the archive
  std::string bytes;
};

class SubmissionArchiveReader {
 public:
  static absl::StatusOr<SubmissionArchiveReader> Open(
      std::string path, uint64_t max_entry_bytes = kMaxSubmissionFileBytes);

  absl::StatusOr<bool> Next(SubmissionArchiveEntry* entry);

  const std::string& path() const { return path_; }

 private:
  struct ArchiveFree {
    void operator()(struct archive* handle) const;
  };

  SubmissionArchiveReader(std::string path, std::unique_ptr<struct archive, ArchiveFree> handle,
                          uint64_t max_entry_bytes)
      : path_(std::move(path)), handle_(std::move(handle)), max_entry_bytes_(max_entry_bytes) {}

  absl::StatusOr<bool> ReadNextShard(SubmissionArchiveEntry* entry);
  absl::Status ReadEntryData(const std::string& name, int64_t declared_size, std::string* bytes);

  std::string path_;
  std::unique_ptr<struct archive, ArchiveFree> handle_;
  uint64_t max_entry_bytes_ = 0;
  absl::Status error_;
};

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_DATASETS_WAYMO_SUBMISSION_ARCHIVE_H_
