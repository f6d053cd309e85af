#include "server/rpc/plugin_upload.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/sha256.h"
#include "datasets/scene/status_macros.h"
#include "server/rpc/request_validation.h"

namespace trajbench::rpc {
namespace {

std::string Errno(const std::string& what, const std::string& path) {
  return absl::StrCat(what, " ", path, ": ", std::strerror(errno));
}

// A file name no other upload in this process or another uses.
std::string TemporaryName(const std::string& sha256) {
  static std::atomic<uint64_t> counter{0};
  return absl::StrCat(".", sha256, ".", ::getpid(), ".", counter.fetch_add(1), ".tmp");
}

absl::Status WriteAll(int fd, const std::string& bytes, const std::string& path) {
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return absl::InternalError(Errno("writing", path));
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) return absl::InternalError(Errno("fsync of", path));
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<PluginUpload> ReceivePluginUpload(
    grpc::ServerReader<trajbench::v1::SubmitPluginRequest>& reader, int64_t max_plugin_bytes) {
  trajbench::v1::SubmitPluginRequest message;
  if (!reader.Read(&message)) {
    return absl::InvalidArgumentError("header: the stream ended before the header");
  }
  if (message.part_case() != trajbench::v1::SubmitPluginRequest::kHeader) {
    return absl::InvalidArgumentError("header: the first message must be the header");
  }
  PluginUpload upload;
  upload.header = message.header();
  TRAJBENCH_RETURN_IF_ERROR(ValidateSubmitHeader(upload.header, max_plugin_bytes));
  const auto announced = static_cast<size_t>(upload.header.size_bytes());
  upload.bytes.reserve(announced);
  while (reader.Read(&message)) {
    if (message.part_case() != trajbench::v1::SubmitPluginRequest::kChunk) {
      return absl::InvalidArgumentError("header: a second header after the first");
    }
    if (message.chunk().size() > announced - upload.bytes.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat("chunk: more bytes than header.size_bytes announced (", announced, ")"));
    }
    upload.bytes.append(message.chunk());
  }
  if (upload.bytes.size() != announced) {
    return absl::InvalidArgumentError(absl::StrCat("chunk: ", upload.bytes.size(),
                                                   " bytes received, header.size_bytes announced ",
                                                   announced));
  }
  const std::string digest = argoverse2::Sha256Hex(upload.bytes);
  if (digest != absl::AsciiStrToLower(upload.header.sha256())) {
    return absl::InvalidArgumentError(absl::StrCat("header.sha256: ", upload.header.sha256(),
                                                   " announced, the bytes received hash to ",
                                                   digest));
  }
  upload.header.set_sha256(digest);
  return upload;
}

absl::StatusOr<std::string> StorePluginFile(const std::string& data_dir, const std::string& sha256,
                                            const std::string& bytes) {
  const std::filesystem::path directory = std::filesystem::path(data_dir) / "plugins";
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("creating ", directory.string(), ": ", error.message()));
  }
  const std::string final_path = (directory / absl::StrCat(sha256, ".so")).string();
  const std::string temporary = (directory / TemporaryName(sha256)).string();
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return absl::InternalError(Errno("creating", temporary));
  const absl::Status written = WriteAll(fd, bytes, temporary);
  ::close(fd);
  if (!written.ok() || ::rename(temporary.c_str(), final_path.c_str()) != 0) {
    const absl::Status status =
        written.ok() ? absl::InternalError(Errno("renaming to", final_path)) : written;
    ::unlink(temporary.c_str());
    return status;
  }
  const int directory_fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (directory_fd >= 0) {
    ::fsync(directory_fd);
    ::close(directory_fd);
  }
  return final_path;
}

}  // namespace trajbench::rpc
