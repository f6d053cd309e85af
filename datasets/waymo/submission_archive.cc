#include "datasets/waymo/submission_archive.h"

#include <archive.h>
#include <archive_entry.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include "absl/strings/str_cat.h"

namespace trajbench::waymo {
namespace {

// Bytes requested from libarchive per read call.
constexpr uint64_t kReadChunkBytes = uint64_t{1} << 20;

std::string_view BaseName(std::string_view path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string_view::npos ? path : path.substr(slash + 1);
}

bool AllDigits(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) != 0;
  });
}

std::string ArchiveError(struct archive* handle) {
  const char* message = archive_error_string(handle);
  return message != nullptr ? std::string(message) : std::string("unknown libarchive error");
}

}  // namespace

bool IsSubmissionShardName(std::string_view path) {
  const std::string_view name = BaseName(path);
  if (name.starts_with("._")) return false;
  constexpr std::string_view kExtension = ".binproto";
  if (name.ends_with(kExtension)) return name.size() > kExtension.size();
  const size_t extension = name.rfind(".binproto-");
  if (extension == std::string_view::npos || extension == 0) return false;
  const std::string_view numbering = name.substr(extension + kExtension.size() + 1);
  const size_t of = numbering.find("-of-");
  return of != std::string_view::npos && AllDigits(numbering.substr(0, of)) &&
         AllDigits(numbering.substr(of + 4));
}

bool IsSubmissionArchiveName(std::string_view path) {
  for (const std::string_view extension :
       {".tar", ".tar.gz", ".tgz", ".tar.bz2", ".tar.xz", ".tar.zst"}) {
    if (path.ends_with(extension)) return true;
  }
  return false;
}

void SubmissionArchiveReader::ArchiveFree::operator()(struct archive* handle) const {
  archive_read_free(handle);
}

absl::StatusOr<SubmissionArchiveReader> SubmissionArchiveReader::Open(std::string path,
                                                                      uint64_t max_entry_bytes) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    if (!std::filesystem::exists(path, error)) {
      return absl::NotFoundError(absl::StrCat(path, ": submission archive does not exist"));
    }
    return absl::InvalidArgumentError(absl::StrCat(path, ": submission archive is not a file"));
  }
  std::unique_ptr<struct archive, ArchiveFree> handle(archive_read_new());
  if (handle == nullptr) {
    return absl::ResourceExhaustedError(absl::StrCat(path, ": cannot allocate an archive reader"));
  }
  archive_read_support_filter_all(handle.get());
  archive_read_support_format_tar(handle.get());
  if (archive_read_open_filename(handle.get(), path.c_str(), kReadChunkBytes) != ARCHIVE_OK) {
    return absl::DataLossError(
        absl::StrCat(path, ": cannot open as an archive: ", ArchiveError(handle.get())));
  }
  return SubmissionArchiveReader(std::move(path), std::move(handle), max_entry_bytes);
}

absl::StatusOr<bool> SubmissionArchiveReader::Next(SubmissionArchiveEntry* entry) {
  if (!error_.ok()) return error_;
  absl::StatusOr<bool> result = ReadNextShard(entry);
  if (!result.ok()) error_ = result.status();
  return result;
}

absl::StatusOr<bool> SubmissionArchiveReader::ReadNextShard(SubmissionArchiveEntry* entry) {
  while (true) {
    struct archive_entry* header = nullptr;
    const int result = archive_read_next_header(handle_.get(), &header);
    if (result == ARCHIVE_EOF) return false;
    if (result != ARCHIVE_OK && result != ARCHIVE_WARN) {
      return absl::DataLossError(
          absl::StrCat(path_, ": damaged archive: ", ArchiveError(handle_.get())));
    }
    const char* pathname = archive_entry_pathname(header);
    const std::string name = pathname != nullptr ? std::string(pathname) : std::string();
    if (archive_entry_filetype(header) != AE_IFREG || !IsSubmissionShardName(name)) continue;
    const int64_t declared_size =
        archive_entry_size_is_set(header) != 0 ? archive_entry_size(header) : -1;
    entry->name = name;
    if (absl::Status status = ReadEntryData(name, declared_size, &entry->bytes); !status.ok()) {
      return status;
    }
    return true;
  }
}

absl::Status SubmissionArchiveReader::ReadEntryData(const std::string& name, int64_t declared_size,
                                                    std::string* bytes) {
  const std::string where = absl::StrCat(path_, ": entry '", name, "'");
  if (declared_size >= 0 && static_cast<uint64_t>(declared_size) > max_entry_bytes_) {
    return absl::ResourceExhaustedError(absl::StrCat(
        where, ": ", declared_size, " bytes exceed the limit of ", max_entry_bytes_, " bytes"));
  }
  bytes->clear();
  // The header's size is not trusted for more than a modest first reservation.
  constexpr uint64_t kMaxInitialReserve = uint64_t{64} << 20;
  if (declared_size > 0) {
    bytes->reserve(static_cast<size_t>(
        std::min<uint64_t>(static_cast<uint64_t>(declared_size), kMaxInitialReserve)));
  }
  uint64_t total = 0;
  while (true) {
    // One byte past the limit is requested so that an entry of unknown size that is too large is
    // noticed.
    const uint64_t left = max_entry_bytes_ - total;
    const uint64_t chunk = left < kReadChunkBytes ? left + 1 : kReadChunkBytes;
    bytes->resize(static_cast<size_t>(total + chunk));
    const la_ssize_t read = archive_read_data(handle_.get(), bytes->data() + total, chunk);
    if (read < 0) {
      bytes->clear();
      return absl::DataLossError(absl::StrCat(where, ": damaged data after ", total,
                                              " bytes: ", ArchiveError(handle_.get())));
    }
    total += static_cast<uint64_t>(read);
    bytes->resize(static_cast<size_t>(total));
    if (total > max_entry_bytes_) {
      bytes->clear();
      return absl::ResourceExhaustedError(
          absl::StrCat(where, ": more than the limit of ", max_entry_bytes_, " bytes"));
    }
    if (read == 0) return absl::OkStatus();
  }
}

}  // namespace trajbench::waymo
