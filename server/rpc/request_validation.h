// Checks of every field of the service's requests before a handler acts on them: string sizes,
// counts and ranges, JSON objects, hex digests, enumerations. Each returns InvalidArgument whose
// message names the field and what was expected ("header.sha256: 63 hex digits, 64 expected").
// Whether a named suite exists is the caller's check (the configuration decides).
#ifndef TRAJBENCH_SERVER_RPC_REQUEST_VALIDATION_H_
#define TRAJBENCH_SERVER_RPC_REQUEST_VALIDATION_H_

#include <cstdint>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "trajbench/v1/service.pb.h"

namespace trajbench::rpc {

inline constexpr size_t kMaxNameBytes = 256;            // suite, user, name, file name ...
inline constexpr size_t kMaxConfigJsonBytes = 1 << 20;  // plugin configuration
inline constexpr size_t kMaxMetadataJsonBytes = 64 << 10;
inline constexpr int kMaxPageLimit = 1000;
inline constexpr int kDefaultPageLimit = 50;

// `value` at most `max_bytes` long; `required`: not empty either.
absl::Status ValidateName(std::string_view field, std::string_view value, bool required,
                          size_t max_bytes = kMaxNameBytes);
// Empty, or a JSON object of at most `max_bytes`.
absl::Status ValidateJsonObject(std::string_view field, std::string_view value, size_t max_bytes);
// 64 hexadecimal digits.
absl::Status ValidateSha256Hex(std::string_view field, std::string_view value);
// 0 <= limit <= kMaxPageLimit and offset >= 0.
absl::Status ValidatePage(std::string_view limit_field, int limit, std::string_view offset_field,
                          int offset);

absl::Status ValidateSubmitHeader(const trajbench::v1::SubmitPluginHeader& header,
                                  int64_t max_plugin_bytes);
absl::Status ValidateListSubmissions(const trajbench::v1::ListSubmissionsRequest& request);
absl::Status ValidateGetSubmission(const trajbench::v1::GetSubmissionRequest& request);
// The metric and order strings are parsed against the suite by the service.
absl::Status ValidateGetLeaderboard(const trajbench::v1::GetLeaderboardRequest& request);
absl::Status ValidateWatchSubmission(const trajbench::v1::WatchSubmissionRequest& request);

// 0 -> kDefaultPageLimit, else the (validated) limit.
int EffectivePageLimit(int limit);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_REQUEST_VALIDATION_H_
