#include "datasets/cache/wire.h"

#include <bit>
#include <cstring>
#include <utility>

#include "absl/strings/str_cat.h"

namespace trajbench::cache {

void WireWriter::PutU8(uint8_t value) { out_->push_back(static_cast<char>(value)); }

void WireWriter::PutFixed32(uint32_t value) {
  for (int i = 0; i < 4; ++i) out_->push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

void WireWriter::PutFixed64(uint64_t value) {
  for (int i = 0; i < 8; ++i) out_->push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

void WireWriter::PutDouble(double value) { PutFixed64(std::bit_cast<uint64_t>(value)); }

void WireWriter::PutVarint(uint64_t value) {
  while (value >= 0x80) {
    out_->push_back(static_cast<char>((value & 0x7f) | 0x80));
    value >>= 7;
  }
  out_->push_back(static_cast<char>(value));
}

void WireWriter::PutSignedVarint(int64_t value) {
  const uint64_t bits = static_cast<uint64_t>(value);
  PutVarint((bits << 1) ^ (value < 0 ? ~uint64_t{0} : uint64_t{0}));
}

void WireWriter::PutString(std::string_view value) {
  PutVarint(value.size());
  PutBytes(value);
}

void WireWriter::PutBytes(std::string_view value) { out_->append(value.data(), value.size()); }

absl::Status WireReader::Error(const char* field, const std::string& what) const {
  return absl::DataLossError(absl::StrCat(where_, " offset ", offset_, ": ", field, ": ", what));
}

absl::Status WireReader::ExpectEnd() const {
  if (remaining() == 0) return absl::OkStatus();
  return Error("end", absl::StrCat(remaining(), " unexpected trailing bytes"));
}

absl::StatusOr<uint8_t> WireReader::ReadU8(const char* field) {
  if (remaining() < 1) return Error(field, "truncated");
  return static_cast<uint8_t>(data_[offset_++]);
}

absl::StatusOr<uint32_t> WireReader::ReadFixed32(const char* field) {
  if (remaining() < 4) return Error(field, "truncated");
  uint32_t value = 0;
  for (int i = 0; i < 4; ++i) {
    value |= static_cast<uint32_t>(static_cast<uint8_t>(data_[offset_ + i])) << (8 * i);
  }
  offset_ += 4;
  return value;
}

absl::StatusOr<uint64_t> WireReader::ReadFixed64(const char* field) {
  if (remaining() < 8) return Error(field, "truncated");
  uint64_t value = 0;
  for (int i = 0; i < 8; ++i) {
    value |= static_cast<uint64_t>(static_cast<uint8_t>(data_[offset_ + i])) << (8 * i);
  }
  offset_ += 8;
  return value;
}

absl::StatusOr<double> WireReader::ReadDouble(const char* field) {
  absl::StatusOr<uint64_t> bits = ReadFixed64(field);
  if (!bits.ok()) return bits.status();
  return std::bit_cast<double>(*bits);
}

absl::StatusOr<uint64_t> WireReader::ReadVarint(const char* field) {
  uint64_t value = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    if (remaining() < 1) return Error(field, "truncated varint");
    const uint8_t byte = static_cast<uint8_t>(data_[offset_++]);
    if (shift == 63 && byte > 1) return Error(field, "varint overflows 64 bits");
    value |= static_cast<uint64_t>(byte & 0x7f) << shift;
    if ((byte & 0x80) == 0) return value;
  }
  return Error(field, "varint longer than 10 bytes");
}

absl::Status WireReader::ReadVarints(std::span<uint64_t> out, const char* field) {
  constexpr size_t kMaxVarintBytes = 10;
  const auto* bytes = reinterpret_cast<const uint8_t*>(data_.data());
  const size_t size = data_.size();
  for (uint64_t& value : out) {
    if (size - offset_ >= kMaxVarintBytes) {
      // At least one longest varint is left: no bounds check per byte.
      const uint8_t* at = bytes + offset_;
      uint64_t result = at[0] & 0x7f;
      size_t used = 1;
      if (at[0] >= 0x80) {
        for (int shift = 7;; shift += 7) {
          if (used == kMaxVarintBytes) {
            offset_ += used;  // errors name the offset ReadVarint would have reached
            return Error(field, "varint longer than 10 bytes");
          }
          const uint8_t byte = at[used++];
          if (shift == 63 && byte > 1) {
            offset_ += used;
            return Error(field, "varint overflows 64 bits");
          }
          result |= static_cast<uint64_t>(byte & 0x7f) << shift;
          if (byte < 0x80) break;
        }
      }
      offset_ += used;
      value = result;
      continue;
    }
    absl::StatusOr<uint64_t> tail = ReadVarint(field);
    if (!tail.ok()) return tail.status();
    value = *tail;
  }
  return absl::OkStatus();
}

absl::StatusOr<int64_t> WireReader::ReadSignedVarint(const char* field) {
  absl::StatusOr<uint64_t> bits = ReadVarint(field);
  if (!bits.ok()) return bits.status();
  return static_cast<int64_t>((*bits >> 1) ^ (~(*bits & 1) + 1));
}

absl::StatusOr<std::string_view> WireReader::ReadBytes(size_t size, const char* field) {
  if (remaining() < size) {
    return Error(field, absl::StrCat("needs ", size, " bytes, ", remaining(), " left"));
  }
  std::string_view bytes = data_.substr(offset_, size);
  offset_ += size;
  return bytes;
}

absl::StatusOr<std::string> WireReader::ReadString(size_t max_size, const char* field) {
  absl::StatusOr<size_t> size = ReadCount(max_size, field);
  if (!size.ok()) return size.status();
  absl::StatusOr<std::string_view> bytes = ReadBytes(*size, field);
  if (!bytes.ok()) return bytes.status();
  return std::string(*bytes);
}

absl::StatusOr<size_t> WireReader::ReadCount(size_t max_count, const char* field) {
  const size_t at = offset_;
  absl::StatusOr<uint64_t> count = ReadVarint(field);
  if (!count.ok()) return count.status();
  if (*count > max_count) {
    offset_ = at;
    return Error(field, absl::StrCat("count ", *count, " exceeds the limit ", max_count));
  }
  return static_cast<size_t>(*count);
}

absl::StatusOr<int64_t> WireReader::ReadSignedInRange(int64_t min, int64_t max, const char* field) {
  const size_t at = offset_;
  absl::StatusOr<int64_t> value = ReadSignedVarint(field);
  if (!value.ok()) return value.status();
  if (*value < min || *value > max) {
    offset_ = at;
    return Error(field, absl::StrCat("value ", *value, " outside [", min, ", ", max, "]"));
  }
  return *value;
}

}  // namespace trajbench::cache
