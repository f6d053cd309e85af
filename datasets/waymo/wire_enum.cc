#include "datasets/waymo/wire_enum.h"

namespace trajbench::waymo {

int32_t WireEnumValue(const google::protobuf::Message& message, int field_number, bool has_field,
                      int32_t field_value) {
  if (has_field) return field_value;
  const google::protobuf::UnknownFieldSet& unknown =
      message.GetReflection()->GetUnknownFields(message);
  int32_t value = 0;
  for (int i = 0; i < unknown.field_count(); ++i) {
    const google::protobuf::UnknownField& field = unknown.field(i);
    if (field.number() == field_number &&
        field.type() == google::protobuf::UnknownField::TYPE_VARINT) {
      value = static_cast<int32_t>(static_cast<int64_t>(field.varint()));
    }
  }
  return value;
}

}  // namespace trajbench::waymo
