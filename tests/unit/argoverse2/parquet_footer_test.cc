#include "datasets/argoverse2/parquet_footer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "datasets/argoverse2/file_bytes.h"

namespace trajbench::argoverse2 {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kCorpus = "../shared/data/parquet";

std::vector<fs::path> FilesWithExtension(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == extension) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// "BYTE_ARRAY/UTF8" style, as the expected.json writes a column's type.
std::string TypeLabel(const SchemaElement& leaf) {
  std::string label = PhysicalTypeName(*leaf.type);
  if (leaf.converted_type.has_value()) {
    label += '/';
    label += ConvertedTypeName(*leaf.converted_type);
  }
  return label;
}

std::string LogicalTypeLabel(const LogicalType& logical) {
  switch (logical.kind) {
    case LogicalTypeKind::kString:
      return "STRING";
    case LogicalTypeKind::kInteger:
      return "INTEGER(" + std::to_string(logical.integer_bit_width) + "," +
             (logical.integer_is_signed ? "true" : "false") + ")";
    default:
      return "kind " + std::to_string(static_cast<int>(logical.kind));
  }
}

TEST(ParquetFooterCorpusTest, MatchesExpectedJsonForEveryFile) {
  if (!fs::exists(kCorpus)) GTEST_SKIP() << kCorpus << " is absent";
  const std::vector<fs::path> files = FilesWithExtension(kCorpus, ".parquet");
  ASSERT_EQ(files.size(), 9u);
  for (const fs::path& path : files) {
    SCOPED_TRACE(path.string());
    fs::path json_path = path;
    json_path.replace_extension(".expected.json");
    std::ifstream json_in(json_path);
    ASSERT_TRUE(json_in) << json_path;
    const nlohmann::json expected = nlohmann::json::parse(json_in);

    absl::StatusOr<std::vector<uint8_t>> bytes = ReadFileBytes(path.string());
    ASSERT_TRUE(bytes.ok()) << bytes.status();
    EXPECT_EQ(bytes->size(), expected["file_size"].get<size_t>());
    absl::StatusOr<FileMetaData> meta = ParseParquetFooter(*bytes, path.string());
    ASSERT_TRUE(meta.ok()) << meta.status();

    EXPECT_EQ(meta->num_rows, 2434);
    EXPECT_EQ(meta->num_rows, expected["num_rows"].get<int64_t>());
    EXPECT_EQ(meta->created_by.value_or(""), expected["created_by"].get<std::string>());
    ASSERT_EQ(meta->row_groups.size(), expected["num_row_groups"].get<size_t>());
    const std::vector<int64_t> group_rows = expected["row_group_num_rows"];
    for (size_t g = 0; g < group_rows.size(); ++g) {
      EXPECT_EQ(meta->row_groups[g].num_rows, group_rows[g]) << "row group " << g;
    }

    const std::vector<std::string> column_order = expected["column_order"];
    ASSERT_EQ(column_order.size(), 18u);
    ASSERT_EQ(meta->schema.size(), 19u);
    EXPECT_EQ(meta->schema[0].num_children.value_or(0), 18);
    for (size_t c = 0; c < column_order.size(); ++c) {
      const std::string& name = column_order[c];
      SCOPED_TRACE(name);
      const SchemaElement& leaf = meta->schema[c + 1];
      const nlohmann::json& column = expected["columns"][name];
      EXPECT_EQ(leaf.name, name);
      EXPECT_EQ(TypeLabel(leaf), column["type"].get<std::string>());
      EXPECT_EQ(RepetitionName(*leaf.repetition_type), column["repetition"].get<std::string>());
      if (column.contains("logical_type")) {
        ASSERT_TRUE(leaf.logical_type.has_value());
        EXPECT_EQ(LogicalTypeLabel(*leaf.logical_type), column["logical_type"].get<std::string>());
      } else {
        EXPECT_FALSE(leaf.logical_type.has_value());
      }

      const nlohmann::json& layout = expected["layout"][name];
      const std::vector<std::string> chunk_encodings = layout["chunk_encodings"];
      const std::set<std::string> expected_encodings(chunk_encodings.begin(),
                                                     chunk_encodings.end());
      for (const RowGroup& group : meta->row_groups) {
        ASSERT_EQ(group.columns.size(), 18u);
        const ColumnMetaData& chunk = *group.columns[c].meta_data;
        EXPECT_EQ(chunk.path_in_schema, std::vector<std::string>{name});
        EXPECT_EQ(CompressionCodecName(chunk.codec), layout["codec"].get<std::string>());
        EXPECT_EQ(PhysicalTypeName(chunk.type), PhysicalTypeName(*leaf.type));
        EXPECT_EQ(chunk.num_values, group.num_rows);
        std::set<std::string> encodings;
        for (Encoding encoding : chunk.encodings) encodings.insert(EncodingName(encoding));
        EXPECT_TRUE(std::includes(expected_encodings.begin(), expected_encodings.end(),
                                  encodings.begin(), encodings.end()));
      }
    }

    const bool parquet_wasm = expected["created_by"].get<std::string>().starts_with("parquet-rs");
    const bool has_arrow_schema =
        std::any_of(meta->key_value_metadata.begin(), meta->key_value_metadata.end(),
                    [](const KeyValue& kv) { return kv.key == "ARROW:schema"; });
    EXPECT_EQ(has_arrow_schema, parquet_wasm);
  }
}

// Files of malformed/ that are broken in the footer or the FileMetaData (see its README).
const char* const kFooterLevelMalformed[] = {
    "m01_too_short.parquet",
    "m02_footer_len_zero.parquet",
    "m03_bad_leading_magic.parquet",
    "m04_bad_trailing_magic.parquet",
    "m05_truncated_tail.parquet",
    "m06_truncated_footer_thrift.parquet",
    "m07_footer_len_past_start.parquet",
    "m08_footer_len_huge.parquet",
    "m09_thrift_invalid_type.parquet",
    "m10_thrift_huge_list.parquet",
};

TEST(ParquetFooterCorpusTest, RejectsFooterLevelMalformedFilesNamingTheFile) {
  const fs::path dir = kCorpus / "malformed";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  for (const char* name : kFooterLevelMalformed) {
    const std::string path = (dir / name).string();
    SCOPED_TRACE(path);
    absl::StatusOr<std::vector<uint8_t>> bytes = ReadFileBytes(path);
    ASSERT_TRUE(bytes.ok()) << bytes.status();
    absl::StatusOr<FileMetaData> meta = ParseParquetFooter(*bytes, path);
    ASSERT_FALSE(meta.ok());
    EXPECT_THAT(meta.status().message(), HasSubstr(path));
  }
}

TEST(ParquetFooterCorpusTest, ReportsTheCauseOfSelectedMalformedFiles) {
  const fs::path dir = kCorpus / "malformed";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"m03_bad_leading_magic.parquet", "leading magic"},
      {"m04_bad_trailing_magic.parquet", "trailing magic"},
      {"m08_footer_len_huge.parquet", "footer length 4294967280"},
      {"m09_thrift_invalid_type.parquet", "invalid type id 15"},
      {"m10_thrift_huge_list.parquet", "FileMetaData.schema"},
  };
  for (const auto& [name, cause] : cases) {
    const std::string path = (dir / name).string();
    absl::StatusOr<std::vector<uint8_t>> bytes = ReadFileBytes(path);
    ASSERT_TRUE(bytes.ok()) << bytes.status();
    absl::StatusOr<FileMetaData> meta = ParseParquetFooter(*bytes, path);
    ASSERT_FALSE(meta.ok()) << path;
    EXPECT_THAT(meta.status().message(), HasSubstr(cause)) << path;
  }
}

// The malformed files broken only inside pages have a valid footer.
TEST(ParquetFooterCorpusTest, AcceptsTheFootersOfPageLevelMalformedFiles) {
  const fs::path dir = kCorpus / "malformed";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  for (const char* name :
       {"m11_page_past_chunk.parquet", "m12_page_past_eof.parquet", "m13_snappy_bad_copy.parquet",
        "m14_snappy_len_mismatch.parquet", "m15_page_header_garbage.parquet",
        "m16_page_num_values_short.parquet", "m17_dict_index_out_of_range.parquet"}) {
    const std::string path = (dir / name).string();
    absl::StatusOr<std::vector<uint8_t>> bytes = ReadFileBytes(path);
    ASSERT_TRUE(bytes.ok()) << bytes.status();
    EXPECT_TRUE(ParseParquetFooter(*bytes, path).ok()) << path;
  }
}

TEST(ParquetFooterTest, RejectsAFileThatIsOnlyMagic) {
  const std::vector<uint8_t> file = {'P',  'A',  'R', '1', 0x05, 0x00,
                                     0x00, 0x00, 'P', 'A', 'R',  '1'};
  absl::StatusOr<FileMetaData> meta = ParseParquetFooter(file, "tiny.parquet");
  ASSERT_FALSE(meta.ok());
  EXPECT_THAT(meta.status().message(), HasSubstr("tiny.parquet"));
  EXPECT_THAT(meta.status().message(), HasSubstr("footer length 5"));
}

// A hand-built minimal file: no row groups, a root with one INT64 leaf "x".
TEST(ParquetFooterTest, ParsesAHandBuiltFooter) {
  const std::vector<uint8_t> metadata = {
      0x15, 0x02,                               // 1: version 1
      0x19, 0x2C,                               // 2: schema, list of 2 structs
      0x48, 0x01, 'r',  0x15, 0x02, 0x00,       //   {4: "r", 5: num_children 1}
      0x15, 0x04, 0x25, 0x00, 0x18, 0x01, 'x',  //   {1: INT64, 3: REQUIRED, 4: "x",
      0x6C, 0x1C, 0x00, 0x00, 0x00,             //    10: logicalType {1: STRING {}}}
      0x16, 0x00,                               // 3: num_rows 0
      0x19, 0x0C,                               // 4: row_groups, empty list
      0x68, 0x02, 'm',  'e',                    // 10 (unknown): binary, skipped
      0x00};
  std::vector<uint8_t> file = {'P', 'A', 'R', '1'};
  file.insert(file.end(), metadata.begin(), metadata.end());
  const uint32_t length = metadata.size();
  for (int i = 0; i < 4; ++i) file.push_back(static_cast<uint8_t>(length >> (8 * i)));
  file.insert(file.end(), {'P', 'A', 'R', '1'});

  absl::StatusOr<FileMetaData> meta = ParseParquetFooter(file, "hand.parquet");
  ASSERT_TRUE(meta.ok()) << meta.status();
  EXPECT_EQ(meta->version, 1);
  EXPECT_EQ(meta->num_rows, 0);
  EXPECT_TRUE(meta->row_groups.empty());
  ASSERT_EQ(meta->schema.size(), 2u);
  EXPECT_EQ(meta->schema[0].name, "r");
  EXPECT_EQ(meta->schema[1].name, "x");
  EXPECT_EQ(meta->schema[1].type, PhysicalType::kInt64);
  EXPECT_EQ(meta->schema[1].repetition_type, Repetition::kRequired);
  ASSERT_TRUE(meta->schema[1].logical_type.has_value());
  EXPECT_EQ(meta->schema[1].logical_type->kind, LogicalTypeKind::kString);
  EXPECT_FALSE(meta->created_by.has_value());

  // Dropping the required num_rows (bytes 0x16 0x00) and re-basing row_groups' delta 1 -> 4.
  std::vector<uint8_t> broken = file;
  const size_t num_rows_at = 4 + 22;
  ASSERT_EQ(broken[num_rows_at], 0x16);
  broken.erase(broken.begin() + num_rows_at, broken.begin() + num_rows_at + 2);
  broken[num_rows_at] = 0x29;  // field 4 (delta 2 from field 2), list
  const uint32_t broken_length = length - 2;
  for (int i = 0; i < 4; ++i) {
    broken[broken.size() - 8 + i] = static_cast<uint8_t>(broken_length >> (8 * i));
  }
  absl::StatusOr<FileMetaData> missing = ParseParquetFooter(broken, "hand.parquet");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.status().message(), HasSubstr("lacks required field 3"));
}

}  // namespace
}  // namespace trajbench::argoverse2
