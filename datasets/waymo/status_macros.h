// Early-return helpers for absl::Status / absl::StatusOr, private to datasets/waymo.
//
// WAYMO_RETURN_IF_ERROR(expr): evaluates `expr` (a Status) and returns it when not ok.
// WAYMO_ASSIGN_OR_RETURN(lhs, expr): evaluates `expr` (a StatusOr<T>), returns its status when not
// ok, else move-assigns the value to `lhs` (which may be a declaration such as `auto x`).
#ifndef TRAJBENCH_DATASETS_WAYMO_STATUS_MACROS_H_
#define TRAJBENCH_DATASETS_WAYMO_STATUS_MACROS_H_

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#define WAYMO_RETURN_IF_ERROR(expr)                                 \
  do {                                                              \
    if (::absl::Status waymo_status = (expr); !waymo_status.ok()) { \
      return waymo_status;                                          \
    }                                                               \
  } while (false)

#define WAYMO_CONCAT_INNER(a, b) a##b
#define WAYMO_CONCAT(a, b) WAYMO_CONCAT_INNER(a, b)

#define WAYMO_ASSIGN_OR_RETURN(lhs, expr) \
  WAYMO_ASSIGN_OR_RETURN_IMPL(WAYMO_CONCAT(waymo_statusor_, __LINE__), lhs, expr)

#define WAYMO_ASSIGN_OR_RETURN_IMPL(statusor, lhs, expr) \
  auto statusor = (expr);                                \
  if (!statusor.ok()) return statusor.status();          \
  lhs = std::move(statusor).value()

#endif  // TRAJBENCH_DATASETS_WAYMO_STATUS_MACROS_H_
