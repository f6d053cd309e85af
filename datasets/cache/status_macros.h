// Early-return helpers for absl::Status / absl::StatusOr, private to datasets/cache.
//
// CACHE_RETURN_IF_ERROR(expr): evaluates `expr` (a Status) and returns it when not ok.
// CACHE_ASSIGN_OR_RETURN(lhs, expr): evaluates `expr` (a StatusOr<T>), returns its status when not
// ok, else move-assigns the value to `lhs` (which may be a declaration such as `auto x`).
#ifndef TRAJBENCH_DATASETS_CACHE_STATUS_MACROS_H_
#define TRAJBENCH_DATASETS_CACHE_STATUS_MACROS_H_

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#define CACHE_RETURN_IF_ERROR(expr)                                 \
  do {                                                              \
    if (::absl::Status cache_status = (expr); !cache_status.ok()) { \
      return cache_status;                                          \
    }                                                               \
  } while (false)

#define CACHE_CONCAT_INNER(a, b) a##b
#define CACHE_CONCAT(a, b) CACHE_CONCAT_INNER(a, b)

#define CACHE_ASSIGN_OR_RETURN(lhs, expr) \
  CACHE_ASSIGN_OR_RETURN_IMPL(CACHE_CONCAT(cache_statusor_, __LINE__), lhs, expr)

#define CACHE_ASSIGN_OR_RETURN_IMPL(statusor, lhs, expr) \
  auto statusor = (expr);                                \
  if (!statusor.ok()) return statusor.status();          \
  lhs = std::move(statusor).value()

#endif  // TRAJBENCH_DATASETS_CACHE_STATUS_MACROS_H_
