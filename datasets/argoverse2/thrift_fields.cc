#include "datasets/argoverse2/thrift_fields.h"

#include "datasets/argoverse2/thrift_struct.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {

absl::StatusOr<bool> ReadBoolField(CompactDecoder& decoder, const FieldHeader& field,
                                   const std::string& context) {
  TRAJBENCH_RETURN_IF_ERROR(
      CheckFieldType(field, CompactType::kBoolTrue, decoder.offset(), context));
  return field.bool_value;
}

absl::StatusOr<int8_t> ReadI8Field(CompactDecoder& decoder, const FieldHeader& field,
                                   const std::string& context) {
  TRAJBENCH_RETURN_IF_ERROR(CheckFieldType(field, CompactType::kI8, decoder.offset(), context));
  absl::StatusOr<int8_t> value = decoder.ReadI8();
  if (!value.ok()) return WithContext(value.status(), context);
  return *value;
}

absl::StatusOr<int32_t> ReadI32Field(CompactDecoder& decoder, const FieldHeader& field,
                                     const std::string& context) {
  TRAJBENCH_RETURN_IF_ERROR(CheckFieldType(field, CompactType::kI32, decoder.offset(), context));
  absl::StatusOr<int32_t> value = decoder.ReadI32();
  if (!value.ok()) return WithContext(value.status(), context);
  return *value;
}

absl::StatusOr<int64_t> ReadI64Field(CompactDecoder& decoder, const FieldHeader& field,
                                     const std::string& context) {
  TRAJBENCH_RETURN_IF_ERROR(CheckFieldType(field, CompactType::kI64, decoder.offset(), context));
  absl::StatusOr<int64_t> value = decoder.ReadI64();
  if (!value.ok()) return WithContext(value.status(), context);
  return *value;
}

absl::StatusOr<std::string> ReadStringField(CompactDecoder& decoder, const FieldHeader& field,
                                            const std::string& context) {
  TRAJBENCH_RETURN_IF_ERROR(CheckFieldType(field, CompactType::kBinary, decoder.offset(), context));
  absl::StatusOr<std::string> value = decoder.ReadString();
  if (!value.ok()) return WithContext(value.status(), context);
  return *std::move(value);
}

uint64_t FieldBit(int16_t id) { return id >= 0 && id < 64 ? uint64_t{1} << id : 0; }

}  // namespace trajbench::argoverse2
