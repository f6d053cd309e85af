// Decoding of a data page's repetition or definition levels.
//
// A column whose maximum level is 0 stores no levels: every level is 0 and no byte is used.
// Otherwise the levels are RLE / bit-packed hybrid data with bit width bit_width(max_level):
// - DATA_PAGE (v1): a 4-byte little-endian byte length, then that many bytes of hybrid data. The
//   header's level encoding must be RLE; the deprecated BIT_PACKED encoding is refused as
//   unsupported.
// - DATA_PAGE_V2: exactly the `data` given (the header's level byte length), without a prefix.
// Both fill all of `out` or fail, and fail when a level exceeds `max_level`. DecodeLevelsV1
// returns the bytes used (prefix included). Errors name the file offset (`base_offset` is that of
// data[0]).
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_LEVEL_DECODER_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_LEVEL_DECODER_H_

#include <cstddef>
#include <cstdint>
#include <span>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/argoverse2/parquet_types.h"

namespace trajbench::argoverse2 {

absl::StatusOr<size_t> DecodeLevelsV1(std::span<const uint8_t> data, uint64_t base_offset,
                                      Encoding encoding, int max_level, std::span<uint32_t> out);

absl::Status DecodeLevelsV2(std::span<const uint8_t> data, uint64_t base_offset, int max_level,
                            std::span<uint32_t> out);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_LEVEL_DECODER_H_
