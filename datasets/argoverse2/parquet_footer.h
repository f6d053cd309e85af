// Locating and validating the footer of a whole Parquet file held in memory.
//
// A Parquet file is "PAR1" <column chunks> <FileMetaData> <4-byte LE length of FileMetaData>
// "PAR1". ParseParquetFooter checks both magics, that the length leaves room for the leading magic,
// parses the FileMetaData (reading nothing outside it) and checks that it fits the file: a schema
// tree that is consistent (the root's descendants are exactly the remaining elements), every row
// group with one chunk per leaf column, non-negative counts, row-group rows adding up to num_rows,
// and every column chunk's byte range [start, start + total_compressed_size) lying between the
// leading magic and the FileMetaData. Every error starts with `file_name`.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_FOOTER_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_FOOTER_H_

#include <cstdint>
#include <span>
#include <string>

#include "absl/status/statusor.h"
#include "datasets/argoverse2/parquet_metadata.h"

namespace trajbench::argoverse2 {

absl::StatusOr<FileMetaData> ParseParquetFooter(std::span<const uint8_t> file,
                                                const std::string& file_name);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_FOOTER_H_
