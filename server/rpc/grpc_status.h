// absl::Status <-> grpc::Status: the same code and message (the canonical codes share numbers).
#ifndef TRAJBENCH_SERVER_RPC_GRPC_STATUS_H_
#define TRAJBENCH_SERVER_RPC_GRPC_STATUS_H_

#include <grpcpp/grpcpp.h>

#include "absl/status/status.h"

namespace trajbench::rpc {

grpc::Status ToGrpcStatus(const absl::Status& status);
absl::Status FromGrpcStatus(const grpc::Status& status);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_GRPC_STATUS_H_
