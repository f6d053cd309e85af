// The observation-noise parameters in the JSON names of `trajbench analyze noise --json`, read
// for `trajbench synth --noise`: {"ego": {"sigma_diag", "sigma_cov"}, "non_ego": {"sigma_psi",
// "b0", "b1", "b2", "sigma_c"}}. Every field is optional and overrides `defaults`; the text is
// inline JSON or, when it does not start with '{', the path of a JSON file. Errors name the
// field (unknown fields and non-numbers are errors, so typos do not pass silently). Every value
// but ego.sigma_cov must be >= 0, and |sigma_cov| <= sigma_diag^2 after the merge with the
// defaults (a positive semi-definite ego covariance; zero noise is allowed).
#ifndef TRAJBENCH_CLIENTS_CLI_ANALYZE_NOISE_JSON_H_
#define TRAJBENCH_CLIENTS_CLI_ANALYZE_NOISE_JSON_H_

#include <string>

#include "absl/status/statusor.h"
#include "datasets/synthetic/synthetic_noise.h"

namespace trajbench::cli {

absl::StatusOr<synthetic::SyntheticNoise> ParseNoiseJson(const std::string& text_or_path,
                                                         const synthetic::SyntheticNoise& defaults);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_ANALYZE_NOISE_JSON_H_
