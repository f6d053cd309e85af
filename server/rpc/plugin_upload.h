// Receiving a SubmitPlugin upload and keeping the library on disk.
//
// ReadPluginHeader reads the first message of the stream, which must be the header, and
// validates it (ValidateSubmitHeader).
//
// ReceivePluginFile reads the chunks that follow the header into a private temporary file in
// `<data_dir>/plugins/` (created exclusively, mode 0600), hashing them as they arrive; nothing is
// held in memory beyond one chunk. The chunks must add up to exactly header.size_bytes (reading
// stops at the first chunk past it) and hash to header.sha256. The checked file is fsync'ed and
// renamed to `<data_dir>/plugins/<sha256>.so` (mode 0644), so that the final name only ever holds
// a whole library, and the final path is returned. On every failure the temporary file is
// removed. Violations are INVALID_ARGUMENT naming the field ("chunk", "header.sha256", ...); a
// file that cannot be written is INTERNAL naming it.
#ifndef TRAJBENCH_SERVER_RPC_PLUGIN_UPLOAD_H_
#define TRAJBENCH_SERVER_RPC_PLUGIN_UPLOAD_H_

#include <grpcpp/grpcpp.h>
#include <grpcpp/support/sync_stream.h>

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::rpc {

using PluginUploadReader = grpc::ServerReaderInterface<trajbench::v1::SubmitPluginRequest>;

absl::StatusOr<trajbench::v1::SubmitPluginHeader> ReadPluginHeader(PluginUploadReader& reader,
                                                                   int64_t max_plugin_bytes);

absl::StatusOr<std::string> ReceivePluginFile(PluginUploadReader& reader,
                                              const trajbench::v1::SubmitPluginHeader& header,
                                              const std::string& data_dir);

// The final path of the library with this (lower-case) sha256.
std::string PluginFilePath(const std::string& data_dir, const std::string& sha256);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_PLUGIN_UPLOAD_H_
