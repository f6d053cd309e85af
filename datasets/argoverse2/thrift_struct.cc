#include "datasets/argoverse2/thrift_struct.h"

namespace trajbench::argoverse2 {
namespace {

bool IsBool(CompactType type) {
  return type == CompactType::kBoolTrue || type == CompactType::kBoolFalse;
}

}  // namespace

absl::Status WithContext(const absl::Status& status, const std::string& context) {
  if (status.ok()) return status;
  return absl::Status(status.code(), absl::StrCat(context, ": ", status.message()));
}

absl::Status CheckFieldType(const FieldHeader& field, CompactType expected, uint64_t offset,
                            const std::string& context) {
  if (field.type == expected || (IsBool(field.type) && IsBool(expected))) {
    return absl::OkStatus();
  }
  return absl::DataLossError(absl::StrCat(context, ": offset ", offset, ": field ", field.id,
                                          " has thrift type ", static_cast<int>(field.type),
                                          ", expected ", static_cast<int>(expected)));
}

absl::Status CheckRequiredFields(uint64_t seen, uint64_t required, uint64_t offset,
                                 const std::string& context) {
  const uint64_t missing = required & ~seen;
  if (missing == 0) return absl::OkStatus();
  int first_missing = 0;
  while (((missing >> first_missing) & 1) == 0) ++first_missing;
  return absl::DataLossError(absl::StrCat(context, ": struct ending before offset ", offset,
                                          " lacks required field ", first_missing));
}

}  // namespace trajbench::argoverse2
