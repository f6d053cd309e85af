#include "datasets/argoverse2/plain_decoder.h"

#include <bit>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {

PlainDecoder::PlainDecoder(std::span<const uint8_t> data, uint64_t base_offset)
    : reader_(data, base_offset) {}

size_t PlainDecoder::bytes_consumed() const { return reader_.position(); }

absl::Status PlainDecoder::CheckFixedWidth(size_t count, size_t width) const {
  if (count > reader_.remaining() / width) {
    return absl::OutOfRangeError(absl::StrCat("offset ", reader_.offset(), ": PLAIN: ", count,
                                              " values of ", width, " bytes need more than the ",
                                              reader_.remaining(), " remaining bytes"));
  }
  return absl::OkStatus();
}

absl::Status PlainDecoder::ReadBooleans(size_t count, std::vector<bool>& out) {
  const size_t buffered = bit_position_ == 0 ? 0 : static_cast<size_t>(8 - bit_position_);
  if (count > buffered && (count - buffered + 7) / 8 > reader_.remaining()) {
    return absl::OutOfRangeError(absl::StrCat("offset ", reader_.offset(), ": PLAIN: ", count,
                                              " booleans need more than the ", reader_.remaining(),
                                              " remaining bytes"));
  }
  for (size_t i = 0; i < count; ++i) {
    if (bit_position_ == 0) {
      TRAJBENCH_ASSIGN_OR_RETURN(bool_byte_, reader_.ReadByte());
    }
    out.push_back(((bool_byte_ >> bit_position_) & 1) != 0);
    bit_position_ = (bit_position_ + 1) % 8;
  }
  return absl::OkStatus();
}

absl::Status PlainDecoder::ReadInt32(size_t count, std::vector<int32_t>& out) {
  TRAJBENCH_RETURN_IF_ERROR(CheckFixedWidth(count, 4));
  for (size_t i = 0; i < count; ++i) {
    TRAJBENCH_ASSIGN_OR_RETURN(const uint32_t bits, reader_.ReadFixed32());
    out.push_back(static_cast<int32_t>(bits));
  }
  return absl::OkStatus();
}

absl::Status PlainDecoder::ReadInt64(size_t count, std::vector<int64_t>& out) {
  TRAJBENCH_RETURN_IF_ERROR(CheckFixedWidth(count, 8));
  for (size_t i = 0; i < count; ++i) {
    TRAJBENCH_ASSIGN_OR_RETURN(const uint64_t bits, reader_.ReadFixed64());
    out.push_back(static_cast<int64_t>(bits));
  }
  return absl::OkStatus();
}

absl::Status PlainDecoder::ReadFloat(size_t count, std::vector<float>& out) {
  TRAJBENCH_RETURN_IF_ERROR(CheckFixedWidth(count, 4));
  for (size_t i = 0; i < count; ++i) {
    TRAJBENCH_ASSIGN_OR_RETURN(const uint32_t bits, reader_.ReadFixed32());
    out.push_back(std::bit_cast<float>(bits));
  }
  return absl::OkStatus();
}

absl::Status PlainDecoder::ReadDouble(size_t count, std::vector<double>& out) {
  TRAJBENCH_RETURN_IF_ERROR(CheckFixedWidth(count, 8));
  for (size_t i = 0; i < count; ++i) {
    TRAJBENCH_ASSIGN_OR_RETURN(const double value, reader_.ReadDouble());
    out.push_back(value);
  }
  return absl::OkStatus();
}

absl::Status PlainDecoder::ReadByteArrays(size_t count, std::vector<std::string>& out) {
  TRAJBENCH_RETURN_IF_ERROR(CheckFixedWidth(count, 4));
  const size_t first = out.size();
  for (size_t i = 0; i < count; ++i) {
    const uint64_t at = reader_.offset();
    absl::StatusOr<uint32_t> length = reader_.ReadFixed32();
    absl::StatusOr<std::span<const uint8_t>> bytes =
        length.ok() ? reader_.ReadBytes(*length) : length.status();
    if (!bytes.ok()) {
      out.resize(first);
      return absl::OutOfRangeError(absl::StrCat("offset ", at, ": PLAIN byte array ", i, " of ",
                                                count, ": ", bytes.status().message()));
    }
    out.emplace_back(bytes->begin(), bytes->end());
  }
  return absl::OkStatus();
}

absl::Status PlainDecoder::ReadFixedLenByteArrays(size_t count, int32_t type_length,
                                                  std::vector<std::string>& out) {
  if (type_length <= 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("PLAIN: FIXED_LEN_BYTE_ARRAY type_length ", type_length));
  }
  TRAJBENCH_RETURN_IF_ERROR(CheckFixedWidth(count, static_cast<size_t>(type_length)));
  for (size_t i = 0; i < count; ++i) {
    TRAJBENCH_ASSIGN_OR_RETURN(const std::span<const uint8_t> bytes,
                               reader_.ReadBytes(static_cast<size_t>(type_length)));
    out.emplace_back(bytes.begin(), bytes.end());
  }
  return absl::OkStatus();
}

}  // namespace trajbench::argoverse2
