// Receiving a SubmitPlugin upload and keeping the library on disk.
//
// ReceivePluginUpload reads the stream: the first message must be the header (validated by
// ValidateSubmitHeader); the chunks that follow must add up to exactly header.size_bytes (reading
// stops at the first chunk past it) and hash to header.sha256. Every violation is
// INVALID_ARGUMENT naming the field ("chunk", "header.sha256", ...).
//
// StorePluginFile writes the bytes to `<data_dir>/plugins/<sha256>.so` through a temporary file
// in the same directory, fsync and rename, so that the final name only ever holds a whole
// library; it returns the final path.
#ifndef TRAJBENCH_SERVER_RPC_PLUGIN_UPLOAD_H_
#define TRAJBENCH_SERVER_RPC_PLUGIN_UPLOAD_H_

#include <grpcpp/grpcpp.h>
#include <grpcpp/support/sync_stream.h>

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::rpc {

struct PluginUpload {
  trajbench::v1::SubmitPluginHeader header;
  std::string bytes;
};

absl::StatusOr<PluginUpload> ReceivePluginUpload(
    grpc::ServerReader<trajbench::v1::SubmitPluginRequest>& reader, int64_t max_plugin_bytes);

absl::StatusOr<std::string> StorePluginFile(const std::string& data_dir, const std::string& sha256,
                                            const std::string& bytes);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_PLUGIN_UPLOAD_H_
