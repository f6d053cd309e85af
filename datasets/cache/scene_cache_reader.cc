#include "datasets/cache/scene_cache_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>
#include <utility>

#include "absl/strings/str_cat.h"
#include "datasets/cache/cache_layout.h"
#include "datasets/cache/crc32.h"
#include "datasets/cache/scene_codec.h"
#include "datasets/cache/scene_record.h"
#include "datasets/cache/wire.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::cache {

SceneCacheReader::~SceneCacheReader() { ::close(fd_); }

absl::StatusOr<std::unique_ptr<SceneCacheReader>> SceneCacheReader::Open(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    return absl::NotFoundError(
        absl::StrCat("cache '", path, "': cannot open: ", std::strerror(errno)));
  }
  std::unique_ptr<SceneCacheReader> reader(new SceneCacheReader(path, fd));
  struct stat info;
  if (::fstat(fd, &info) != 0) {
    return absl::InternalError(
        absl::StrCat("cache '", path, "': cannot stat: ", std::strerror(errno)));
  }
  const uint64_t file_size = static_cast<uint64_t>(info.st_size);
  if (file_size < kLeadingFixedSize + 4 + kFooterSize) {
    return absl::DataLossError(
        absl::StrCat("cache '", path, "': ", file_size, " bytes, too short for a scene cache"));
  }
  TRAJBENCH_RETURN_IF_ERROR(reader->LoadLeading(file_size));
  TRAJBENCH_RETURN_IF_ERROR(reader->LoadIndex(file_size));
  return reader;
}

absl::Status SceneCacheReader::ReadAt(uint64_t offset, size_t size, std::string* out,
                                      const char* what) const {
  out->resize(size);
  size_t done = 0;
  while (done < size) {
    const ssize_t n =
        ::pread(fd_, out->data() + done, size - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      return absl::InternalError(absl::StrCat("cache '", path_, "': reading ", what, " at offset ",
                                              offset, ": ", std::strerror(errno)));
    }
    if (n == 0) {
      return absl::DataLossError(absl::StrCat("cache '", path_, "': ", what, " at offset ", offset,
                                              " is truncated (", done, " of ", size, " bytes)"));
    }
    done += static_cast<size_t>(n);
  }
  return absl::OkStatus();
}

absl::Status SceneCacheReader::LoadLeading(uint64_t file_size) {
  std::string fixed;
  TRAJBENCH_RETURN_IF_ERROR(ReadAt(0, kLeadingFixedSize, &fixed, "leading block"));
  if (std::string_view(fixed).substr(0, kCacheMagic.size()) != kCacheMagic) {
    return absl::DataLossError(absl::StrCat("cache '", path_, "': bad magic (not a scene cache)"));
  }
  WireReader in(std::string_view(fixed).substr(kCacheMagic.size()),
                absl::StrCat("cache '", path_, "' leading block"));
  TRAJBENCH_ASSIGN_OR_RETURN(const uint32_t version, in.ReadFixed32("format version"));
  if (version != kCacheFormatVersion) {
    return absl::FailedPreconditionError(absl::StrCat("cache '", path_, "': format version ",
                                                      version, ", this reader reads version ",
                                                      kCacheFormatVersion));
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const uint32_t header_size, in.ReadFixed32("header size"));
  if (header_size > kMaxHeaderBytes ||
      kLeadingFixedSize + header_size + 4 + kFooterSize > file_size) {
    return absl::DataLossError(absl::StrCat("cache '", path_, "': header size ", header_size,
                                            " does not fit a file of ", file_size, " bytes"));
  }
  std::string header;
  TRAJBENCH_RETURN_IF_ERROR(ReadAt(kLeadingFixedSize, header_size + 4, &header, "header"));
  WireReader crc_in(std::string_view(header).substr(header_size),
                    absl::StrCat("cache '", path_, "' header"));
  TRAJBENCH_ASSIGN_OR_RETURN(const uint32_t crc, crc_in.ReadFixed32("header crc"));
  header.resize(header_size);
  if (Crc32(header) != crc) {
    return absl::DataLossError(absl::StrCat("cache '", path_, "': header checksum mismatch"));
  }
  TRAJBENCH_ASSIGN_OR_RETURN(header_,
                             DecodeCacheHeader(header, absl::StrCat("cache '", path_, "' header")));
  header_.format_version = version;
  records_begin_ = kLeadingFixedSize + header_size + 4;
  return absl::OkStatus();
}

absl::Status SceneCacheReader::LoadIndex(uint64_t file_size) {
  const uint64_t footer_offset = file_size - kFooterSize;
  std::string footer;
  TRAJBENCH_RETURN_IF_ERROR(ReadAt(footer_offset, kFooterSize, &footer, "footer"));
  if (std::string_view(footer).substr(kFooterSize - kFooterMagic.size()) != kFooterMagic) {
    return absl::DataLossError(
        absl::StrCat("cache '", path_, "': bad footer magic (truncated or unfinished cache)"));
  }
  WireReader footer_in(footer, absl::StrCat("cache '", path_, "' footer"));
  TRAJBENCH_ASSIGN_OR_RETURN(const uint64_t index_offset, footer_in.ReadFixed64("index offset"));
  TRAJBENCH_ASSIGN_OR_RETURN(const uint64_t index_size, footer_in.ReadFixed64("index size"));
  TRAJBENCH_ASSIGN_OR_RETURN(const uint32_t index_crc, footer_in.ReadFixed32("index crc"));
  if (index_offset < records_begin_ || index_offset > footer_offset ||
      index_size != footer_offset - index_offset) {
    return absl::DataLossError(
        absl::StrCat("cache '", path_, "': index at offset ", index_offset, " of ", index_size,
                     " bytes does not end at the footer (offset ", footer_offset, ")"));
  }
  std::string index;
  TRAJBENCH_RETURN_IF_ERROR(ReadAt(index_offset, static_cast<size_t>(index_size), &index, "index"));
  if (Crc32(index) != index_crc) {
    return absl::DataLossError(absl::StrCat("cache '", path_, "': index checksum mismatch"));
  }
  WireReader in(index, absl::StrCat("cache '", path_, "' index"));
  // Every entry takes at least 4 bytes (id length, offset, two sizes).
  TRAJBENCH_ASSIGN_OR_RETURN(const size_t num_scenes,
                             in.ReadCount(in.remaining() / 4, "scene count"));
  TRAJBENCH_ASSIGN_OR_RETURN(const size_t num_reasons,
                             in.ReadCount(in.remaining() / 2, "drop reason count"));
  for (size_t r = 0; r < num_reasons; ++r) {
    TRAJBENCH_ASSIGN_OR_RETURN(std::string reason, in.ReadString(kMaxIdBytes, "drop reason"));
    TRAJBENCH_ASSIGN_OR_RETURN(const int64_t count, in.ReadSignedVarint("drop count"));
    header_.dropped[std::move(reason)] = count;
  }
  entries_.resize(num_scenes);
  uint64_t expected_offset = records_begin_;
  for (size_t i = 0; i < num_scenes; ++i) {
    Entry& entry = entries_[i];
    TRAJBENCH_ASSIGN_OR_RETURN(entry.id, in.ReadString(kMaxIdBytes, "scene id"));
    TRAJBENCH_ASSIGN_OR_RETURN(entry.offset, in.ReadVarint("record offset"));
    TRAJBENCH_ASSIGN_OR_RETURN(const size_t input_size,
                               in.ReadCount(std::numeric_limits<uint32_t>::max(), "input size"));
    TRAJBENCH_ASSIGN_OR_RETURN(const size_t truth_size,
                               in.ReadCount(std::numeric_limits<uint32_t>::max(), "truth size"));
    entry.input_size = static_cast<uint32_t>(input_size);
    entry.truth_size = static_cast<uint32_t>(truth_size);
    const uint64_t record_size = kRecordPrefixSize + uint64_t{entry.input_size} + entry.truth_size;
    if (entry.offset != expected_offset || record_size > index_offset - entry.offset) {
      return absl::DataLossError(absl::StrCat(
          "cache '", path_, "' index entry ", i, " (scene '", entry.id, "'): record at offset ",
          entry.offset, " of ", record_size, " bytes is out of range (expected offset ",
          expected_offset, ", records end at ", index_offset, ")"));
    }
    expected_offset = entry.offset + record_size;
  }
  if (expected_offset != index_offset) {
    return absl::DataLossError(absl::StrCat("cache '", path_, "': records end at offset ",
                                            expected_offset, ", the index starts at ",
                                            index_offset));
  }
  TRAJBENCH_RETURN_IF_ERROR(in.ExpectEnd());
  header_.num_scenes = static_cast<int64_t>(num_scenes);
  return absl::OkStatus();
}

absl::StatusOr<std::string> SceneCacheReader::Where(int64_t i) const {
  if (i < 0 || i >= size()) {
    return absl::OutOfRangeError(
        absl::StrCat("cache '", path_, "': scene index ", i, " outside [0, ", size(), ")"));
  }
  return absl::StrCat("cache '", path_, "' scene ", i, " ('", scene_id(i), "')");
}

absl::StatusOr<std::string> SceneCacheReader::ReadRecord(int64_t i, uint64_t payload_size,
                                                         const std::string& where) const {
  const Entry& entry = entries_[static_cast<size_t>(i)];
  std::string bytes;
  TRAJBENCH_RETURN_IF_ERROR(ReadAt(
      entry.offset, static_cast<size_t>(kRecordPrefixSize + payload_size), &bytes, "scene record"));
  TRAJBENCH_ASSIGN_OR_RETURN(const RecordPrefix prefix, ParseRecordPrefix(bytes, where));
  if (prefix.input_size != entry.input_size || prefix.truth_size != entry.truth_size) {
    return absl::DataLossError(absl::StrCat(where, ": record sizes (", prefix.input_size, ", ",
                                            prefix.truth_size, ") differ from the index (",
                                            entry.input_size, ", ", entry.truth_size, ")"));
  }
  return bytes;
}

absl::StatusOr<scene::Scene> SceneCacheReader::Read(int64_t i) const {
  TRAJBENCH_ASSIGN_OR_RETURN(const std::string where, Where(i));
  const Entry& entry = entries_[static_cast<size_t>(i)];
  TRAJBENCH_ASSIGN_OR_RETURN(const std::string bytes,
                             ReadRecord(i, uint64_t{entry.input_size} + entry.truth_size, where));
  return DecodeScene(bytes, where);
}

absl::StatusOr<scene::SceneInput> SceneCacheReader::ReadInput(int64_t i) const {
  TRAJBENCH_ASSIGN_OR_RETURN(const std::string where, Where(i));
  TRAJBENCH_ASSIGN_OR_RETURN(const std::string bytes,
                             ReadRecord(i, entries_[static_cast<size_t>(i)].input_size, where));
  return DecodeSceneInputOfRecord(bytes, where);
}

}  // namespace trajbench::cache
