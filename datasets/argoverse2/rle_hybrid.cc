#include "datasets/argoverse2/rle_hybrid.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

// Above this many groups a bit-packed run cannot be real (and groups * 8 could overflow).
constexpr uint64_t kMaxGroups = uint64_t{1} << 56;

}  // namespace

RleHybridDecoder::RleHybridDecoder(std::span<const uint8_t> data, int bit_width,
                                   uint64_t base_offset)
    : reader_(data, base_offset), bit_width_(bit_width) {}

absl::Status RleHybridDecoder::Decode(std::span<uint32_t> out) {
  if (bit_width_ < 0 || bit_width_ > kMaxRleBitWidth) {
    return absl::InvalidArgumentError(
        absl::StrCat("RLE/bit-packed hybrid: bit width ", bit_width_, " outside 0..32"));
  }
  size_t filled = 0;
  while (filled < out.size()) {
    if (run_remaining_ == 0) {
      if (reader_.remaining() == 0) {
        return absl::OutOfRangeError(absl::StrCat("offset ", reader_.offset(),
                                                  ": RLE/bit-packed hybrid data ends after ",
                                                  filled, " of ", out.size(), " values"));
      }
      TRAJBENCH_RETURN_IF_ERROR(StartRun());
      continue;
    }
    const size_t take =
        static_cast<size_t>(std::min<uint64_t>(run_remaining_, out.size() - filled));
    if (bit_packed_) {
      for (size_t i = 0; i < take; ++i) out[filled + i] = UnpackNext();
    } else {
      std::fill_n(out.begin() + filled, take, repeated_value_);
    }
    run_remaining_ -= take;
    filled += take;
  }
  return absl::OkStatus();
}

absl::Status RleHybridDecoder::StartRun() {
  const uint64_t at = reader_.offset();
  TRAJBENCH_ASSIGN_OR_RETURN(const uint64_t header, reader_.ReadUleb128());
  if ((header & 1) == 1) {
    const uint64_t groups = header >> 1;
    if (groups > kMaxGroups) {
      return absl::DataLossError(
          absl::StrCat("offset ", at, ": bit-packed run of ", groups, " groups"));
    }
    bit_packed_ = true;
    packed_index_ = 0;
    const uint64_t width = static_cast<uint64_t>(bit_width_);
    if (width == 0) {
      packed_ = {};
      run_remaining_ = groups * 8;
      return absl::OkStatus();
    }
    const uint64_t declared_bytes = groups * width;
    const size_t available =
        static_cast<size_t>(std::min<uint64_t>(declared_bytes, reader_.remaining()));
    TRAJBENCH_ASSIGN_OR_RETURN(packed_, reader_.ReadBytes(available));
    run_remaining_ = declared_bytes == available ? groups * 8 : available * 8 / width;
    return absl::OkStatus();
  }
  const size_t value_bytes = static_cast<size_t>((bit_width_ + 7) / 8);
  TRAJBENCH_ASSIGN_OR_RETURN(const std::span<const uint8_t> bytes, reader_.ReadBytes(value_bytes));
  uint64_t value = 0;
  for (size_t i = value_bytes; i > 0; --i) value = (value << 8) | bytes[i - 1];
  if ((value >> bit_width_) != 0) {
    return absl::DataLossError(
        absl::StrCat("offset ", at, ": RLE value ", value, " does not fit bit width ", bit_width_));
  }
  bit_packed_ = false;
  repeated_value_ = static_cast<uint32_t>(value);
  run_remaining_ = header >> 1;
  return absl::OkStatus();
}

uint32_t RleHybridDecoder::UnpackNext() {
  if (bit_width_ == 0) return 0;
  const uint64_t first_bit = packed_index_ * static_cast<uint64_t>(bit_width_);
  ++packed_index_;
  const size_t first_byte = static_cast<size_t>(first_bit / 8);
  const int shift = static_cast<int>(first_bit % 8);
  const size_t byte_count = static_cast<size_t>((shift + bit_width_ + 7) / 8);
  uint64_t window = 0;
  for (size_t i = byte_count; i > 0; --i) window = (window << 8) | packed_[first_byte + i - 1];
  const uint64_t mask = (uint64_t{1} << bit_width_) - 1;
  return static_cast<uint32_t>((window >> shift) & mask);
}

}  // namespace trajbench::argoverse2
