#include "clients/cli/plugin_upload.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/sha256.h"

namespace trajbench::cli {

absl::StatusOr<PluginFile> ReadPluginFile(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) {
    return absl::NotFoundError(absl::StrCat("plugin library ", path, ": no such file"));
  }
  if (!std::filesystem::is_regular_file(status)) {
    return absl::InvalidArgumentError(absl::StrCat("plugin library ", path, ": not a file"));
  }
  std::ifstream input(path, std::ios::binary);
  if (!input) return absl::NotFoundError(absl::StrCat("plugin library ", path, ": cannot open"));
  PluginFile file;
  file.bytes.assign(std::istreambuf_iterator<char>(input), std::istreambuf_iterator<char>());
  if (input.bad()) {
    return absl::DataLossError(absl::StrCat("plugin library ", path, ": read error"));
  }
  if (file.bytes.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("plugin library ", path, ": empty file"));
  }
  file.file_name = std::filesystem::path(path).filename().string();
  file.sha256 = argoverse2::Sha256Hex(file.bytes);
  return file;
}

v1::SubmitPluginHeader UploadHeader(v1::SubmitPluginHeader header, const PluginFile& file) {
  header.set_file_name(file.file_name);
  header.set_size_bytes(static_cast<int64_t>(file.bytes.size()));
  header.set_sha256(file.sha256);
  return header;
}

absl::Status StreamUpload(const v1::SubmitPluginHeader& header, const PluginFile& file,
                          const std::function<bool(const v1::SubmitPluginRequest&)>& write,
                          int64_t chunk_bytes) {
  if (chunk_bytes < 1) {
    return absl::InvalidArgumentError(absl::StrCat("chunk size ", chunk_bytes, ": must be >= 1"));
  }
  v1::SubmitPluginRequest request;
  *request.mutable_header() = header;
  if (!write(request)) return absl::UnavailableError("upload: the stream broke at the header");
  const size_t step = static_cast<size_t>(chunk_bytes);
  for (size_t offset = 0; offset < file.bytes.size(); offset += step) {
    const size_t length = std::min(step, file.bytes.size() - offset);
    request.set_chunk(file.bytes.substr(offset, length));
    if (!write(request)) {
      return absl::UnavailableError(
          absl::StrCat("upload: the stream broke at byte ", offset, " of ", file.bytes.size()));
    }
  }
  return absl::OkStatus();
}

}  // namespace trajbench::cli
