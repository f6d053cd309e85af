#include "datasets/argoverse2/delta_decoder.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/byte_reader.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

constexpr uint64_t kMaxBlockSize = uint64_t{1} << 20;
constexpr uint64_t kMaxMiniblocks = 1024;
constexpr int kMaxDeltaBitWidth = 64;

// Value `index` of a run packed with `bit_width` bits per value, least significant bit first.
// The caller guarantees that the run's bytes cover the value.
uint64_t Unpack(std::span<const uint8_t> packed, size_t index, int bit_width) {
  const uint64_t first_bit = static_cast<uint64_t>(index) * static_cast<uint64_t>(bit_width);
  const size_t first_byte = static_cast<size_t>(first_bit / 8);
  const int shift = static_cast<int>(first_bit % 8);
  const size_t byte_count = static_cast<size_t>((shift + bit_width + 7) / 8);
  // The first (up to) 8 bytes, then the ninth one's bits above bit 64 - shift.
  uint64_t window = 0;
  const size_t low_bytes = std::min<size_t>(byte_count, 8);
  for (size_t i = low_bytes; i > 0; --i) window = (window << 8) | packed[first_byte + i - 1];
  uint64_t value = window >> shift;
  if (byte_count > 8) value |= uint64_t{packed[first_byte + 8]} << (64 - shift);
  return bit_width == 64 ? value : value & ((uint64_t{1} << bit_width) - 1);
}

absl::StatusOr<size_t> DecodeBinaryPacked(std::span<const uint8_t> data, uint64_t base_offset,
                                          size_t count, std::vector<int64_t>& out) {
  ByteReader reader(data, base_offset);
  TRAJBENCH_ASSIGN_OR_RETURN(const uint64_t block_size, reader.ReadUleb128());
  TRAJBENCH_ASSIGN_OR_RETURN(const uint64_t miniblocks, reader.ReadUleb128());
  TRAJBENCH_ASSIGN_OR_RETURN(const uint64_t total, reader.ReadUleb128());
  TRAJBENCH_ASSIGN_OR_RETURN(const int64_t first, reader.ReadZigZag());
  if (block_size == 0 || block_size % 128 != 0 || block_size > kMaxBlockSize) {
    return absl::DataLossError(absl::StrCat("offset ", base_offset,
                                            ": DELTA_BINARY_PACKED block size ", block_size,
                                            " is not a positive multiple of 128"));
  }
  if (miniblocks == 0 || miniblocks > kMaxMiniblocks || block_size % miniblocks != 0 ||
      (block_size / miniblocks) % 32 != 0) {
    return absl::DataLossError(absl::StrCat("offset ", base_offset, ": DELTA_BINARY_PACKED ",
                                            miniblocks, " miniblocks per block of ", block_size,
                                            " values (miniblocks must hold 32k values)"));
  }
  if (total != count) {
    return absl::DataLossError(absl::StrCat("offset ", base_offset, ": DELTA_BINARY_PACKED holds ",
                                            total, " values, the page needs ", count));
  }
  const size_t start = out.size();
  if (count == 0) return reader.position();
  out.reserve(start + count);
  const size_t miniblock_size = static_cast<size_t>(block_size / miniblocks);
  uint64_t value = static_cast<uint64_t>(first);
  out.push_back(first);
  size_t remaining = count - 1;
  absl::Status status;
  while (remaining > 0 && status.ok()) {
    const uint64_t block_at = reader.offset();
    absl::StatusOr<int64_t> min_delta = reader.ReadZigZag();
    absl::StatusOr<std::span<const uint8_t>> widths =
        min_delta.ok() ? reader.ReadBytes(static_cast<size_t>(miniblocks)) : min_delta.status();
    if (!widths.ok()) {
      status = widths.status();
      break;
    }
    for (size_t m = 0; m < widths->size() && remaining > 0; ++m) {
      const int width = (*widths)[m];
      if (width > kMaxDeltaBitWidth) {
        status = absl::DataLossError(absl::StrCat(
            "offset ", block_at, ": DELTA_BINARY_PACKED miniblock bit width ", width, " above 64"));
        break;
      }
      absl::StatusOr<std::span<const uint8_t>> packed =
          reader.ReadBytes(miniblock_size / 8 * static_cast<size_t>(width));
      if (!packed.ok()) {
        status = packed.status();
        break;
      }
      const size_t take = std::min(remaining, miniblock_size);
      for (size_t i = 0; i < take; ++i) {
        value += static_cast<uint64_t>(*min_delta) + Unpack(*packed, i, width);
        out.push_back(static_cast<int64_t>(value));
      }
      remaining -= take;
    }
  }
  if (!status.ok()) {
    out.resize(start);
    return absl::Status(status.code(), absl::StrCat("DELTA_BINARY_PACKED: ", status.message()));
  }
  return reader.position();
}

// The DELTA_LENGTH_BYTE_ARRAY layout, appending to `out`; fails without appending.
absl::StatusOr<size_t> DecodeLengthByteArray(std::span<const uint8_t> data, uint64_t base_offset,
                                             size_t count, std::vector<std::string>& out,
                                             const char* what) {
  std::vector<int64_t> lengths;
  absl::StatusOr<size_t> used = DecodeBinaryPacked(data, base_offset, count, lengths);
  if (!used.ok()) {
    return absl::Status(used.status().code(),
                        absl::StrCat(what, " lengths: ", used.status().message()));
  }
  size_t position = *used;
  uint64_t total = 0;
  for (size_t i = 0; i < lengths.size(); ++i) {
    if (lengths[i] < 0 || static_cast<uint64_t>(lengths[i]) > data.size() - position - total) {
      return absl::DataLossError(absl::StrCat("offset ", base_offset + position, ": ", what,
                                              " value ", i, " has length ", lengths[i], ", ",
                                              data.size() - position - total, " bytes remain"));
    }
    total += static_cast<uint64_t>(lengths[i]);
  }
  out.reserve(out.size() + count);
  for (const int64_t length : lengths) {
    const auto* begin = reinterpret_cast<const char*>(data.data() + position);
    out.emplace_back(begin, static_cast<size_t>(length));
    position += static_cast<size_t>(length);
  }
  return position;
}

}  // namespace

absl::StatusOr<size_t> DecodeDeltaBinaryPacked(std::span<const uint8_t> data, uint64_t base_offset,
                                               size_t count, std::vector<int64_t>& out) {
  return DecodeBinaryPacked(data, base_offset, count, out);
}

absl::StatusOr<size_t> DecodeDeltaLengthByteArray(std::span<const uint8_t> data,
                                                  uint64_t base_offset, size_t count,
                                                  std::vector<std::string>& out) {
  return DecodeLengthByteArray(data, base_offset, count, out, "DELTA_LENGTH_BYTE_ARRAY");
}

absl::StatusOr<size_t> DecodeDeltaByteArray(std::span<const uint8_t> data, uint64_t base_offset,
                                            size_t count, std::vector<std::string>& out) {
  std::vector<int64_t> prefixes;
  absl::StatusOr<size_t> used = DecodeBinaryPacked(data, base_offset, count, prefixes);
  if (!used.ok()) {
    return absl::Status(used.status().code(),
                        absl::StrCat("DELTA_BYTE_ARRAY prefix lengths: ", used.status().message()));
  }
  std::vector<std::string> suffixes;
  TRAJBENCH_ASSIGN_OR_RETURN(const size_t suffix_bytes,
                             DecodeLengthByteArray(data.subspan(*used), base_offset + *used, count,
                                                   suffixes, "DELTA_BYTE_ARRAY suffixes"));
  const size_t start = out.size();
  out.reserve(start + count);
  size_t previous_size = 0;
  for (size_t i = 0; i < count; ++i) {
    if (prefixes[i] < 0 || static_cast<uint64_t>(prefixes[i]) > previous_size) {
      out.resize(start);
      return absl::DataLossError(absl::StrCat(
          "offset ", base_offset, ": DELTA_BYTE_ARRAY value ", i, " has prefix length ",
          prefixes[i], ", the previous value has ", previous_size, " bytes"));
    }
    std::string value;
    const size_t prefix = static_cast<size_t>(prefixes[i]);
    value.reserve(prefix + suffixes[i].size());
    if (prefix > 0) value.append(out.back(), 0, prefix);
    value.append(suffixes[i]);
    previous_size = value.size();
    out.push_back(std::move(value));
  }
  return *used + suffix_bytes;
}

}  // namespace trajbench::argoverse2
