#include "server/rpc/request_validation.h"

#include <nlohmann/json.hpp>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/rpc/proto_enums.h"

namespace trajbench::rpc {
namespace {

absl::Status Invalid(std::string_view field, const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat(std::string(field), ": ", what));
}

}  // namespace

absl::Status ValidateName(std::string_view field, std::string_view value, bool required,
                          size_t max_bytes) {
  if (required && value.empty()) return Invalid(field, "empty, a value is required");
  if (value.size() > max_bytes) {
    return Invalid(field, absl::StrCat(value.size(), " bytes, at most ", max_bytes, " allowed"));
  }
  for (const char c : value) {
    if (c == '\0') return Invalid(field, "holds a NUL byte");
  }
  return absl::OkStatus();
}

absl::Status ValidateJsonObject(std::string_view field, std::string_view value, size_t max_bytes) {
  if (value.empty()) return absl::OkStatus();
  if (value.size() > max_bytes) {
    return Invalid(field, absl::StrCat(value.size(), " bytes, at most ", max_bytes, " allowed"));
  }
  const nlohmann::json parsed = nlohmann::json::parse(value, nullptr, false);
  if (parsed.is_discarded()) return Invalid(field, "not valid JSON");
  if (!parsed.is_object()) return Invalid(field, "a JSON object expected");
  return absl::OkStatus();
}

absl::Status ValidateSha256Hex(std::string_view field, std::string_view value) {
  for (const char c : value) {
    if (!absl::ascii_isxdigit(static_cast<unsigned char>(c))) {
      return Invalid(field, "holds a character that is not a hexadecimal digit");
    }
  }
  if (value.size() != 64) {
    return Invalid(field, absl::StrCat(value.size(), " hex digits, 64 expected"));
  }
  return absl::OkStatus();
}

absl::Status ValidatePage(std::string_view limit_field, int limit, std::string_view offset_field,
                          int offset) {
  if (limit < 0 || limit > kMaxPageLimit) {
    return Invalid(limit_field, absl::StrCat(limit, " is outside [0, ", kMaxPageLimit, "]"));
  }
  // Bounded so that ranks (offset + position) stay far from the int32 range.
  constexpr int kMaxOffset = 100'000'000;
  if (offset < 0 || offset > kMaxOffset) {
    return Invalid(offset_field, absl::StrCat(offset, " is outside [0, ", kMaxOffset, "]"));
  }
  return absl::OkStatus();
}

absl::Status ValidateSubmitHeader(const trajbench::v1::SubmitPluginHeader& header,
                                  int64_t max_plugin_bytes) {
  TRAJBENCH_RETURN_IF_ERROR(ValidateName("header.suite", header.suite(), true));
  TRAJBENCH_RETURN_IF_ERROR(ValidateName("header.trained_on", header.trained_on(), false));
  TRAJBENCH_RETURN_IF_ERROR(ValidateName("header.file_name", header.file_name(), false));
  TRAJBENCH_RETURN_IF_ERROR(
      ValidateJsonObject("header.config_json", header.config_json(), kMaxConfigJsonBytes));
  TRAJBENCH_RETURN_IF_ERROR(
      ValidateJsonObject("header.metadata_json", header.metadata_json(), kMaxMetadataJsonBytes));
  if (header.size_bytes() <= 0) {
    return Invalid("header.size_bytes", absl::StrCat(header.size_bytes(), ", at least 1 expected"));
  }
  if (header.size_bytes() > max_plugin_bytes) {
    return Invalid("header.size_bytes", absl::StrCat(header.size_bytes(), " bytes, at most ",
                                                     max_plugin_bytes, " allowed"));
  }
  return ValidateSha256Hex("header.sha256", header.sha256());
}

absl::Status ValidateListSubmissions(const trajbench::v1::ListSubmissionsRequest& request) {
  TRAJBENCH_RETURN_IF_ERROR(ValidateName("suite", request.suite(), false));
  TRAJBENCH_RETURN_IF_ERROR(ValidateName("user", request.user(), false));
  if (request.status() != trajbench::v1::SUBMISSION_STATUS_UNSPECIFIED &&
      !FromProtoStatus(request.status()).has_value()) {
    return Invalid("status", absl::StrCat(request.status(), " is not a submission status"));
  }
  return ValidatePage("limit", request.limit(), "offset", request.offset());
}

absl::Status ValidateGetSubmission(const trajbench::v1::GetSubmissionRequest& request) {
  if (request.id() <= 0) return Invalid("id", absl::StrCat(request.id(), ", at least 1 expected"));
  if (request.scene_limit() < 0) {
    return Invalid("scene_limit", absl::StrCat(request.scene_limit(), " is negative"));
  }
  if (request.scene_offset() < 0) {
    return Invalid("scene_offset", absl::StrCat(request.scene_offset(), " is negative"));
  }
  return absl::OkStatus();
}

absl::Status ValidateGetLeaderboard(const trajbench::v1::GetLeaderboardRequest& request) {
  TRAJBENCH_RETURN_IF_ERROR(ValidateName("suite", request.suite(), true));
  TRAJBENCH_RETURN_IF_ERROR(ValidateName("metric", request.metric(), false));
  if (!request.order().empty() && request.order() != "asc" && request.order() != "desc") {
    return Invalid("order", absl::StrCat("'", request.order(), "', 'asc' or 'desc' expected"));
  }
  return ValidatePage("limit", request.limit(), "offset", request.offset());
}

absl::Status ValidateWatchSubmission(const trajbench::v1::WatchSubmissionRequest& request) {
  if (request.id() <= 0) return Invalid("id", absl::StrCat(request.id(), ", at least 1 expected"));
  return absl::OkStatus();
}

int EffectivePageLimit(int limit) { return limit == 0 ? kDefaultPageLimit : limit; }

}  // namespace trajbench::rpc
