// Bearer-token authentication of write calls: the metadata `authorization: Bearer <token>`.
// Missing or malformed header, or unknown token -> UNAUTHENTICATED; revoked token ->
// PERMISSION_DENIED; store failure -> INTERNAL. The message never echoes the token.
#ifndef TRAJBENCH_SERVER_RPC_AUTH_H_
#define TRAJBENCH_SERVER_RPC_AUTH_H_

#include <grpcpp/grpcpp.h>

#include "server/store/store.h"

namespace trajbench::rpc {

// On success fills `token` and returns OK.
grpc::Status AuthenticateCall(const grpc::ServerContext& context, store::Store& store,
                              store::TokenInfo& token);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_AUTH_H_
