// How the client commands reach a trajbench server: an insecure channel (the server listens on
// loopback unless told otherwise) with the service's message size limit, the bearer token on
// write calls, and a one-line text for a failed call ("UNAUTHENTICATED: unknown token").
#ifndef TRAJBENCH_CLIENTS_CLI_SERVER_CHANNEL_H_
#define TRAJBENCH_CLIENTS_CLI_SERVER_CHANNEL_H_

#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>

namespace trajbench::cli {

inline constexpr int kMaxMessageBytes = 64 << 20;

std::shared_ptr<grpc::Channel> OpenServerChannel(const std::string& address);
void AddBearerToken(grpc::ClientContext& context, const std::string& token);
std::string GrpcStatusText(const grpc::Status& status);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_SERVER_CHANNEL_H_
