#include "datasets/argoverse2/thrift_compact_writer.h"

#include <cstring>
#include <utility>

#include "absl/strings/str_cat.h"

namespace trajbench::argoverse2 {

uint64_t ZigZagEncode(int64_t value) {
  return (static_cast<uint64_t>(value) << 1) ^ static_cast<uint64_t>(value >> 63);
}

void AppendUleb128(uint64_t value, std::vector<uint8_t>& out) {
  while (value >= 0x80) {
    out.push_back(static_cast<uint8_t>(value | 0x80));
    value >>= 7;
  }
  out.push_back(static_cast<uint8_t>(value));
}

void CompactEncoder::Misuse(const std::string& what) {
  if (status_.ok()) {
    status_ = absl::FailedPreconditionError(
        absl::StrCat("thrift encoder: offset ", bytes_.size(), ": ", what));
  }
}

void CompactEncoder::BeginStruct() { last_field_ids_.push_back(0); }

void CompactEncoder::EndStruct() {
  if (last_field_ids_.empty()) {
    Misuse("EndStruct without an open struct");
    return;
  }
  last_field_ids_.pop_back();
  bytes_.push_back(static_cast<uint8_t>(CompactType::kStop));
}

void CompactEncoder::WriteHeaderBytes(CompactType type, int16_t id) {
  if (last_field_ids_.empty()) {
    Misuse(absl::StrCat("field ", id, " outside a struct"));
    return;
  }
  const int delta = int{id} - int{last_field_ids_.back()};
  const uint8_t type_nibble = static_cast<uint8_t>(type);
  if (delta > 0 && delta <= 15) {
    bytes_.push_back(static_cast<uint8_t>((delta << 4) | type_nibble));
  } else {
    bytes_.push_back(type_nibble);
    AppendUleb128(ZigZagEncode(id), bytes_);
  }
  last_field_ids_.back() = id;
}

void CompactEncoder::WriteFieldHeader(CompactType type, int16_t id) {
  if (type == CompactType::kStop || type == CompactType::kBoolTrue ||
      type == CompactType::kBoolFalse) {
    Misuse(absl::StrCat("field ", id, ": WriteFieldHeader with type ", static_cast<int>(type)));
    return;
  }
  WriteHeaderBytes(type, id);
}

void CompactEncoder::WriteBoolField(int16_t id, bool value) {
  WriteHeaderBytes(value ? CompactType::kBoolTrue : CompactType::kBoolFalse, id);
}

void CompactEncoder::WriteBoolElement(bool value) { bytes_.push_back(value ? 1 : 0); }

void CompactEncoder::WriteI8(int8_t value) { bytes_.push_back(static_cast<uint8_t>(value)); }

void CompactEncoder::WriteI16(int16_t value) { AppendUleb128(ZigZagEncode(value), bytes_); }

void CompactEncoder::WriteI32(int32_t value) { AppendUleb128(ZigZagEncode(value), bytes_); }

void CompactEncoder::WriteI64(int64_t value) { AppendUleb128(ZigZagEncode(value), bytes_); }

void CompactEncoder::WriteDouble(double value) {
  uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof(bits));
  for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<uint8_t>(bits >> (8 * i)));
}

void CompactEncoder::WriteBinary(std::span<const uint8_t> value) {
  AppendUleb128(value.size(), bytes_);
  bytes_.insert(bytes_.end(), value.begin(), value.end());
}

void CompactEncoder::WriteString(const std::string& value) {
  WriteBinary(
      std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(value.data()), value.size()));
}

void CompactEncoder::WriteListHeader(CompactType element_type, uint32_t size) {
  const uint8_t type_nibble = static_cast<uint8_t>(element_type);
  if (size < 15) {
    bytes_.push_back(static_cast<uint8_t>((size << 4) | type_nibble));
  } else {
    bytes_.push_back(static_cast<uint8_t>(0xF0 | type_nibble));
    AppendUleb128(size, bytes_);
  }
}

void CompactEncoder::WriteI8Field(int16_t id, int8_t value) {
  WriteFieldHeader(CompactType::kI8, id);
  WriteI8(value);
}

void CompactEncoder::WriteI32Field(int16_t id, int32_t value) {
  WriteFieldHeader(CompactType::kI32, id);
  WriteI32(value);
}

void CompactEncoder::WriteI64Field(int16_t id, int64_t value) {
  WriteFieldHeader(CompactType::kI64, id);
  WriteI64(value);
}

void CompactEncoder::WriteStringField(int16_t id, const std::string& value) {
  WriteFieldHeader(CompactType::kBinary, id);
  WriteString(value);
}

void CompactEncoder::BeginStructField(int16_t id) {
  WriteFieldHeader(CompactType::kStruct, id);
  BeginStruct();
}

void CompactEncoder::BeginListField(int16_t id, CompactType element_type, uint32_t size) {
  WriteFieldHeader(CompactType::kList, id);
  WriteListHeader(element_type, size);
}

absl::StatusOr<std::vector<uint8_t>> CompactEncoder::Finish() {
  if (!last_field_ids_.empty()) {
    Misuse(absl::StrCat(last_field_ids_.size(), " struct(s) still open at Finish"));
  }
  if (!status_.ok()) return status_;
  return std::move(bytes_);
}

}  // namespace trajbench::argoverse2
