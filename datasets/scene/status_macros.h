// Early-return helpers for absl::Status / absl::StatusOr, shared by the data layer.
//
// TRAJBENCH_RETURN_IF_ERROR(expr): evaluates `expr` (a Status) and returns it when not ok.
// TRAJBENCH_ASSIGN_OR_RETURN(lhs, expr): evaluates `expr` (a StatusOr<T>), returns its status when
// not ok, else move-assigns the value to `lhs` (which may be a declaration such as `auto x`).
#ifndef TRAJBENCH_DATASETS_SCENE_STATUS_MACROS_H_
#define TRAJBENCH_DATASETS_SCENE_STATUS_MACROS_H_

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#define TRAJBENCH_RETURN_IF_ERROR(expr)                                     \
  do {                                                                      \
    if (::absl::Status trajbench_status = (expr); !trajbench_status.ok()) { \
      return trajbench_status;                                              \
    }                                                                       \
  } while (false)

#define TRAJBENCH_CONCAT_INNER(a, b) a##b
#define TRAJBENCH_CONCAT(a, b) TRAJBENCH_CONCAT_INNER(a, b)

#define TRAJBENCH_ASSIGN_OR_RETURN(lhs, expr) \
  TRAJBENCH_ASSIGN_OR_RETURN_IMPL(TRAJBENCH_CONCAT(trajbench_statusor_, __LINE__), lhs, expr)

#define TRAJBENCH_ASSIGN_OR_RETURN_IMPL(statusor, lhs, expr) \
  auto statusor = (expr);                                    \
  if (!statusor.ok()) return statusor.status();              \
  lhs = std::move(statusor).value()

#endif  // TRAJBENCH_DATASETS_SCENE_STATUS_MACROS_H_
