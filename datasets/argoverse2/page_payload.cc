#include "datasets/argoverse2/page_payload.h"

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/page_decompression.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {

absl::StatusOr<std::vector<uint8_t>> ReadUncompressedPage(std::span<const uint8_t> file,
                                                          CompressionCodec codec,
                                                          const PageLocation& page) {
  const PageHeader& header = page.header;
  const uint64_t stored = static_cast<uint64_t>(header.compressed_page_size);
  if (page.payload_offset > file.size() || stored > file.size() - page.payload_offset) {
    return absl::DataLossError(absl::StrCat("offset ", page.payload_offset, ": page payload of ",
                                            stored, " bytes runs past the end of the file"));
  }
  const std::span<const uint8_t> payload =
      file.subspan(static_cast<size_t>(page.payload_offset), static_cast<size_t>(stored));
  if (!header.data_page_header_v2.has_value()) {
    return DecompressPage(codec, payload, header.uncompressed_page_size, page.payload_offset);
  }
  const DataPageHeaderV2& v2 = *header.data_page_header_v2;
  // ParsePageHeader guarantees levels <= both page sizes.
  const size_t levels = static_cast<size_t>(v2.repetition_levels_byte_length) +
                        static_cast<size_t>(v2.definition_levels_byte_length);
  const int64_t values_size = int64_t{header.uncompressed_page_size} - static_cast<int64_t>(levels);
  TRAJBENCH_ASSIGN_OR_RETURN(
      std::vector<uint8_t> values,
      DecompressPage(v2.is_compressed ? codec : CompressionCodec::kUncompressed,
                     payload.subspan(levels), values_size, page.payload_offset + levels));
  std::vector<uint8_t> out(payload.begin(), payload.begin() + levels);
  out.insert(out.end(), values.begin(), values.end());
  return out;
}

}  // namespace trajbench::argoverse2
