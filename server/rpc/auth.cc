#include "server/rpc/auth.h"

#include <string>
#include <string_view>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"

namespace trajbench::rpc {

grpc::Status AuthenticateCall(const grpc::ServerContext& context, store::Store& store,
                              store::TokenInfo& token) {
  const auto& metadata = context.client_metadata();
  const auto header = metadata.find("authorization");
  if (header == metadata.end()) {
    return grpc::Status(grpc::StatusCode::UNAUTHENTICATED,
                        "missing metadata 'authorization: Bearer <token>'");
  }
  const std::string header_value(header->second.data(), header->second.size());
  const absl::string_view scheme = "Bearer ";
  absl::string_view value = header_value;
  if (!absl::StartsWithIgnoreCase(value, scheme)) {
    return grpc::Status(grpc::StatusCode::UNAUTHENTICATED,
                        "metadata 'authorization' is not 'Bearer <token>'");
  }
  value.remove_prefix(scheme.size());
  value = absl::StripAsciiWhitespace(value);
  if (value.empty()) {
    return grpc::Status(grpc::StatusCode::UNAUTHENTICATED,
                        "metadata 'authorization' holds an empty token");
  }
  absl::StatusOr<store::TokenInfo> found =
      store.Authenticate(std::string_view(value.data(), value.size()));
  if (!found.ok()) {
    switch (found.status().code()) {
      case absl::StatusCode::kNotFound:
        return grpc::Status(grpc::StatusCode::UNAUTHENTICATED, "unknown token");
      case absl::StatusCode::kPermissionDenied:
        return grpc::Status(grpc::StatusCode::PERMISSION_DENIED, "the token was revoked");
      default:
        return grpc::Status(grpc::StatusCode::INTERNAL,
                            absl::StrCat("authentication failed: ", found.status().message()));
    }
  }
  if (found->revoked) {
    return grpc::Status(grpc::StatusCode::PERMISSION_DENIED, "the token was revoked");
  }
  token = *found;
  return grpc::Status::OK;
}

}  // namespace trajbench::rpc
