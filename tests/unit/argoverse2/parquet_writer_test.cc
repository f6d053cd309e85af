#include "datasets/argoverse2/parquet_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "datasets/argoverse2/byte_reader.h"
#include "datasets/argoverse2/column_chunk_pages.h"
#include "datasets/argoverse2/file_bytes.h"
#include "datasets/argoverse2/page_decompression.h"
#include "datasets/argoverse2/parquet_footer.h"
#include "datasets/argoverse2/parquet_metadata.h"
#include "datasets/argoverse2/parquet_table.h"
#include "datasets/argoverse2/plain_decoder.h"
#include "datasets/argoverse2/rle_hybrid.h"
#include "datasets/argoverse2/row_dump.h"
#include "datasets/argoverse2/sha256.h"

namespace trajbench::argoverse2 {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::ElementsAreArray;
using ::testing::HasSubstr;

ParquetTable MakeTable(int64_t num_rows, std::vector<ParquetColumn> columns,
                       std::string source = "") {
  ParquetTable table;
  table.source = std::move(source);
  table.num_rows = num_rows;
  table.columns = std::move(columns);
  return table;
}

ParquetWriteOptions Uncompressed() { return {.codec = CompressionCodec::kUncompressed}; }

std::vector<uint8_t> Encode(const ParquetTable& table, const ParquetWriteOptions& options = {}) {
  absl::StatusOr<std::vector<uint8_t>> bytes = EncodeParquet(table, options);
  EXPECT_TRUE(bytes.ok()) << bytes.status();
  return bytes.ok() ? *bytes : std::vector<uint8_t>{};
}

std::vector<uint8_t> Slice(const std::vector<uint8_t>& bytes, size_t begin, size_t size) {
  if (begin + size > bytes.size()) return {};
  return std::vector<uint8_t>(bytes.begin() + begin, bytes.begin() + begin + size);
}

// The single data page of column `c`, decompressed with the existing foundations.
struct DecodedPage {
  PageHeader header;
  std::vector<uint8_t> payload;
  uint64_t payload_offset = 0;
};

DecodedPage ReadOnlyPage(const std::vector<uint8_t>& file, const FileMetaData& meta, size_t c) {
  const ColumnMetaData& column = *meta.row_groups.at(0).columns.at(c).meta_data;
  absl::StatusOr<std::vector<PageLocation>> pages = ListColumnChunkPages(file, column);
  EXPECT_TRUE(pages.ok()) << pages.status();
  if (!pages.ok() || pages->size() != 1) {
    ADD_FAILURE() << "expected one page";
    return {};
  }
  const PageLocation& page = pages->front();
  absl::StatusOr<std::vector<uint8_t>> payload = DecompressPage(
      column.codec,
      std::span<const uint8_t>(file).subspan(page.payload_offset, page.header.compressed_page_size),
      page.header.uncompressed_page_size, page.payload_offset);
  EXPECT_TRUE(payload.ok()) << payload.status();
  return {.header = page.header,
          .payload = payload.ok() ? *payload : std::vector<uint8_t>{},
          .payload_offset = page.payload_offset};
}

// Levels behind their 4-byte length prefix at payload[*position], advancing *position.
std::vector<uint32_t> DecodeLevels(const std::vector<uint8_t>& payload, size_t& position,
                                   int bit_width, size_t count) {
  ByteReader reader(std::span<const uint8_t>(payload).subspan(position));
  const uint32_t length = *reader.ReadFixed32();
  std::vector<uint32_t> levels(count);
  RleHybridDecoder decoder(std::span<const uint8_t>(payload).subspan(position + 4, length),
                           bit_width);
  EXPECT_TRUE(decoder.Decode(levels).ok());
  position += 4 + length;
  return levels;
}

FileMetaData Footer(const std::vector<uint8_t>& file) {
  absl::StatusOr<FileMetaData> meta = ParseParquetFooter(file, "written");
  EXPECT_TRUE(meta.ok()) << meta.status();
  return meta.ok() ? *meta : FileMetaData{};
}

// Hand-derived from the format: PageHeader {1: type 0, 2: 14, 3: 14, 5: DataPageHeader {1: 2,
// 2: PLAIN 0, 3: RLE 3, 4: RLE 3}} = 15 00 15 1C 15 1C 2C 15 04 15 00 15 06 15 06 00 00; payload =
// definition levels [1, 0] (length 2: one bit-packed group 0x03, bits 0b01) + PLAIN int64 5.
TEST(EncodeParquetTest, WritesTheHandDerivedBytesOfAnOptionalInt64Page) {
  ParquetTable table = MakeTable(2, {MakeInt64Column("x", {5, std::nullopt})});
  const std::vector<uint8_t> file = Encode(table, Uncompressed());
  ASSERT_GT(file.size(), 43u);
  EXPECT_THAT(Slice(file, 0, 4), ElementsAre('P', 'A', 'R', '1'));
  EXPECT_THAT(Slice(file, 4, 31),
              ElementsAre(0x15, 0x00, 0x15, 0x1C, 0x15, 0x1C, 0x2C, 0x15, 0x04, 0x15, 0x00, 0x15,
                          0x06, 0x15, 0x06, 0x00, 0x00,                      // page header
                          0x02, 0x00, 0x00, 0x00, 0x03, 0x01,                // levels
                          0x05, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00));  // value
  EXPECT_THAT(Slice(file, file.size() - 4, 4), ElementsAre('P', 'A', 'R', '1'));
  const std::vector<uint8_t> length = Slice(file, file.size() - 8, 4);
  const uint32_t footer_length =
      length[0] | (length[1] << 8) | (length[2] << 16) | (length[3] << 24);
  EXPECT_EQ(footer_length, file.size() - 8 - 35);

  const FileMetaData meta = Footer(file);
  EXPECT_EQ(meta.version, 1);
  EXPECT_EQ(meta.num_rows, 2);
  EXPECT_EQ(meta.created_by, "trajbench");
  ASSERT_EQ(meta.schema.size(), 2u);
  EXPECT_EQ(meta.schema[0].name, "schema");
  EXPECT_EQ(meta.schema[0].num_children, 1);
  EXPECT_EQ(meta.schema[1].name, "x");
  EXPECT_EQ(meta.schema[1].type, PhysicalType::kInt64);
  EXPECT_EQ(meta.schema[1].repetition_type, Repetition::kOptional);
  EXPECT_FALSE(meta.schema[1].converted_type.has_value());
  ASSERT_EQ(meta.row_groups.size(), 1u);
  EXPECT_EQ(meta.row_groups[0].num_rows, 2);
  EXPECT_EQ(meta.row_groups[0].total_byte_size, 31);
  const ColumnMetaData& column = *meta.row_groups[0].columns.at(0).meta_data;
  EXPECT_EQ(column.type, PhysicalType::kInt64);
  EXPECT_THAT(column.path_in_schema, ElementsAre("x"));
  EXPECT_THAT(column.encodings, ElementsAre(Encoding::kPlain, Encoding::kRle));
  EXPECT_EQ(column.codec, CompressionCodec::kUncompressed);
  EXPECT_EQ(column.num_values, 2);
  EXPECT_EQ(column.data_page_offset, 4);
  EXPECT_EQ(column.total_compressed_size, 31);
  EXPECT_EQ(column.total_uncompressed_size, 31);
}

// A REQUIRED BOOLEAN column holding one true: no levels, PLAIN payload 0x01. Every byte of the
// page header and of the FileMetaData below is derived by hand from parquet.thrift's field ids and
// the compact protocol (short field headers (delta << 4) | type, zigzag varints).
TEST(EncodeParquetTest, WritesTheHandDerivedFooterOfARequiredBooleanColumn) {
  const ParquetTable table = MakeTable(1, {MakeBoolColumn("b", {true}, /*required=*/true)});
  const std::vector<uint8_t> file = Encode(table, Uncompressed());
  const std::vector<uint8_t> page = {
      0x15, 0x00, 0x15, 0x02, 0x15, 0x02,  // DATA_PAGE, uncompressed and compressed size 1
      0x2C, 0x15, 0x02, 0x15, 0x00, 0x15, 0x06, 0x15, 0x06, 0x00,  // 1 value, PLAIN, RLE, RLE
      0x00,                                                        // end of PageHeader
      0x01};                                                       // PLAIN true
  const std::vector<uint8_t> footer = {
      0x15, 0x02,                                                       // 1: version 1
      0x19, 0x2C,                                                       // 2: schema, 2 structs
      0x48, 0x06, 's',  'c',  'h',  'e',  'm', 'a',  0x15, 0x02, 0x00,  // root, 1 child
      0x15, 0x00, 0x25, 0x00, 0x18, 0x01, 'b', 0x00,                    // BOOLEAN, REQUIRED, "b"
      0x16, 0x02,                                                       // 3: num_rows 1
      0x19, 0x1C,                                                       // 4: row_groups, 1 struct
      0x19, 0x1C,                                                      // RowGroup.columns, 1 struct
      0x26, 0x08,                                                      // ColumnChunk.file_offset 4
      0x1C,                                                            // ColumnChunk.meta_data
      0x15, 0x00,                                                      // type BOOLEAN
      0x19, 0x15, 0x00,                                                // encodings [PLAIN]
      0x19, 0x18, 0x01, 'b',                                           // path_in_schema ["b"]
      0x15, 0x00,                                                      // codec UNCOMPRESSED
      0x16, 0x02,                                                      // num_values 1
      0x16, 0x24, 0x16, 0x24,                                          // total sizes 18, 18
      0x26, 0x08,                                                      // 9: data_page_offset 4
      0x00, 0x00,                                                      // end ColumnMetaData, chunk
      0x16, 0x24, 0x16, 0x02, 0x00,                                    // total_byte_size 18, 1 row
      0x28, 0x09, 't',  'r',  'a',  'j',  'b', 'e',  'n',  'c',  'h',  // 6: created_by
      0x00};                                                           // end of FileMetaData
  std::vector<uint8_t> expected = {'P', 'A', 'R', '1'};
  expected.insert(expected.end(), page.begin(), page.end());
  expected.insert(expected.end(), footer.begin(), footer.end());
  expected.insert(expected.end(), {static_cast<uint8_t>(footer.size()), 0, 0, 0});
  expected.insert(expected.end(), {'P', 'A', 'R', '1'});
  EXPECT_THAT(file, ElementsAreArray(expected));
}

// Levels [1 x 10, 0]: an RLE run of 10 ones (header 10 << 1 = 0x14, value 0x01), then one
// bit-packed group holding the 0 (0x03 0x00). Ten PLAIN booleans true: 0xFF 0x03.
TEST(EncodeParquetTest, EncodesALongRunAsRleAndTheRestBitPacked) {
  std::vector<std::optional<bool>> rows(10, true);
  rows.push_back(std::nullopt);
  ParquetTable table = MakeTable(11, {MakeBoolColumn("b", rows)});
  const std::vector<uint8_t> file = Encode(table, Uncompressed());
  const DecodedPage page = ReadOnlyPage(file, Footer(file), 0);
  EXPECT_THAT(page.payload,
              ElementsAre(0x04, 0x00, 0x00, 0x00, 0x14, 0x01, 0x03, 0x00, 0xFF, 0x03));
  EXPECT_EQ(page.header.data_page_header->num_values, 11);
}

// Rows {1.5, 2.5}, {}, null, {3}: repetition levels [0, 1, 0, 0, 0] (one group: 0x03 0x02),
// definition levels [3, 3, 1, 0, 3] at bit width 2 (0x03, 0b00011111 = 0x1F, 0x03).
TEST(EncodeParquetTest, EncodesListLevelsAndTheThreeLevelSchema) {
  ParquetColumn column = MakeDoubleListColumn("v", {{1.5, 2.5}, {}, {}, {3.0}});
  column.row_is_null[2] = true;
  ParquetTable table = MakeTable(4, {column});
  const std::vector<uint8_t> file = Encode(table, Uncompressed());
  const FileMetaData meta = Footer(file);
  ASSERT_EQ(meta.schema.size(), 4u);
  EXPECT_EQ(meta.schema[1].name, "v");
  EXPECT_EQ(meta.schema[1].repetition_type, Repetition::kOptional);
  EXPECT_EQ(meta.schema[1].converted_type, ConvertedType::kList);
  EXPECT_EQ(meta.schema[1].num_children, 1);
  EXPECT_EQ(meta.schema[2].name, "list");
  EXPECT_EQ(meta.schema[2].repetition_type, Repetition::kRepeated);
  EXPECT_EQ(meta.schema[2].num_children, 1);
  EXPECT_EQ(meta.schema[3].name, "element");
  EXPECT_EQ(meta.schema[3].type, PhysicalType::kDouble);
  EXPECT_EQ(meta.schema[3].repetition_type, Repetition::kOptional);
  const ColumnMetaData& chunk = *meta.row_groups.at(0).columns.at(0).meta_data;
  EXPECT_THAT(chunk.path_in_schema, ElementsAre("v", "list", "element"));
  EXPECT_EQ(chunk.num_values, 5);

  const DecodedPage page = ReadOnlyPage(file, meta, 0);
  ASSERT_GE(page.payload.size(), 13u);
  EXPECT_THAT(Slice(page.payload, 0, 13), ElementsAre(0x02, 0x00, 0x00, 0x00, 0x03, 0x02, 0x03,
                                                      0x00, 0x00, 0x00, 0x03, 0x1F, 0x03));
  PlainDecoder values(std::span<const uint8_t>(page.payload).subspan(13));
  std::vector<double> doubles;
  ASSERT_TRUE(values.ReadDouble(3, doubles).ok());
  EXPECT_THAT(doubles, ElementsAre(1.5, 2.5, 3.0));
  EXPECT_EQ(values.bytes_consumed(), page.payload.size() - 13);
}

// Every column kind, SNAPPY, read back with the page-level foundations only.
TEST(EncodeParquetTest, IsDecodedByTheFoundations) {
  const ParquetTable table =
      MakeTable(3, {MakeStringColumn("s", {"a\xC3\xA9", std::nullopt, ""}),
                    MakeDoubleColumn("d", {0.5, -2.0, 1e300}, /*required=*/true),
                    MakeUint64Column("u", {std::nullopt, uint64_t{1} << 63, 7}),
                    MakeBoolColumn("b", {false, true, std::nullopt})});
  const std::vector<uint8_t> file = Encode(table, {.created_by = "synthetic 0.1"});
  const FileMetaData meta = Footer(file);
  EXPECT_EQ(meta.created_by, "synthetic 0.1");
  ASSERT_EQ(meta.schema.size(), 5u);
  EXPECT_EQ(meta.schema[1].type, PhysicalType::kByteArray);
  EXPECT_EQ(meta.schema[1].converted_type, ConvertedType::kUtf8);
  EXPECT_EQ(meta.schema[2].repetition_type, Repetition::kRequired);
  EXPECT_EQ(meta.schema[3].type, PhysicalType::kInt64);
  EXPECT_EQ(meta.schema[3].converted_type, ConvertedType::kUint64);
  EXPECT_EQ(meta.schema[4].type, PhysicalType::kBoolean);
  for (const ColumnChunk& chunk : meta.row_groups.at(0).columns) {
    EXPECT_EQ(chunk.meta_data->codec, CompressionCodec::kSnappy);
  }
  EXPECT_THAT(meta.row_groups[0].columns[1].meta_data->encodings, ElementsAre(Encoding::kPlain));

  DecodedPage page = ReadOnlyPage(file, meta, 0);
  size_t position = 0;
  EXPECT_THAT(DecodeLevels(page.payload, position, 1, 3), ElementsAre(1, 0, 1));
  PlainDecoder strings(std::span<const uint8_t>(page.payload).subspan(position));
  std::vector<std::string> text;
  ASSERT_TRUE(strings.ReadByteArrays(2, text).ok());
  EXPECT_THAT(text, ElementsAre("a\xC3\xA9", ""));

  page = ReadOnlyPage(file, meta, 1);
  PlainDecoder doubles(page.payload);
  std::vector<double> d;
  ASSERT_TRUE(doubles.ReadDouble(3, d).ok());
  EXPECT_THAT(d, ElementsAre(0.5, -2.0, 1e300));
  EXPECT_EQ(page.payload.size(), 24u);

  page = ReadOnlyPage(file, meta, 2);
  position = 0;
  EXPECT_THAT(DecodeLevels(page.payload, position, 1, 3), ElementsAre(0, 1, 1));
  PlainDecoder ints(std::span<const uint8_t>(page.payload).subspan(position));
  std::vector<int64_t> i;
  ASSERT_TRUE(ints.ReadInt64(2, i).ok());
  EXPECT_EQ(static_cast<uint64_t>(i[0]), uint64_t{9223372036854775808u});
  EXPECT_EQ(i[1], 7);

  page = ReadOnlyPage(file, meta, 3);
  position = 0;
  EXPECT_THAT(DecodeLevels(page.payload, position, 1, 3), ElementsAre(1, 1, 0));
  PlainDecoder bools(std::span<const uint8_t>(page.payload).subspan(position));
  std::vector<bool> b;
  ASSERT_TRUE(bools.ReadBooleans(2, b).ok());
  EXPECT_THAT(b, ElementsAre(false, true));
}

// 300 levels mixing short stretches and long runs decode back to the same sequence.
TEST(EncodeParquetTest, MixesRunsAndBitPackedGroupsOverManyRows) {
  std::vector<std::optional<int64_t>> rows;
  std::vector<uint32_t> expected_levels;
  for (int64_t r = 0; r < 300; ++r) {
    const bool null = (r < 100 && r % 3 == 0) || (r >= 200 && r < 229);
    rows.push_back(null ? std::nullopt : std::optional<int64_t>(r));
    expected_levels.push_back(null ? 0 : 1);
  }
  ParquetTable table = MakeTable(300, {MakeInt64Column("x", rows)});
  const std::vector<uint8_t> file = Encode(table);
  const DecodedPage page = ReadOnlyPage(file, Footer(file), 0);
  size_t position = 0;
  EXPECT_THAT(DecodeLevels(page.payload, position, 1, 300), ElementsAreArray(expected_levels));
}

void ExpectColumnsEqual(const ParquetColumn& actual, const ParquetColumn& expected) {
  SCOPED_TRACE(expected.name);
  EXPECT_EQ(actual.name, expected.name);
  EXPECT_EQ(actual.physical_type, expected.physical_type);
  EXPECT_EQ(actual.converted_type, expected.converted_type);
  EXPECT_EQ(actual.repetition, expected.repetition);
  EXPECT_EQ(actual.is_list, expected.is_list);
  EXPECT_EQ(actual.list_offsets, expected.list_offsets);
  EXPECT_EQ(actual.row_is_null, expected.row_is_null);
  EXPECT_EQ(actual.is_null, expected.is_null);
  EXPECT_TRUE(actual.values == expected.values);
}

void ExpectTablesEqual(const ParquetTable& actual, const ParquetTable& expected) {
  EXPECT_EQ(actual.num_rows, expected.num_rows);
  ASSERT_EQ(actual.columns.size(), expected.columns.size());
  for (size_t c = 0; c < expected.columns.size(); ++c) {
    ExpectColumnsEqual(actual.columns[c], expected.columns[c]);
  }
}

ParquetTable RoundTrip(const ParquetTable& table, const ParquetWriteOptions& options) {
  const std::vector<uint8_t> file = Encode(table, options);
  absl::StatusOr<ParquetTable> read = ParseParquet(file, "round trip");
  EXPECT_TRUE(read.ok()) << read.status();
  return read.ok() ? *read : ParquetTable{};
}

ParquetTable EveryKindTable() {
  ParquetColumn floats;
  floats.name = "f";
  floats.physical_type = PhysicalType::kFloat;
  floats.repetition = Repetition::kOptional;
  floats.is_null = {false, true, false, false};
  floats.values = std::vector<float>{1.25f, 0.0f, -3.25e38f, 1e-45f};
  ParquetColumn int32s;
  int32s.name = "i32";
  int32s.physical_type = PhysicalType::kInt32;
  int32s.repetition = Repetition::kRequired;
  int32s.is_null = {false, false, false, false};
  int32s.values = std::vector<int32_t>{std::numeric_limits<int32_t>::min(), -1, 0,
                                       std::numeric_limits<int32_t>::max()};
  ParquetColumn nested = MakeDoubleListColumn("nested", {{}, {}, {0.5, 0.0, -1.5}, {2.0}});
  nested.row_is_null[1] = true;
  nested.is_null[1] = true;
  ParquetColumn required_list = MakeDoubleListColumn("required_list", {{1.0}, {}, {2.0, 3.0}, {}});
  required_list.repetition = Repetition::kRequired;
  return MakeTable(
      4,
      {MakeStringColumn("utf8", {"caf\xC3\xA9", std::nullopt, std::string("tab\there\nnul\0x", 14),
                                 "\xF0\x9F\x9A\x97 \\ \"quoted\""}),
       MakeStringColumn("id", {"a", "b", "c", "d"}, /*required=*/true),
       MakeDoubleColumn("d",
                        {-0.0, std::numeric_limits<double>::infinity(), std::nullopt, 4.9e-324}),
       MakeInt64Column("i64", {std::numeric_limits<int64_t>::min(), std::nullopt, 0,
                               std::numeric_limits<int64_t>::max()}),
       MakeUint64Column(
           "u64",
           {std::numeric_limits<uint64_t>::max(), (uint64_t{1} << 63) + 5, std::nullopt, 74806},
           /*required=*/false),
       MakeBoolColumn("b", {true, std::nullopt, false, true}),
       MakeBoolColumn("b_required", {false, false, true, false}, /*required=*/true), floats, int32s,
       nested, required_list, MakeDoubleListColumn("empty_lists", {{}, {}, {}, {}})});
}

class RoundTripTest : public ::testing::TestWithParam<CompressionCodec> {};

TEST_P(RoundTripTest, KeepsEveryColumnKind) {
  const ParquetTable table = EveryKindTable();
  ExpectTablesEqual(RoundTrip(table, {.codec = GetParam()}), table);
}

TEST_P(RoundTripTest, KeepsListsOfSixtyDoubles) {
  std::vector<std::vector<double>> rows;
  for (int r = 0; r < 7; ++r) {
    std::vector<double> row;
    for (int k = 0; k < 60; ++k) row.push_back(r * 100.0 + k * 0.25 - 3.0);
    rows.push_back(row);
  }
  rows[3].clear();
  const ParquetTable table = MakeTable(7, {MakeDoubleListColumn("cp", rows)});
  const ParquetTable read = RoundTrip(table, {.codec = GetParam()});
  ExpectTablesEqual(read, table);
  ASSERT_EQ(read.columns.size(), 1u);
  EXPECT_EQ(read.columns[0].list_offsets[1], 60);
  EXPECT_EQ(read.columns[0].list_offsets[7], 360);
}

TEST_P(RoundTripTest, KeepsAnEmptyTable) {
  ParquetTable table = EveryKindTable();
  table.num_rows = 0;
  for (ParquetColumn& column : table.columns) {
    std::visit([](auto& values) { values.clear(); }, column.values);
    column.is_null.clear();
    if (column.is_list) {
      column.list_offsets = {0};
      column.row_is_null.clear();
    }
  }
  const ParquetTable read = RoundTrip(table, {.codec = GetParam()});
  EXPECT_EQ(read.num_rows, 0);
  ExpectTablesEqual(read, table);
}

INSTANTIATE_TEST_SUITE_P(Codecs, RoundTripTest,
                         ::testing::Values(CompressionCodec::kUncompressed,
                                           CompressionCodec::kSnappy),
                         [](const ::testing::TestParamInfo<CompressionCodec>& info) {
                           return CompressionCodecName(info.param);
                         });

TEST(CodecTest, SnappyShrinksRepetitiveDataAndReadsTheSame) {
  std::vector<std::optional<std::string>> rows(1000, std::string("argoverse-2-vehicle"));
  const ParquetTable table = MakeTable(1000, {MakeStringColumn("s", rows)});
  const std::vector<uint8_t> plain = Encode(table, Uncompressed());
  const std::vector<uint8_t> snappy = Encode(table);
  // 1000 values of 4 + 19 bytes uncompressed; SNAPPY compresses the repetition far below that.
  EXPECT_GT(plain.size(), 23000u);
  EXPECT_LT(snappy.size(), 5000u);
  EXPECT_EQ(Footer(plain).row_groups.at(0).columns.at(0).meta_data->codec,
            CompressionCodec::kUncompressed);
  EXPECT_EQ(Footer(snappy).row_groups.at(0).columns.at(0).meta_data->codec,
            CompressionCodec::kSnappy);
  absl::StatusOr<ParquetTable> from_plain = ParseParquet(plain, "plain");
  absl::StatusOr<ParquetTable> from_snappy = ParseParquet(snappy, "snappy");
  ASSERT_TRUE(from_plain.ok()) << from_plain.status();
  ASSERT_TRUE(from_snappy.ok()) << from_snappy.status();
  ExpectTablesEqual(*from_plain, table);
  ExpectTablesEqual(*from_snappy, table);
}

TEST(WriteParquetFileTest, WritesAFileThatReadParquetFileReads) {
  const std::string path =
      (fs::path(::testing::TempDir()) / "parquet_writer_test.parquet").string();
  const ParquetTable table = EveryKindTable();
  ASSERT_TRUE(WriteParquetFile(table, path).ok());
  absl::StatusOr<ParquetTable> read = ReadParquetFile(path);
  ASSERT_TRUE(read.ok()) << read.status();
  ExpectTablesEqual(*read, table);
  fs::remove(path);
}

TEST(WriteParquetFileTest, NamesThePathWhenItCannotWrite) {
  const std::string path = "/nonexistent-directory/table.parquet";
  const absl::Status status = WriteParquetFile(EveryKindTable(), path);
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.message(), HasSubstr(path));
}

// The reference hashes are those of /work/shared/data/parquet/README.md.
TEST(RoundTripCorpusTest, KeepsTheRowDumpOfTheRealA2File) {
  const struct {
    const char* path;
    const char* row_sha256;
  } kFiles[] = {
      {"../shared/data/a2/0a1e6f0a-1817-4a98-b02e-db8c9327d151/"
       "scenario_0a1e6f0a-1817-4a98-b02e-db8c9327d151.parquet",
       "afb3736eb7511bcc7b0034acb0c144e4216e63d51abd3ad4f00400ef8a265890"},
      {"../shared/data/parquet/a2_pw_snappy_dict_v2_rg500_nullsA.parquet",
       "11ed01f2e5f4d0eab0a7181e143a2921252010a38559c36b2c1ad415ed0d9438"},
      {"../shared/data/parquet/a2_pw_lz4raw_plain_v1_required.parquet",
       "afb3736eb7511bcc7b0034acb0c144e4216e63d51abd3ad4f00400ef8a265890"},
  };
  for (const auto& file : kFiles) {
    SCOPED_TRACE(file.path);
    if (!fs::exists(file.path)) {
      GTEST_SKIP() << file.path << " is absent";
    }
    absl::StatusOr<ParquetTable> original = ReadParquetFile(file.path);
    ASSERT_TRUE(original.ok()) << original.status();
    ASSERT_EQ(original->num_rows, 2434);
    for (const CompressionCodec codec :
         {CompressionCodec::kUncompressed, CompressionCodec::kSnappy}) {
      const ParquetTable rewritten = RoundTrip(*original, {.codec = codec});
      ExpectTablesEqual(rewritten, *original);
      EXPECT_EQ(Sha256Hex(CanonicalRowDump(rewritten)), file.row_sha256);
    }
  }
}

absl::Status EncodeStatus(const ParquetTable& table, const ParquetWriteOptions& options = {}) {
  return EncodeParquet(table, options).status();
}

void ExpectInvalid(const ParquetTable& table, const std::string& message) {
  const absl::Status status = EncodeStatus(table);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << status;
  EXPECT_THAT(status.message(), HasSubstr(message));
}

TEST(EncodeParquetErrorTest, RejectsUnequalRowCounts) {
  const ParquetTable table =
      MakeTable(3, {MakeInt64Column("a", {1, 2, 3}), MakeInt64Column("b", {1, 2})}, "tracks");
  ExpectInvalid(table, "tracks: column 'b': 2 values for 3 rows");
}

TEST(EncodeParquetErrorTest, RejectsValuesOfTheWrongType) {
  ParquetColumn column = MakeInt64Column("a", {1});
  column.physical_type = PhysicalType::kDouble;
  ExpectInvalid(MakeTable(1, {column}),
                "column 'a': values do not hold the type of physical type DOUBLE");
}

TEST(EncodeParquetErrorTest, RejectsIsNullOfAnotherSize) {
  ParquetColumn column = MakeDoubleColumn("a", {1.0, 2.0});
  column.is_null.pop_back();
  ExpectInvalid(MakeTable(2, {column}), "column 'a': 1 is_null entries for 2 values");
}

TEST(EncodeParquetErrorTest, RejectsNullsInARequiredColumn) {
  ExpectInvalid(MakeTable(2, {MakeStringColumn("id", {"x", std::nullopt}, true)}),
                "column 'id': a REQUIRED column with a null");
  ParquetColumn list = MakeDoubleListColumn("l", {{}, {}});
  list.repetition = Repetition::kRequired;
  list.row_is_null[1] = true;
  ExpectInvalid(MakeTable(2, {list}), "column 'l': a REQUIRED LIST with a null row");
}

TEST(EncodeParquetErrorTest, RejectsDecreasingListOffsets) {
  ParquetColumn column = MakeDoubleListColumn("l", {{1.0, 2.0}, {3.0}});
  column.list_offsets = {0, 3, 2};
  column.values = std::vector<double>{1.0, 2.0};
  column.is_null = {false, false};
  ExpectInvalid(MakeTable(2, {column}), "column 'l': list_offsets decrease at row 1");
}

TEST(EncodeParquetErrorTest, RejectsListShapesThatDoNotFitTheRows) {
  ParquetColumn column = MakeDoubleListColumn("l", {{1.0}, {2.0}});
  ExpectInvalid(MakeTable(3, {column}),
                "column 'l': 3 list_offsets for 3 rows (want num_rows + 1)");

  column.list_offsets = {0, 1, 1};
  ExpectInvalid(MakeTable(2, {column}),
                "column 'l': list_offsets end at 1 but 2 slots are present");

  column = MakeDoubleListColumn("l", {{1.0}, {2.0}});
  column.row_is_null[0] = true;
  ExpectInvalid(MakeTable(2, {column}), "column 'l': row 0: a null list with 1 slots");

  column = MakeDoubleListColumn("l", {{1.0}, {2.0}});
  column.row_is_null.pop_back();
  ExpectInvalid(MakeTable(2, {column}), "column 'l': 1 row_is_null entries for 2");

  column = MakeDoubleListColumn("l", {{1.0}, {2.0}});
  column.list_offsets = {1, 1, 2};
  ExpectInvalid(MakeTable(2, {column}), "column 'l': list_offsets[0] is 1, not 0");
}

TEST(EncodeParquetErrorTest, RejectsListFieldsOnAFlatColumn) {
  ParquetColumn column = MakeDoubleColumn("a", {1.0});
  column.list_offsets = {0, 1};
  ExpectInvalid(MakeTable(1, {column}),
                "column 'a': a flat column with list_offsets or row_is_null");
}

TEST(EncodeParquetErrorTest, RejectsUnsupportedSchemaFeatures) {
  ParquetColumn int96;
  int96.name = "t";
  int96.physical_type = PhysicalType::kInt96;
  int96.values = std::vector<std::string>{};
  ExpectInvalid(MakeTable(0, {int96}), "column 't': physical type INT96 is not supported");
  ParquetColumn repeated = MakeDoubleColumn("r", {});
  repeated.repetition = Repetition::kRepeated;
  ExpectInvalid(MakeTable(0, {repeated}),
                "column 'r': top-level repetition REPEATED is not supported");
}

TEST(EncodeParquetErrorTest, RejectsBadNamesAndCounts) {
  ExpectInvalid(MakeTable(1, {MakeDoubleColumn("a", {1.0}), MakeDoubleColumn("a", {2.0})}),
                "column 'a': duplicate column name");
  ExpectInvalid(MakeTable(1, {MakeDoubleColumn("", {1.0})}), "empty column name");
  ExpectInvalid(MakeTable(-1, {MakeDoubleColumn("a", {})}, "t"), "t: negative num_rows -1");
  ExpectInvalid(MakeTable(0, {}, "t"), "t: a table without columns");
}

TEST(EncodeParquetErrorTest, RejectsCodecsOtherThanUncompressedAndSnappy) {
  const absl::Status status = EncodeStatus(MakeTable(0, {MakeDoubleColumn("a", {})}, "t"),
                                           {.codec = CompressionCodec::kZstd});
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("t: codec ZSTD is not supported by the writer"));
}

}  // namespace
}  // namespace trajbench::argoverse2
