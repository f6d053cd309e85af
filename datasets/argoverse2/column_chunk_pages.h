// The pages of one column chunk, located from their headers alone (no payload is decoded).
//
// ListColumnChunkPages walks the page headers from the chunk's first page (the dictionary page
// when dictionary_page_offset is set, else data_page_offset) to the end of its byte range
// [start, start + total_compressed_size), which must lie within `file`. It fails when a header is
// malformed or its payload runs past the chunk, when a dictionary page is not the chunk's first
// page or occurs twice, when the chunk holds no data page, or when the data pages' num_values do
// not add up to ColumnMetaData.num_values. Index pages are listed like the others. Errors name the
// column path and the file offset.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_COLUMN_CHUNK_PAGES_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_COLUMN_CHUNK_PAGES_H_

#include <cstdint>
#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/argoverse2/page_header.h"
#include "datasets/argoverse2/parquet_metadata.h"

namespace trajbench::argoverse2 {

struct PageLocation {
  PageHeader header;
  uint64_t header_offset = 0;   // file offset of the PageHeader
  uint64_t payload_offset = 0;  // file offset of the compressed_page_size payload bytes
};

absl::StatusOr<std::vector<PageLocation>> ListColumnChunkPages(std::span<const uint8_t> file,
                                                               const ColumnMetaData& column);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_COLUMN_CHUNK_PAGES_H_
