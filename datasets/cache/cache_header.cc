#include "datasets/cache/cache_header.h"

#include <limits>

#include "absl/strings/str_cat.h"
#include "datasets/cache/wire.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::cache {
namespace {

constexpr size_t kMaxFieldBytes = 1 << 16;

}  // namespace

std::string EncodeCacheHeader(const CacheHeader& header) {
  std::string bytes;
  WireWriter out(&bytes);
  out.PutString(header.protocol);
  out.PutString(header.task);
  out.PutU8(static_cast<uint8_t>(header.source));
  out.PutString(header.split);
  out.PutSignedVarint(header.num_history_steps);
  out.PutSignedVarint(header.horizon_steps);
  out.PutString(header.created_by);
  return bytes;
}

absl::StatusOr<CacheHeader> DecodeCacheHeader(std::string_view bytes, const std::string& where) {
  WireReader in(bytes, where);
  CacheHeader header;
  TRAJBENCH_ASSIGN_OR_RETURN(header.protocol, in.ReadString(kMaxFieldBytes, "protocol"));
  TRAJBENCH_ASSIGN_OR_RETURN(header.task, in.ReadString(kMaxFieldBytes, "task"));
  TRAJBENCH_ASSIGN_OR_RETURN(const uint8_t source, in.ReadU8("source"));
  if (source > static_cast<uint8_t>(scene::DatasetId::kWaymo)) {
    return in.Error("source", absl::StrCat("unknown dataset ", static_cast<int>(source)));
  }
  header.source = static_cast<scene::DatasetId>(source);
  TRAJBENCH_ASSIGN_OR_RETURN(header.split, in.ReadString(kMaxFieldBytes, "split"));
  constexpr int64_t kMin = std::numeric_limits<int32_t>::min();
  constexpr int64_t kMax = std::numeric_limits<int32_t>::max();
  TRAJBENCH_ASSIGN_OR_RETURN(const int64_t history,
                             in.ReadSignedInRange(kMin, kMax, "num_history_steps"));
  TRAJBENCH_ASSIGN_OR_RETURN(const int64_t horizon,
                             in.ReadSignedInRange(kMin, kMax, "horizon_steps"));
  header.num_history_steps = static_cast<int32_t>(history);
  header.horizon_steps = static_cast<int32_t>(horizon);
  TRAJBENCH_ASSIGN_OR_RETURN(header.created_by, in.ReadString(kMaxFieldBytes, "created_by"));
  TRAJBENCH_RETURN_IF_ERROR(in.ExpectEnd());
  return header;
}

}  // namespace trajbench::cache
