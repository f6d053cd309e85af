// Decodes the pages of one leaf column, chunk after chunk (row group after row group), into a
// ParquetColumn (see parquet_table.h for its contract).
//
// Per chunk: BeginChunk, then every page in order as ListColumnChunkPages lists it, with the bytes
// that ReadUncompressedPage returns, then EndChunk. Supported: an optional PLAIN (or
// PLAIN_DICTIONARY) dictionary page, which may be empty; DATA_PAGE and DATA_PAGE_V2 with value
// encodings PLAIN, RLE_DICTIONARY / PLAIN_DICTIONARY (a chunk may fall back from dictionary to
// PLAIN part-way), RLE (BOOLEAN, with its 4-byte length prefix), DELTA_BINARY_PACKED (INT32,
// INT64), DELTA_LENGTH_BYTE_ARRAY and DELTA_BYTE_ARRAY (BYTE_ARRAY). Index pages are skipped.
// Other encodings are refused as unsupported.
//
// Checks: levels within their maxima; dictionary indices within the dictionary; every page's
// value section holding as many values as its non-null levels; DATA_PAGE_V2 num_rows (and, for
// flat columns, num_nulls) agreeing with the levels; a chunk's rows (levels of flat columns,
// repetition level 0 of lists) adding up to the row group's num_rows; a list chunk starting a
// new row. Errors name the file offset; the caller adds the column, row group and page.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_COLUMN_DECODER_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_COLUMN_DECODER_H_

#include <cstdint>
#include <span>
#include <vector>

#include "absl/status/status.h"
#include "datasets/argoverse2/column_layout.h"
#include "datasets/argoverse2/page_header.h"
#include "datasets/argoverse2/parquet_table.h"

namespace trajbench::argoverse2 {

// A page may not declare more values than this (bounds what a forged header can allocate).
inline constexpr int64_t kMaxPageValues = int64_t{1} << 26;

class ColumnDecoder {
 public:
  explicit ColumnDecoder(const ColumnLayout& layout);

  // Starts the chunk of a row group of `num_rows` rows whose metadata announces `num_values`
  // values (a capacity hint); forgets the previous chunk's dictionary.
  absl::Status BeginChunk(int64_t num_rows, int64_t num_values);
  // One uncompressed page; `offset` is the file offset of the page payload.
  absl::Status AddPage(const PageHeader& header, std::span<const uint8_t> page, uint64_t offset);
  absl::Status EndChunk();

  // The column decoded so far, its LIST offsets closed; the decoder must not be used afterwards.
  ParquetColumn Finish() &&;

 private:
  absl::Status AddDictionaryPage(const PageHeader& header, std::span<const uint8_t> page,
                                 uint64_t offset);
  absl::Status AddDataPage(const PageHeader& header, std::span<const uint8_t> page,
                           uint64_t offset);
  template <typename T>
  absl::Status DecodeValues(Encoding encoding, std::span<const uint8_t> data, uint64_t offset,
                            size_t count, std::vector<T>& out);
  template <typename T>
  absl::Status AppendSlots(std::vector<T>& decoded, std::vector<T>& values);

  ColumnLayout layout_;
  ParquetColumn column_;
  ColumnValues dictionary_;
  ColumnValues scratch_;
  bool has_dictionary_ = false;
  int64_t chunk_rows_ = 0;
  int64_t rows_seen_ = 0;
  bool row_open_ = false;  // lists: a row of this chunk has started
  size_t slots_ = 0;
  std::vector<uint32_t> repetition_levels_;
  std::vector<uint32_t> definition_levels_;
  std::vector<uint32_t> indices_;
};

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_COLUMN_DECODER_H_
