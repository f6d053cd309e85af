#include "datasets/argoverse2/column_chunk_pages.h"

#include <algorithm>
#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "datasets/argoverse2/byte_reader.h"
#include "datasets/argoverse2/thrift_struct.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

absl::StatusOr<std::vector<PageLocation>> ListPages(std::span<const uint8_t> file,
                                                    const ColumnMetaData& column) {
  const int64_t start = column.dictionary_page_offset.value_or(0) > 0
                            ? std::min(*column.dictionary_page_offset, column.data_page_offset)
                            : column.data_page_offset;
  const int64_t size = column.total_compressed_size;
  const int64_t file_size = static_cast<int64_t>(file.size());
  if (start < 0 || size < 0 || start > file_size || size > file_size - start) {
    return absl::DataLossError(
        absl::StrCat("chunk [", start, ", +", size, ") outside the file of ", file_size, " bytes"));
  }
  ByteReader reader(file.subspan(static_cast<size_t>(start), static_cast<size_t>(size)),
                    static_cast<uint64_t>(start));
  std::vector<PageLocation> pages;
  int64_t data_values = 0;
  bool has_data_page = false;
  while (reader.remaining() > 0) {
    PageLocation page;
    page.header_offset = reader.offset();
    TRAJBENCH_ASSIGN_OR_RETURN(page.header, ParsePageHeader(reader));
    page.payload_offset = reader.offset();
    const int32_t payload = page.header.compressed_page_size;
    if (static_cast<size_t>(payload) > reader.remaining()) {
      return absl::DataLossError(absl::StrCat("offset ", page.header_offset, ": page payload of ",
                                              payload, " bytes at offset ", page.payload_offset,
                                              " runs past the chunk end at offset ", start + size));
    }
    TRAJBENCH_RETURN_IF_ERROR(reader.Skip(static_cast<size_t>(payload)));
    switch (page.header.type) {
      case PageType::kDictionaryPage:
        if (!pages.empty()) {
          return absl::DataLossError(
              absl::StrCat("offset ", page.header_offset, ": dictionary page after other pages"));
        }
        break;
      case PageType::kDataPage:
        has_data_page = true;
        data_values += page.header.data_page_header->num_values;
        break;
      case PageType::kDataPageV2:
        has_data_page = true;
        data_values += page.header.data_page_header_v2->num_values;
        break;
      default:
        break;
    }
    pages.push_back(std::move(page));
  }
  if (!has_data_page) return absl::DataLossError("chunk without a data page");
  if (data_values != column.num_values) {
    return absl::DataLossError(absl::StrCat("data pages hold ", data_values,
                                            " values, ColumnMetaData.num_values says ",
                                            column.num_values));
  }
  return pages;
}

}  // namespace

absl::StatusOr<std::vector<PageLocation>> ListColumnChunkPages(std::span<const uint8_t> file,
                                                               const ColumnMetaData& column) {
  absl::StatusOr<std::vector<PageLocation>> pages = ListPages(file, column);
  if (!pages.ok()) {
    return WithContext(pages.status(),
                       absl::StrCat("column ", absl::StrJoin(column.path_in_schema, ".")));
  }
  return pages;
}

}  // namespace trajbench::argoverse2
