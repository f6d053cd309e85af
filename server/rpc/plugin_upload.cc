#include "server/rpc/plugin_upload.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <system_error>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/sha256.h"
#include "datasets/scene/status_macros.h"
#include "server/rpc/request_validation.h"

namespace trajbench::rpc {
namespace {

using trajbench::v1::SubmitPluginHeader;
using trajbench::v1::SubmitPluginRequest;

std::string Errno(const std::string& what, const std::string& path) {
  return absl::StrCat(what, " ", path, ": ", std::strerror(errno));
}

std::filesystem::path PluginDirectory(const std::string& data_dir) {
  return std::filesystem::path(data_dir) / "plugins";
}

// A file name no other upload in this process or another uses.
std::string TemporaryName(const std::string& sha256) {
  static std::atomic<uint64_t> counter{0};
  return absl::StrCat(".", sha256, ".", ::getpid(), ".", counter.fetch_add(1), ".tmp");
}

absl::Status WriteAll(int fd, std::string_view bytes, const std::string& path) {
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return absl::InternalError(Errno("writing", path));
    }
    written += static_cast<size_t>(n);
  }
  return absl::OkStatus();
}

// A temporary file in the plugin directory, open for writing; unlinked when destroyed unless it
// was published under its final name.
class TemporaryPluginFile {
 public:
  static absl::StatusOr<TemporaryPluginFile> Create(const std::string& data_dir,
                                                    const std::string& sha256) {
    const std::filesystem::path directory = PluginDirectory(data_dir);
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error) {
      return absl::InternalError(
          absl::StrCat("creating ", directory.string(), ": ", error.message()));
    }
    TemporaryPluginFile file;
    file.directory_ = directory.string();
    file.path_ = (directory / TemporaryName(sha256)).string();
    file.fd_ = ::open(file.path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (file.fd_ < 0) return absl::InternalError(Errno("creating", file.path_));
    return file;
  }

  TemporaryPluginFile(TemporaryPluginFile&& other) noexcept
      : directory_(std::move(other.directory_)), path_(std::move(other.path_)), fd_(other.fd_) {
    other.fd_ = -1;
    other.path_.clear();
  }
  TemporaryPluginFile& operator=(TemporaryPluginFile&&) = delete;
  ~TemporaryPluginFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!path_.empty()) ::unlink(path_.c_str());
  }

  absl::Status Append(std::string_view bytes) { return WriteAll(fd_, bytes, path_); }

  // fsync, mode 0644, rename to `final_path` and fsync of the directory.
  absl::Status Publish(const std::string& final_path) {
    if (::fsync(fd_) != 0) return absl::InternalError(Errno("fsync of", path_));
    if (::fchmod(fd_, 0644) != 0) return absl::InternalError(Errno("chmod of", path_));
    ::close(fd_);
    fd_ = -1;
    if (::rename(path_.c_str(), final_path.c_str()) != 0) {
      return absl::InternalError(Errno("renaming to", final_path));
    }
    path_.clear();
    const int directory_fd = ::open(directory_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (directory_fd >= 0) {
      ::fsync(directory_fd);
      ::close(directory_fd);
    }
    return absl::OkStatus();
  }

 private:
  TemporaryPluginFile() = default;

  std::string directory_;
  std::string path_;
  int fd_ = -1;
};

absl::Status CheckDigest(const SubmitPluginHeader& header, const std::string& digest) {
  if (digest != absl::AsciiStrToLower(header.sha256())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "header.sha256: ", header.sha256(), " announced, the bytes received hash to ", digest));
  }
  return absl::OkStatus();
}

absl::Status CheckReceivedSize(size_t received, size_t announced) {
  if (received != announced) {
    return absl::InvalidArgumentError(absl::StrCat(
        "chunk: ", received, " bytes received, header.size_bytes announced ", announced));
  }
  return absl::OkStatus();
}

// Reads the chunks after the header, handing each to `take` once it is known to fit.
template <typename Take>
absl::Status ReadChunks(PluginUploadReader& reader, size_t announced, size_t& received,
                        Take&& take) {
  SubmitPluginRequest message;
  while (reader.Read(&message)) {
    if (message.part_case() != SubmitPluginRequest::kChunk) {
      return absl::InvalidArgumentError("header: a second header after the first");
    }
    if (message.chunk().size() > announced - received) {
      return absl::InvalidArgumentError(
          absl::StrCat("chunk: more bytes than header.size_bytes announced (", announced, ")"));
    }
    TRAJBENCH_RETURN_IF_ERROR(take(message.chunk()));
    received += message.chunk().size();
  }
  return CheckReceivedSize(received, announced);
}

}  // namespace

absl::StatusOr<SubmitPluginHeader> ReadPluginHeader(PluginUploadReader& reader,
                                                    int64_t max_plugin_bytes) {
  SubmitPluginRequest message;
  if (!reader.Read(&message)) {
    return absl::InvalidArgumentError("header: the stream ended before the header");
  }
  if (message.part_case() != SubmitPluginRequest::kHeader) {
    return absl::InvalidArgumentError("header: the first message must be the header");
  }
  TRAJBENCH_RETURN_IF_ERROR(ValidateSubmitHeader(message.header(), max_plugin_bytes));
  SubmitPluginHeader header = message.header();
  header.set_sha256(absl::AsciiStrToLower(header.sha256()));
  return header;
}

std::string PluginFilePath(const std::string& data_dir, const std::string& sha256) {
  return (PluginDirectory(data_dir) / absl::StrCat(sha256, ".so")).string();
}

absl::StatusOr<std::string> ReceivePluginFile(PluginUploadReader& reader,
                                              const SubmitPluginHeader& header,
                                              const std::string& data_dir) {
  const std::string sha256 = absl::AsciiStrToLower(header.sha256());
  TRAJBENCH_ASSIGN_OR_RETURN(TemporaryPluginFile file,
                             TemporaryPluginFile::Create(data_dir, sha256));
  argoverse2::Sha256Hasher hasher;
  size_t received = 0;
  TRAJBENCH_RETURN_IF_ERROR(ReadChunks(reader, static_cast<size_t>(header.size_bytes()), received,
                                       [&](std::string_view chunk) {
                                         hasher.Update(chunk);
                                         return file.Append(chunk);
                                       }));
  TRAJBENCH_RETURN_IF_ERROR(CheckDigest(header, hasher.FinishHex()));
  const std::string final_path = PluginFilePath(data_dir, sha256);
  TRAJBENCH_RETURN_IF_ERROR(file.Publish(final_path));
  return final_path;
}

}  // namespace trajbench::rpc
