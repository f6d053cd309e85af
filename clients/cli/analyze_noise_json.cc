#include "clients/cli/analyze_noise_json.h"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace trajbench::cli {
namespace {

// A field and whether it must be >= 0.
struct Field {
  double* value;
  bool non_negative;
};

absl::Status ReadFields(const nlohmann::json& block, const std::string& block_name,
                        const std::map<std::string, Field>& fields) {
  if (!block.is_object()) {
    return absl::InvalidArgumentError(
        absl::StrCat("noise JSON: ", block_name, " must be an object"));
  }
  for (const auto& [key, value] : block.items()) {
    const auto field = fields.find(key);
    if (field == fields.end()) {
      return absl::InvalidArgumentError(
          absl::StrCat("noise JSON: unknown field ", block_name, ".", key));
    }
    if (!value.is_number()) {
      return absl::InvalidArgumentError(
          absl::StrCat("noise JSON: ", block_name, ".", key, " must be a number"));
    }
    const double number = value.get<double>();
    if (field->second.non_negative && number < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("noise JSON: ", block_name, ".", key, " is ", number, "; must be >= 0"));
    }
    *field->second.value = number;
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<synthetic::SyntheticNoise> ParseNoiseJson(
    const std::string& text_or_path, const synthetic::SyntheticNoise& defaults) {
  std::string text = text_or_path;
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] != '{') {
    std::ifstream in(text_or_path);
    if (!in)
      return absl::NotFoundError(absl::StrCat("noise JSON file ", text_or_path, " not found"));
    std::stringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
  const nlohmann::json parsed = nlohmann::json::parse(text, nullptr, false);
  if (parsed.is_discarded() || !parsed.is_object()) {
    return absl::InvalidArgumentError("noise JSON does not parse as an object");
  }
  synthetic::SyntheticNoise noise = defaults;
  for (const auto& [key, value] : parsed.items()) {
    absl::Status status;
    if (key == "ego") {
      status = ReadFields(value, "ego",
                          {{"sigma_diag", {&noise.ego.sigma_diag, true}},
                           {"sigma_cov", {&noise.ego.sigma_cov, false}}});
    } else if (key == "non_ego") {
      status = ReadFields(value, "non_ego",
                          {{"sigma_psi", {&noise.non_ego.sigma_psi, true}},
                           {"b0", {&noise.non_ego.b0, true}},
                           {"b1", {&noise.non_ego.b1, true}},
                           {"b2", {&noise.non_ego.b2, true}},
                           {"sigma_c", {&noise.non_ego.sigma_c, true}}});
    } else {
      status = absl::InvalidArgumentError(absl::StrCat("noise JSON: unknown block ", key));
    }
    if (!status.ok()) return status;
  }
  const double ego_variance = noise.ego.sigma_diag * noise.ego.sigma_diag;
  if (std::abs(noise.ego.sigma_cov) > ego_variance) {
    return absl::InvalidArgumentError(absl::StrCat(
        "noise JSON: ego.sigma_cov ", noise.ego.sigma_cov, " exceeds ego.sigma_diag^2 = ",
        ego_variance, " (the covariance would not be positive semi-definite)"));
  }
  return noise;
}

}  // namespace trajbench::cli
