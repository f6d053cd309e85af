#include "datasets/waymo/bounded_file.h"

#include <cerrno>
#include <cstdio>
#include <memory>
#include <system_error>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace trajbench::waymo {
namespace {

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

absl::Status ErrnoError(int error, const std::string& path, const char* action) {
  const std::string what =
      absl::StrCat(path, ": cannot ", action, ": ", std::generic_category().message(error));
  switch (error) {
    case ENOENT:
      return absl::NotFoundError(what);
    case EACCES:
    case EPERM:
      return absl::PermissionDeniedError(what);
    default:
      return absl::UnavailableError(what);
  }
}

}  // namespace

absl::StatusOr<std::string> ReadBoundedFile(const std::string& path, uint64_t max_bytes) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (file == nullptr) return ErrnoError(errno, path, "open");
  if (std::fseek(file.get(), 0, SEEK_END) != 0) return ErrnoError(errno, path, "seek");
  const long size = std::ftell(file.get());
  if (size < 0) return ErrnoError(errno, path, "tell the size");
  if (static_cast<uint64_t>(size) > max_bytes) {
    return absl::ResourceExhaustedError(
        absl::StrCat(path, ": ", size, " bytes exceed the limit of ", max_bytes, " bytes"));
  }
  if (std::fseek(file.get(), 0, SEEK_SET) != 0) return ErrnoError(errno, path, "seek");
  std::string bytes(static_cast<size_t>(size), '\0');
  if (size > 0 && std::fread(bytes.data(), 1, bytes.size(), file.get()) != bytes.size()) {
    return absl::DataLossError(absl::StrCat(path, ": short read of ", size, " bytes"));
  }
  return bytes;
}

}  // namespace trajbench::waymo
