#include "datasets/argoverse2/dictionary_indices.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "datasets/argoverse2/column_chunk_pages.h"
#include "datasets/argoverse2/file_bytes.h"
#include "datasets/argoverse2/page_payload.h"
#include "datasets/argoverse2/parquet_footer.h"
#include "datasets/argoverse2/rle_hybrid.h"

namespace trajbench::argoverse2 {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(DecodeDictionaryIndicesTest, DecodesBitWidthThenRuns) {
  // Bit width 3, then the spec's bit-packed group 0..7.
  const std::vector<uint8_t> data = {0x03, 0x03, 0x88, 0xC6, 0xFA};
  std::vector<uint32_t> out(8);
  ASSERT_TRUE(DecodeDictionaryIndices(data, 0, 8, out).ok());
  EXPECT_THAT(out, ElementsAre(0, 1, 2, 3, 4, 5, 6, 7));
}

TEST(DecodeDictionaryIndicesTest, BitWidthZeroMeansIndexZero) {
  const std::vector<uint8_t> data = {0x00, 0x08};  // RLE run of 4
  std::vector<uint32_t> out(4);
  ASSERT_TRUE(DecodeDictionaryIndices(data, 0, 1, out).ok());
  EXPECT_THAT(out, ElementsAre(0, 0, 0, 0));
}

TEST(DecodeDictionaryIndicesTest, RejectsIndexOutsideTheDictionary) {
  const std::vector<uint8_t> data = {0x03, 0x03, 0x88, 0xC6, 0xFA};
  std::vector<uint32_t> out(8);
  absl::Status status = DecodeDictionaryIndices(data, 100, 7, out);
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.message(), HasSubstr("dictionary index 7 is 7, the dictionary has 7"));
}

TEST(DecodeDictionaryIndicesTest, RejectsBadBitWidthAndMissingData) {
  std::vector<uint32_t> out(1);
  EXPECT_FALSE(DecodeDictionaryIndices(std::vector<uint8_t>{33, 0x02, 0}, 0, 1, out).ok());
  EXPECT_FALSE(DecodeDictionaryIndices(std::vector<uint8_t>{}, 0, 1, out).ok());
  EXPECT_FALSE(DecodeDictionaryIndices(std::vector<uint8_t>{0x02}, 0, 4, out).ok());
}

// object_category, row group 0, first data page: OPTIONAL (4-byte-prefixed definition levels of
// bit width 1), then dictionary indices.
absl::Status DecodeFirstObjectCategoryPage(const std::string& path) {
  absl::StatusOr<std::vector<uint8_t>> bytes = ReadFileBytes(path);
  if (!bytes.ok()) return bytes.status();
  absl::StatusOr<FileMetaData> meta = ParseParquetFooter(*bytes, path);
  if (!meta.ok()) return meta.status();
  const ColumnMetaData& column = *meta->row_groups[0].columns[3].meta_data;
  if (column.path_in_schema != std::vector<std::string>{"object_category"}) {
    return absl::InternalError("column 3 is not object_category");
  }
  absl::StatusOr<std::vector<PageLocation>> pages = ListColumnChunkPages(*bytes, column);
  if (!pages.ok()) return pages.status();
  if (pages->size() < 2 || !(*pages)[0].header.dictionary_page_header.has_value() ||
      !(*pages)[1].header.data_page_header.has_value()) {
    return absl::InternalError("expected a dictionary page and a v1 data page");
  }
  const size_t dictionary_size =
      static_cast<size_t>((*pages)[0].header.dictionary_page_header->num_values);
  const PageLocation& page = (*pages)[1];
  absl::StatusOr<std::vector<uint8_t>> data = ReadUncompressedPage(*bytes, column.codec, page);
  if (!data.ok()) return data.status();
  const uint32_t levels_length = (*data)[0] | (*data)[1] << 8 | (*data)[2] << 16 | (*data)[3] << 24;
  if (levels_length > data->size() - 4) return absl::InternalError("bad level length");
  std::vector<uint32_t> levels(static_cast<size_t>(page.header.data_page_header->num_values));
  RleHybridDecoder level_decoder(std::span<const uint8_t>(*data).subspan(4, levels_length), 1);
  if (absl::Status status = level_decoder.Decode(levels); !status.ok()) return status;
  std::vector<uint32_t> indices(static_cast<size_t>(std::count(levels.begin(), levels.end(), 1u)));
  return DecodeDictionaryIndices(std::span<const uint8_t>(*data).subspan(4 + levels_length),
                                 page.payload_offset + 4 + levels_length, dictionary_size, indices);
}

TEST(DecodeDictionaryIndicesCorpusTest, AcceptsTheBaseFileAndRejectsM17) {
  const fs::path corpus = "../shared/data/parquet";
  if (!fs::exists(corpus)) GTEST_SKIP() << corpus << " is absent";
  absl::Status base = DecodeFirstObjectCategoryPage(
      (corpus / "a2_pw_uncompressed_dictfallback_v1_rg500_smallpages_nullsB.parquet").string());
  EXPECT_TRUE(base.ok()) << base;
  absl::Status broken = DecodeFirstObjectCategoryPage(
      (corpus / "malformed/m17_dict_index_out_of_range.parquet").string());
  ASSERT_FALSE(broken.ok());
  EXPECT_THAT(broken.message(), HasSubstr("dictionary index 0 is 3, the dictionary has 3 entries"));
}

}  // namespace
}  // namespace trajbench::argoverse2
