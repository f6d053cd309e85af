// The store's enumerations as the service's proto enumerations, and back. (The task's mapping is
// the wire layer's: wire::EncodeTask / DecodeTask in server/wire/scene_codec.h.)
#ifndef TRAJBENCH_SERVER_RPC_PROTO_ENUMS_H_
#define TRAJBENCH_SERVER_RPC_PROTO_ENUMS_H_

#include <optional>

#include "server/store/store.h"
#include "trajbench/v1/results.pb.h"

namespace trajbench::rpc {

trajbench::v1::SubmissionStatus ToProtoStatus(store::SubmissionStatus status);
// None for SUBMISSION_STATUS_UNSPECIFIED and values outside the enumeration.
std::optional<store::SubmissionStatus> FromProtoStatus(int status);
trajbench::v1::SubmissionKind ToProtoKind(store::SubmissionKind kind);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_PROTO_ENUMS_H_
