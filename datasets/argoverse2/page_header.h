// Parquet PageHeader (the Thrift struct in front of every page) and its parser.
//
// ParsePageHeader decodes one PageHeader at the reader's position and leaves the reader just past
// it, at the page's (possibly compressed) payload. It checks what the header alone can tell: the
// required fields, non-negative sizes and counts, the sub-header that the page type requires, and
// for DATA_PAGE_V2 that the level byte lengths fit within compressed_page_size. Errors name the
// file offset and the field. Statistics and unknown fields are skipped; crc is kept, not checked.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_PAGE_HEADER_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_PAGE_HEADER_H_

#include <cstdint>
#include <optional>

#include "absl/status/statusor.h"
#include "datasets/argoverse2/byte_reader.h"
#include "datasets/argoverse2/parquet_types.h"

namespace trajbench::argoverse2 {

struct DataPageHeader {
  int32_t num_values = 0;
  Encoding encoding = Encoding::kPlain;
  Encoding definition_level_encoding = Encoding::kRle;
  Encoding repetition_level_encoding = Encoding::kRle;
};

struct DictionaryPageHeader {
  int32_t num_values = 0;
  Encoding encoding = Encoding::kPlain;
  std::optional<bool> is_sorted;
};

struct DataPageHeaderV2 {
  int32_t num_values = 0;
  int32_t num_nulls = 0;
  int32_t num_rows = 0;
  Encoding encoding = Encoding::kPlain;
  int32_t definition_levels_byte_length = 0;
  int32_t repetition_levels_byte_length = 0;
  bool is_compressed = true;  // the specification's default when the field is absent
};

struct PageHeader {
  PageType type = PageType::kDataPage;
  int32_t uncompressed_page_size = 0;
  int32_t compressed_page_size = 0;
  std::optional<int32_t> crc;
  std::optional<DataPageHeader> data_page_header;
  std::optional<DictionaryPageHeader> dictionary_page_header;
  std::optional<DataPageHeaderV2> data_page_header_v2;
};

absl::StatusOr<PageHeader> ParsePageHeader(ByteReader& reader);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_PAGE_HEADER_H_
