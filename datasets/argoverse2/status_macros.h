// Early-return helpers for absl::Status / absl::StatusOr, private to datasets/argoverse2.
//
// ARGOVERSE2_RETURN_IF_ERROR(expr): evaluates `expr` (a Status) and returns it when not ok.
// ARGOVERSE2_ASSIGN_OR_RETURN(lhs, expr): evaluates `expr` (a StatusOr<T>), returns its status when
// not ok, else move-assigns the value to `lhs` (which may be a declaration such as `auto x`).
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_STATUS_MACROS_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_STATUS_MACROS_H_

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#define ARGOVERSE2_RETURN_IF_ERROR(expr)                                      \
  do {                                                                        \
    if (::absl::Status argoverse2_status = (expr); !argoverse2_status.ok()) { \
      return argoverse2_status;                                               \
    }                                                                         \
  } while (false)

#define ARGOVERSE2_CONCAT_INNER(a, b) a##b
#define ARGOVERSE2_CONCAT(a, b) ARGOVERSE2_CONCAT_INNER(a, b)

#define ARGOVERSE2_ASSIGN_OR_RETURN(lhs, expr) \
  ARGOVERSE2_ASSIGN_OR_RETURN_IMPL(ARGOVERSE2_CONCAT(argoverse2_statusor_, __LINE__), lhs, expr)

#define ARGOVERSE2_ASSIGN_OR_RETURN_IMPL(statusor, lhs, expr) \
  auto statusor = (expr);                                     \
  if (!statusor.ok()) return statusor.status();               \
  lhs = std::move(statusor).value()

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_STATUS_MACROS_H_
