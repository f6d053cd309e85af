#include "datasets/argoverse2/byte_reader.h"

#include <bit>

#include "absl/strings/str_cat.h"

namespace trajbench::argoverse2 {

int64_t ZigZagDecode(uint64_t encoded) {
  return static_cast<int64_t>(encoded >> 1) ^ -static_cast<int64_t>(encoded & 1);
}

ByteReader::ByteReader(std::span<const uint8_t> data, uint64_t base_offset)
    : data_(data), base_offset_(base_offset) {}

absl::Status ByteReader::Truncated(size_t wanted) const {
  return absl::OutOfRangeError(absl::StrCat("offset ", offset(), ": need ", wanted,
                                            " byte(s) but only ", remaining(), " remain"));
}

absl::StatusOr<uint8_t> ByteReader::ReadByte() {
  if (remaining() < 1) return Truncated(1);
  return data_[position_++];
}

absl::StatusOr<uint64_t> ByteReader::ReadUleb128() {
  constexpr int kMaxBytes = 10;
  uint64_t value = 0;
  for (int i = 0; i < kMaxBytes; ++i) {
    if (position_ + i >= data_.size()) {
      return absl::OutOfRangeError(
          absl::StrCat("offset ", offset(), ": varint truncated after ", i, " byte(s)"));
    }
    const uint8_t byte = data_[position_ + i];
    const uint64_t payload = byte & 0x7F;
    if (i == kMaxBytes - 1 && payload > 1) {
      return absl::DataLossError(absl::StrCat("offset ", offset(), ": varint overflows 64 bits"));
    }
    value |= payload << (7 * i);
    if ((byte & 0x80) == 0) {
      position_ += i + 1;
      return value;
    }
  }
  return absl::DataLossError(
      absl::StrCat("offset ", offset(), ": varint longer than ", kMaxBytes, " bytes"));
}

absl::StatusOr<int64_t> ByteReader::ReadZigZag() {
  absl::StatusOr<uint64_t> raw = ReadUleb128();
  if (!raw.ok()) return raw.status();
  return ZigZagDecode(*raw);
}

absl::StatusOr<uint32_t> ByteReader::ReadFixed32() {
  if (remaining() < 4) return Truncated(4);
  uint32_t value = 0;
  for (int i = 3; i >= 0; --i) value = (value << 8) | data_[position_ + i];
  position_ += 4;
  return value;
}

absl::StatusOr<uint64_t> ByteReader::ReadFixed64() {
  if (remaining() < 8) return Truncated(8);
  uint64_t value = 0;
  for (int i = 7; i >= 0; --i) value = (value << 8) | data_[position_ + i];
  position_ += 8;
  return value;
}

absl::StatusOr<double> ByteReader::ReadDouble() {
  absl::StatusOr<uint64_t> bits = ReadFixed64();
  if (!bits.ok()) return bits.status();
  return std::bit_cast<double>(*bits);
}

absl::StatusOr<std::span<const uint8_t>> ByteReader::ReadBytes(size_t count) {
  if (remaining() < count) return Truncated(count);
  std::span<const uint8_t> slice = data_.subspan(position_, count);
  position_ += count;
  return slice;
}

absl::Status ByteReader::Skip(size_t count) {
  if (remaining() < count) return Truncated(count);
  position_ += count;
  return absl::OkStatus();
}

}  // namespace trajbench::argoverse2
