#include "datasets/argoverse2/column_chunk_pages.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "datasets/argoverse2/file_bytes.h"
#include "datasets/argoverse2/parquet_footer.h"

namespace trajbench::argoverse2 {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kCorpus = "../shared/data/parquet";

// Page counts by type and the largest number of data pages in one chunk, per column, compared
// with the expected.json `layout` (page_types, max_data_pages_per_chunk, v2_is_compressed).
TEST(ListColumnChunkPagesCorpusTest, MatchesTheExpectedLayout) {
  if (!fs::exists(kCorpus)) GTEST_SKIP() << kCorpus << " is absent";
  int files = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus)) {
    if (entry.path().extension() != ".parquet") continue;
    ++files;
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    fs::path json_path = entry.path();
    json_path.replace_extension(".expected.json");
    std::ifstream json_in(json_path);
    ASSERT_TRUE(json_in);
    const nlohmann::json expected = nlohmann::json::parse(json_in);
    absl::StatusOr<std::vector<uint8_t>> bytes = ReadFileBytes(path);
    ASSERT_TRUE(bytes.ok()) << bytes.status();
    absl::StatusOr<FileMetaData> meta = ParseParquetFooter(*bytes, path);
    ASSERT_TRUE(meta.ok()) << meta.status();

    for (size_t c = 0; c + 1 < meta->schema.size(); ++c) {
      const std::string& name = meta->schema[c + 1].name;
      SCOPED_TRACE(name);
      const nlohmann::json& layout = expected["layout"][name];
      std::map<std::string, int> page_types;
      int max_data_pages = 0;
      std::vector<bool> v2_flags;
      for (const RowGroup& group : meta->row_groups) {
        absl::StatusOr<std::vector<PageLocation>> pages =
            ListColumnChunkPages(*bytes, *group.columns[c].meta_data);
        ASSERT_TRUE(pages.ok()) << pages.status();
        int data_pages = 0;
        for (const PageLocation& page : *pages) {
          ++page_types[PageTypeName(page.header.type)];
          if (page.header.type == PageType::kDataPage ||
              page.header.type == PageType::kDataPageV2) {
            ++data_pages;
          }
          if (page.header.data_page_header_v2.has_value()) {
            const bool flag = page.header.data_page_header_v2->is_compressed;
            if (std::find(v2_flags.begin(), v2_flags.end(), flag) == v2_flags.end()) {
              v2_flags.push_back(flag);
            }
          }
          EXPECT_FALSE(page.header.crc.has_value());
        }
        max_data_pages = std::max(max_data_pages, data_pages);
      }
      const std::map<std::string, int> expected_page_types = layout["page_types"];
      EXPECT_EQ(page_types, expected_page_types);
      EXPECT_EQ(max_data_pages, layout["max_data_pages_per_chunk"].get<int>());
      if (layout.contains("v2_is_compressed")) {
        std::vector<bool> expected_flags = layout["v2_is_compressed"];
        std::sort(expected_flags.begin(), expected_flags.end());
        std::sort(v2_flags.begin(), v2_flags.end());
        EXPECT_EQ(v2_flags, expected_flags);
      }
    }
  }
  EXPECT_EQ(files, 9);
}

absl::Status FirstPageLevelError(const std::string& path) {
  absl::StatusOr<std::vector<uint8_t>> bytes = ReadFileBytes(path);
  if (!bytes.ok()) return bytes.status();
  absl::StatusOr<FileMetaData> meta = ParseParquetFooter(*bytes, path);
  if (!meta.ok()) return meta.status();
  for (const RowGroup& group : meta->row_groups) {
    for (const ColumnChunk& chunk : group.columns) {
      absl::StatusOr<std::vector<PageLocation>> pages =
          ListColumnChunkPages(*bytes, *chunk.meta_data);
      if (!pages.ok()) return pages.status();
    }
  }
  return absl::OkStatus();
}

TEST(ListColumnChunkPagesCorpusTest, RejectsMalformedPageHeaders) {
  const fs::path dir = kCorpus / "malformed";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"m11_page_past_chunk.parquet", "column position_x: offset"},
      {"m12_page_past_eof.parquet", "column velocity_y: offset"},
      {"m15_page_header_garbage.parquet", "column heading"},
      {"m16_page_num_values_short.parquet", "column timestep: data pages hold 2000 values"},
  };
  for (const auto& [name, cause] : cases) {
    absl::Status status = FirstPageLevelError((dir / name).string());
    ASSERT_FALSE(status.ok()) << name;
    EXPECT_THAT(status.message(), HasSubstr(cause)) << name;
  }
}

// Broken inside page payloads, which this layer does not decode.
TEST(ListColumnChunkPagesCorpusTest, PayloadLevelMalformedFilesPassThisLayer) {
  const fs::path dir = kCorpus / "malformed";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  for (const char* name : {"m13_snappy_bad_copy.parquet", "m14_snappy_len_mismatch.parquet",
                           "m17_dict_index_out_of_range.parquet"}) {
    EXPECT_TRUE(FirstPageLevelError((dir / name).string()).ok()) << name;
  }
}

// A hand-built chunk: one v1 data page of 3 values with a 2-byte payload, at file offset 4.
std::vector<uint8_t> OnePageFile(uint8_t num_values_zigzag, uint8_t size_zigzag) {
  std::vector<uint8_t> file = {'P', 'A', 'R', '1'};
  const std::vector<uint8_t> header = {
      0x15, 0x00, 0x15, size_zigzag, 0x15, size_zigzag, 0x2C, 0x15, num_values_zigzag,
      0x15, 0x00, 0x15, 0x06,        0x15, 0x06,        0x00, 0x00};
  file.insert(file.end(), header.begin(), header.end());
  file.insert(file.end(), {0xAB, 0xCD});
  return file;
}

ColumnMetaData OnePageColumn(int64_t num_values, int64_t size) {
  ColumnMetaData column;
  column.path_in_schema = {"a", "b"};
  column.num_values = num_values;
  column.data_page_offset = 4;
  column.total_compressed_size = size;
  return column;
}

TEST(ListColumnChunkPagesTest, ListsAHandBuiltPage) {
  const std::vector<uint8_t> file = OnePageFile(0x06, 0x04);  // 3 values, 2 bytes
  absl::StatusOr<std::vector<PageLocation>> pages =
      ListColumnChunkPages(file, OnePageColumn(3, 19));
  ASSERT_TRUE(pages.ok()) << pages.status();
  ASSERT_EQ(pages->size(), 1u);
  EXPECT_EQ((*pages)[0].header_offset, 4u);
  EXPECT_EQ((*pages)[0].payload_offset, 21u);
  EXPECT_EQ((*pages)[0].header.data_page_header->num_values, 3);
}

TEST(ListColumnChunkPagesTest, RejectsPayloadPastTheChunk) {
  const std::vector<uint8_t> file = OnePageFile(0x06, 0x06);  // claims 3 payload bytes
  absl::StatusOr<std::vector<PageLocation>> pages =
      ListColumnChunkPages(file, OnePageColumn(3, 19));
  ASSERT_FALSE(pages.ok());
  EXPECT_THAT(pages.status().message(), HasSubstr("column a.b: offset 4"));
}

TEST(ListColumnChunkPagesTest, RejectsValueCountMismatch) {
  const std::vector<uint8_t> file = OnePageFile(0x06, 0x04);
  EXPECT_FALSE(ListColumnChunkPages(file, OnePageColumn(4, 19)).ok());
}

TEST(ListColumnChunkPagesTest, RejectsChunkOutsideTheFile) {
  const std::vector<uint8_t> file = OnePageFile(0x06, 0x04);
  EXPECT_FALSE(ListColumnChunkPages(file, OnePageColumn(3, 20)).ok());
  ColumnMetaData negative = OnePageColumn(3, 19);
  negative.data_page_offset = -1;
  EXPECT_FALSE(ListColumnChunkPages(file, negative).ok());
}

TEST(ListColumnChunkPagesTest, RejectsChunkWithoutDataPage) {
  const std::vector<uint8_t> file = OnePageFile(0x06, 0x04);
  EXPECT_FALSE(ListColumnChunkPages(file, OnePageColumn(0, 0)).ok());
}

}  // namespace
}  // namespace trajbench::argoverse2
