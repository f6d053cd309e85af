// Lossless access to proto2 enum fields of the WO messages.
//
// A proto2 parser stores an enum value outside the declared list as an unknown varint field, not
// in the field itself. WireEnumValue reads the value as it was on the wire: the field when it is
// set, else the last varint with that field number among the unknown fields, else 0 (the default
// of every WO enum). SetWireEnumValue writes `value` into the field when `is_valid(value)`, else
// as an unknown varint with the field number, so that serializing gives the original wire value.
#ifndef TRAJBENCH_DATASETS_WAYMO_WIRE_ENUM_H_
#define TRAJBENCH_DATASETS_WAYMO_WIRE_ENUM_H_

#include <google/protobuf/message.h>
#include <google/protobuf/unknown_field_set.h>

#include <cstdint>

namespace trajbench::waymo {

// `has_field` and `field_value` are the generated has_x() / x() of field `field_number`.
int32_t WireEnumValue(const google::protobuf::Message& message, int field_number, bool has_field,
                      int32_t field_value);

// Stores `value` in field `field_number` of `message`: through `set_field(value)` when
// `is_valid(value)`, else as an unknown varint field.
template <typename Message, typename IsValid, typename SetField>
void SetWireEnumValue(Message* message, int field_number, int32_t value, IsValid is_valid,
                      SetField set_field) {
  if (is_valid(value)) {
    set_field(value);
    return;
  }
  message->mutable_unknown_fields()->AddVarint(field_number,
                                               static_cast<uint64_t>(static_cast<int64_t>(value)));
}

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_DATASETS_WAYMO_WIRE_ENUM_H_
