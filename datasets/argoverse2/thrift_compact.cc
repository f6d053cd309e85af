#include "datasets/argoverse2/thrift_compact.h"

#include <limits>

#include "absl/strings/str_cat.h"

namespace trajbench::argoverse2 {

CompactDecoder::CompactDecoder(ByteReader& bytes, int max_depth)
    : bytes_(bytes), max_depth_(max_depth) {}

absl::Status CompactDecoder::Error(uint64_t at, const std::string& what) const {
  return absl::DataLossError(absl::StrCat("offset ", at, ": thrift: ", what));
}

absl::Status CompactDecoder::EnterNesting() {
  if (depth_ >= max_depth_) {
    return Error(offset(), absl::StrCat("nesting deeper than ", max_depth_));
  }
  ++depth_;
  return absl::OkStatus();
}

absl::StatusOr<CompactType> CompactDecoder::ToType(uint8_t nibble, uint64_t at) const {
  if (nibble > static_cast<uint8_t>(CompactType::kStruct)) {
    return Error(at, absl::StrCat("invalid type id ", nibble));
  }
  return static_cast<CompactType>(nibble);
}

absl::Status CompactDecoder::BeginStruct() {
  if (absl::Status status = EnterNesting(); !status.ok()) return status;
  last_field_ids_.push_back(0);
  return absl::OkStatus();
}

absl::Status CompactDecoder::EndStruct() {
  if (last_field_ids_.empty()) return Error(offset(), "EndStruct without an open struct");
  last_field_ids_.pop_back();
  --depth_;
  return absl::OkStatus();
}

absl::StatusOr<FieldHeader> CompactDecoder::ReadFieldHeader() {
  if (last_field_ids_.empty()) return Error(offset(), "field header outside a struct");
  const uint64_t at = offset();
  absl::StatusOr<uint8_t> byte = bytes_.ReadByte();
  if (!byte.ok()) return byte.status();
  FieldHeader header;
  if (*byte == 0) return header;
  absl::StatusOr<CompactType> type = ToType(*byte & 0x0F, at);
  if (!type.ok()) return type.status();
  if (*type == CompactType::kStop) return Error(at, "stop type with a nonzero field delta");
  header.type = *type;
  const int delta = *byte >> 4;
  if (delta != 0) {
    const int id = last_field_ids_.back() + delta;
    if (id > std::numeric_limits<int16_t>::max()) return Error(at, "field id overflows i16");
    header.id = static_cast<int16_t>(id);
  } else {
    absl::StatusOr<int16_t> id = ReadI16();
    if (!id.ok()) return id.status();
    header.id = *id;
  }
  last_field_ids_.back() = header.id;
  header.bool_value = header.type == CompactType::kBoolTrue;
  return header;
}

absl::StatusOr<bool> CompactDecoder::ReadBoolElement() {
  const uint64_t at = offset();
  absl::StatusOr<uint8_t> byte = bytes_.ReadByte();
  if (!byte.ok()) return byte.status();
  if (*byte == 1) return true;
  if (*byte == 0 || *byte == 2) return false;
  return Error(at, absl::StrCat("invalid boolean byte ", *byte));
}

absl::StatusOr<int8_t> CompactDecoder::ReadI8() {
  absl::StatusOr<uint8_t> byte = bytes_.ReadByte();
  if (!byte.ok()) return byte.status();
  return static_cast<int8_t>(*byte);
}

absl::StatusOr<int16_t> CompactDecoder::ReadI16() {
  const uint64_t at = offset();
  absl::StatusOr<int64_t> value = bytes_.ReadZigZag();
  if (!value.ok()) return value.status();
  if (*value < std::numeric_limits<int16_t>::min() ||
      *value > std::numeric_limits<int16_t>::max()) {
    return Error(at, absl::StrCat("i16 out of range: ", *value));
  }
  return static_cast<int16_t>(*value);
}

absl::StatusOr<int32_t> CompactDecoder::ReadI32() {
  const uint64_t at = offset();
  absl::StatusOr<int64_t> value = bytes_.ReadZigZag();
  if (!value.ok()) return value.status();
  if (*value < std::numeric_limits<int32_t>::min() ||
      *value > std::numeric_limits<int32_t>::max()) {
    return Error(at, absl::StrCat("i32 out of range: ", *value));
  }
  return static_cast<int32_t>(*value);
}

absl::StatusOr<int64_t> CompactDecoder::ReadI64() { return bytes_.ReadZigZag(); }

absl::StatusOr<double> CompactDecoder::ReadDouble() { return bytes_.ReadDouble(); }

absl::StatusOr<std::span<const uint8_t>> CompactDecoder::ReadBinary() {
  const uint64_t at = offset();
  absl::StatusOr<uint64_t> length = bytes_.ReadUleb128();
  if (!length.ok()) return length.status();
  if (*length > bytes_.remaining()) {
    return Error(at, absl::StrCat("binary length ", *length, " exceeds the ", bytes_.remaining(),
                                  " remaining bytes"));
  }
  return bytes_.ReadBytes(static_cast<size_t>(*length));
}

absl::StatusOr<std::string> CompactDecoder::ReadString() {
  absl::StatusOr<std::span<const uint8_t>> bytes = ReadBinary();
  if (!bytes.ok()) return bytes.status();
  return std::string(bytes->begin(), bytes->end());
}

absl::StatusOr<ListHeader> CompactDecoder::ReadListHeader() {
  const uint64_t at = offset();
  absl::StatusOr<uint8_t> byte = bytes_.ReadByte();
  if (!byte.ok()) return byte.status();
  absl::StatusOr<CompactType> type = ToType(*byte & 0x0F, at);
  if (!type.ok()) return type.status();
  uint64_t size = *byte >> 4;
  if (size == 15) {
    absl::StatusOr<uint64_t> long_size = bytes_.ReadUleb128();
    if (!long_size.ok()) return long_size.status();
    size = *long_size;
  }
  // Every element occupies at least one byte, so a size beyond the remaining bytes is a lie.
  if (size > bytes_.remaining()) {
    return Error(at, absl::StrCat("list of ", size, " elements exceeds the ", bytes_.remaining(),
                                  " remaining bytes"));
  }
  if (size > 0 && *type == CompactType::kStop) return Error(at, "list of the stop type");
  return ListHeader{.element_type = *type, .size = static_cast<uint32_t>(size)};
}

absl::StatusOr<MapHeader> CompactDecoder::ReadMapHeader() {
  const uint64_t at = offset();
  absl::StatusOr<uint64_t> size = bytes_.ReadUleb128();
  if (!size.ok()) return size.status();
  MapHeader header;
  if (*size == 0) return header;
  absl::StatusOr<uint8_t> types = bytes_.ReadByte();
  if (!types.ok()) return types.status();
  absl::StatusOr<CompactType> key_type = ToType(*types >> 4, at);
  if (!key_type.ok()) return key_type.status();
  absl::StatusOr<CompactType> value_type = ToType(*types & 0x0F, at);
  if (!value_type.ok()) return value_type.status();
  if (*key_type == CompactType::kStop || *value_type == CompactType::kStop) {
    return Error(at, "map of the stop type");
  }
  // Every key and every value occupies at least one byte.
  if (*size > bytes_.remaining() / 2) {
    return Error(at, absl::StrCat("map of ", *size, " entries exceeds the ", bytes_.remaining(),
                                  " remaining bytes"));
  }
  header.key_type = *key_type;
  header.value_type = *value_type;
  header.size = static_cast<uint32_t>(*size);
  return header;
}

absl::Status CompactDecoder::SkipElement(CompactType type) {
  if (type == CompactType::kBoolTrue || type == CompactType::kBoolFalse) {
    return ReadBoolElement().status();
  }
  return Skip(type);
}

absl::Status CompactDecoder::Skip(CompactType type) {
  switch (type) {
    case CompactType::kStop:
      return Error(offset(), "cannot skip the stop type");
    case CompactType::kBoolTrue:
    case CompactType::kBoolFalse:
      // Struct-field booleans live in the header; element booleans are handled by the caller.
      return absl::OkStatus();
    case CompactType::kI8:
      return bytes_.Skip(1);
    case CompactType::kI16:
    case CompactType::kI32:
    case CompactType::kI64:
      return bytes_.ReadUleb128().status();
    case CompactType::kDouble:
      return bytes_.Skip(8);
    case CompactType::kBinary:
      return ReadBinary().status();
    case CompactType::kList:
    case CompactType::kSet: {
      absl::StatusOr<ListHeader> header = ReadListHeader();
      if (!header.ok()) return header.status();
      if (absl::Status status = EnterNesting(); !status.ok()) return status;
      for (uint32_t i = 0; i < header->size; ++i) {
        if (absl::Status status = SkipElement(header->element_type); !status.ok()) return status;
      }
      --depth_;
      return absl::OkStatus();
    }
    case CompactType::kMap: {
      absl::StatusOr<MapHeader> header = ReadMapHeader();
      if (!header.ok()) return header.status();
      if (absl::Status status = EnterNesting(); !status.ok()) return status;
      for (uint32_t i = 0; i < header->size; ++i) {
        if (absl::Status status = SkipElement(header->key_type); !status.ok()) return status;
        if (absl::Status status = SkipElement(header->value_type); !status.ok()) return status;
      }
      --depth_;
      return absl::OkStatus();
    }
    case CompactType::kStruct: {
      if (absl::Status status = BeginStruct(); !status.ok()) return status;
      while (true) {
        absl::StatusOr<FieldHeader> field = ReadFieldHeader();
        if (!field.ok()) return field.status();
        if (field->type == CompactType::kStop) break;
        if (absl::Status status = Skip(field->type); !status.ok()) return status;
      }
      return EndStruct();
    }
  }
  return Error(offset(), "unknown type");
}

}  // namespace trajbench::argoverse2
