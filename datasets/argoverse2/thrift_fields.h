// Typed reads of one Thrift struct field's value: each checks the field's wire type, reads the
// value and names `context` (the field's path) in any error.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_THRIFT_FIELDS_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_THRIFT_FIELDS_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "datasets/argoverse2/thrift_compact.h"

namespace trajbench::argoverse2 {

absl::StatusOr<bool> ReadBoolField(CompactDecoder& decoder, const FieldHeader& field,
                                   const std::string& context);
absl::StatusOr<int8_t> ReadI8Field(CompactDecoder& decoder, const FieldHeader& field,
                                   const std::string& context);
absl::StatusOr<int32_t> ReadI32Field(CompactDecoder& decoder, const FieldHeader& field,
                                     const std::string& context);
absl::StatusOr<int64_t> ReadI64Field(CompactDecoder& decoder, const FieldHeader& field,
                                     const std::string& context);
absl::StatusOr<std::string> ReadStringField(CompactDecoder& decoder, const FieldHeader& field,
                                            const std::string& context);

// Bit `id` for a field id in 0..63, else 0: for the `seen` masks of CheckRequiredFields.
uint64_t FieldBit(int16_t id);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_THRIFT_FIELDS_H_
