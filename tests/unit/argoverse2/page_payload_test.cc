#include "datasets/argoverse2/page_payload.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "datasets/argoverse2/file_bytes.h"
#include "datasets/argoverse2/parquet_footer.h"

namespace trajbench::argoverse2 {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kCorpus = "../shared/data/parquet";

// Decompresses every page of `path`; the first failure, if any.
absl::Status DecompressEveryPage(const std::string& path, int* page_count) {
  absl::StatusOr<std::vector<uint8_t>> bytes = ReadFileBytes(path);
  if (!bytes.ok()) return bytes.status();
  absl::StatusOr<FileMetaData> meta = ParseParquetFooter(*bytes, path);
  if (!meta.ok()) return meta.status();
  for (const RowGroup& group : meta->row_groups) {
    for (const ColumnChunk& chunk : group.columns) {
      absl::StatusOr<std::vector<PageLocation>> pages =
          ListColumnChunkPages(*bytes, *chunk.meta_data);
      if (!pages.ok()) return pages.status();
      for (const PageLocation& page : *pages) {
        absl::StatusOr<std::vector<uint8_t>> data =
            ReadUncompressedPage(*bytes, chunk.meta_data->codec, page);
        if (!data.ok()) return data.status();
        if (data->size() != static_cast<size_t>(page.header.uncompressed_page_size)) {
          return absl::InternalError("wrong size");
        }
        ++*page_count;
      }
    }
  }
  return absl::OkStatus();
}

TEST(ReadUncompressedPageCorpusTest, DecompressesEveryPageOfEveryFile) {
  if (!fs::exists(kCorpus)) GTEST_SKIP() << kCorpus << " is absent";
  int files = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus)) {
    if (entry.path().extension() != ".parquet") continue;
    ++files;
    int pages = 0;
    absl::Status status = DecompressEveryPage(entry.path().string(), &pages);
    EXPECT_TRUE(status.ok()) << status;
    EXPECT_GE(pages, 18) << entry.path();
  }
  EXPECT_EQ(files, 9);
}

TEST(ReadUncompressedPageCorpusTest, RejectsTheBrokenSnappyPages) {
  const fs::path dir = kCorpus / "malformed";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  int pages = 0;
  absl::Status bad_copy =
      DecompressEveryPage((dir / "m13_snappy_bad_copy.parquet").string(), &pages);
  ASSERT_FALSE(bad_copy.ok());
  EXPECT_THAT(bad_copy.message(), HasSubstr("SNAPPY page: invalid stream"));
  absl::Status mismatch =
      DecompressEveryPage((dir / "m14_snappy_len_mismatch.parquet").string(), &pages);
  ASSERT_FALSE(mismatch.ok());
  EXPECT_THAT(mismatch.message(), HasSubstr("preamble says 18487 bytes, page header says 19487"));
}

// DATA_PAGE_V2 with is_compressed = false: levels and values are stored as they are.
TEST(ReadUncompressedPageTest, V2LevelsStayUncompressed) {
  const std::vector<uint8_t> file = {0, 0, 0, 0, 0xAA, 0xBB, 0x05, 0x10, 'h', 'e', 'l', 'l', 'o'};
  PageLocation page;
  page.payload_offset = 4;
  page.header.type = PageType::kDataPageV2;
  page.header.compressed_page_size = 9;
  page.header.uncompressed_page_size = 7;
  page.header.data_page_header_v2 = DataPageHeaderV2{};
  page.header.data_page_header_v2->definition_levels_byte_length = 2;
  // Compressed values after 2 level bytes: a SNAPPY stream of "hello".
  absl::StatusOr<std::vector<uint8_t>> out =
      ReadUncompressedPage(file, CompressionCodec::kSnappy, page);
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(*out, (std::vector<uint8_t>{0xAA, 0xBB, 'h', 'e', 'l', 'l', 'o'}));

  page.header.data_page_header_v2->is_compressed = false;
  page.header.uncompressed_page_size = 9;
  out = ReadUncompressedPage(file, CompressionCodec::kSnappy, page);
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(out->size(), 9u);
  EXPECT_EQ((*out)[2], 0x05);
}

TEST(ReadUncompressedPageTest, RejectsPayloadPastTheFile) {
  const std::vector<uint8_t> file = {0, 0, 0, 0, 1, 2};
  PageLocation page;
  page.payload_offset = 4;
  page.header.compressed_page_size = 3;
  page.header.uncompressed_page_size = 3;
  page.header.data_page_header = DataPageHeader{};
  EXPECT_FALSE(ReadUncompressedPage(file, CompressionCodec::kUncompressed, page).ok());
}

}  // namespace
}  // namespace trajbench::argoverse2
