// The uncompressed bytes of one page, given where it lies (ListColumnChunkPages) and the chunk's
// codec.
//
// For DATA_PAGE and DICTIONARY_PAGE the whole payload is compressed. For DATA_PAGE_V2 the
// repetition and definition levels (their byte lengths in the header) are stored uncompressed in
// front of the values, and the values are compressed only when is_compressed is true; the result is
// levels followed by the decompressed values, uncompressed_page_size bytes in all. Errors name the
// file offset.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_PAGE_PAYLOAD_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_PAGE_PAYLOAD_H_

#include <cstdint>
#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/argoverse2/column_chunk_pages.h"
#include "datasets/argoverse2/parquet_types.h"

namespace trajbench::argoverse2 {

absl::StatusOr<std::vector<uint8_t>> ReadUncompressedPage(std::span<const uint8_t> file,
                                                          CompressionCodec codec,
                                                          const PageLocation& page);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_PAGE_PAYLOAD_H_
