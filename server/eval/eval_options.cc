#include "server/eval/eval_options.h"

#include "absl/strings/str_cat.h"

namespace trajbench::eval {

absl::StatusOr<FailurePolicy> ParseFailurePolicy(std::string_view name) {
  if (name == "fail") return FailurePolicy::kFail;
  if (name == "count") return FailurePolicy::kCountFailed;
  return absl::InvalidArgumentError(
      absl::StrCat("unknown failure policy '", std::string(name), "' (fail or count)"));
}

std::string FailurePolicyName(FailurePolicy policy) {
  return policy == FailurePolicy::kFail ? "fail" : "count";
}

absl::StatusOr<SubsetKind> ParseSubsetKind(std::string_view name) {
  if (name == "all") return SubsetKind::kAll;
  if (name == "r20p") return SubsetKind::kR20P;
  if (name == "c500") return SubsetKind::kC500;
  return absl::InvalidArgumentError(
      absl::StrCat("unknown subset '", std::string(name), "' (all, r20p or c500)"));
}

std::string SubsetKindName(SubsetKind subset) {
  switch (subset) {
    case SubsetKind::kAll:
      return "all";
    case SubsetKind::kR20P:
      return "r20p";
    case SubsetKind::kC500:
      return "c500";
  }
  return "all";
}

}  // namespace trajbench::eval
