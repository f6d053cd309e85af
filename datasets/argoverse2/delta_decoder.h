// Decoders for Parquet's DELTA encodings of a data page's value section.
//
// DELTA_BINARY_PACKED: a header <block size> <miniblocks per block> <total value count> <first
// value (zigzag)> (ULEB128 varints), then blocks of <min delta (zigzag)> <one bit-width byte per
// miniblock> <bit-packed miniblocks, least significant bit first>. The block size must be a
// positive multiple of 128 and the miniblock size a multiple of 32; bit widths are at most 64.
// Arithmetic wraps modulo 2^64 (INT32 columns take the low 32 bits, which is the same as 32-bit
// wrapping). The miniblocks of the last block that hold no value are absent.
// DELTA_LENGTH_BYTE_ARRAY: the lengths as DELTA_BINARY_PACKED, then the bytes concatenated.
// DELTA_BYTE_ARRAY: prefix lengths and suffixes (DELTA_LENGTH_BYTE_ARRAY); value i is the first
// prefix[i] bytes of value i - 1 followed by suffix i.
//
// Every decoder takes the number of values the page must hold, fails when the stream's own count
// differs (before allocating anything for it), appends exactly that many values to `out` or fails
// without appending, and returns the bytes it consumed. Errors name the file offset (`base_offset`
// is that of data[0]).
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_DELTA_DECODER_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_DELTA_DECODER_H_

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace trajbench::argoverse2 {

absl::StatusOr<size_t> DecodeDeltaBinaryPacked(std::span<const uint8_t> data, uint64_t base_offset,
                                               size_t count, std::vector<int64_t>& out);

absl::StatusOr<size_t> DecodeDeltaLengthByteArray(std::span<const uint8_t> data,
                                                  uint64_t base_offset, size_t count,
                                                  std::vector<std::string>& out);

absl::StatusOr<size_t> DecodeDeltaByteArray(std::span<const uint8_t> data, uint64_t base_offset,
                                            size_t count, std::vector<std::string>& out);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_DELTA_DECODER_H_
