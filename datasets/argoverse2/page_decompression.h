// Decompression of one Parquet page payload with the column chunk's codec.
//
// DecompressPage returns exactly `uncompressed_size` bytes or fails: the codec's stream is invalid,
// decodes to a different length (a SNAPPY preamble, a ZSTD frame size or the decoded byte count
// that disagrees with the page header), or the codec is not supported (LZO, BROTLI, the legacy
// Hadoop LZ4). UNCOMPRESSED is the identity and requires equal sizes. No output buffer beyond
// uncompressed_size is ever written, and uncompressed_size above kMaxUncompressedPageSize is
// refused before anything is allocated. Errors name the codec and `offset` (the payload's file
// offset).
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_PAGE_DECOMPRESSION_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_PAGE_DECOMPRESSION_H_

#include <cstdint>
#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/argoverse2/parquet_types.h"

namespace trajbench::argoverse2 {

inline constexpr int64_t kMaxUncompressedPageSize = int64_t{256} << 20;

absl::StatusOr<std::vector<uint8_t>> DecompressPage(CompressionCodec codec,
                                                    std::span<const uint8_t> compressed,
                                                    int64_t uncompressed_size, uint64_t offset);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_PAGE_DECOMPRESSION_H_
