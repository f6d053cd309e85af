// The `submit` command's upload of a plugin library: the file read whole (the server limits the
// size), its sha256 computed locally, and the SubmitPlugin request stream — first the header,
// then the bytes in chunks of at most kUploadChunkBytes.
#ifndef TRAJBENCH_CLIENTS_CLI_PLUGIN_UPLOAD_H_
#define TRAJBENCH_CLIENTS_CLI_PLUGIN_UPLOAD_H_

#include <cstdint>
#include <functional>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "trajbench/v1/service.pb.h"

namespace trajbench::cli {

inline constexpr int64_t kUploadChunkBytes = int64_t{1} << 20;

struct PluginFile {
  std::string file_name;  // the path's last component
  std::string bytes;
  std::string sha256;  // 64 lower-case hex digits of `bytes`
};

// Reads the library at `path`; NotFound / InvalidArgument (not a regular file, empty) name it.
absl::StatusOr<PluginFile> ReadPluginFile(const std::string& path);

// `header` completed with the file's name, size and sha256.
v1::SubmitPluginHeader UploadHeader(v1::SubmitPluginHeader header, const PluginFile& file);

// Passes the header message and then the chunk messages to `write`, stopping with Unavailable
// when `write` returns false (the stream broke). `chunk_bytes` must be >= 1.
absl::Status StreamUpload(const v1::SubmitPluginHeader& header, const PluginFile& file,
                          const std::function<bool(const v1::SubmitPluginRequest&)>& write,
                          int64_t chunk_bytes = kUploadChunkBytes);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_PLUGIN_UPLOAD_H_
