#include "datasets/argoverse2/column_decoder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace trajbench::argoverse2 {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

ColumnLayout Flat(PhysicalType type, Repetition repetition) {
  ColumnLayout layout;
  layout.name = "c";
  layout.path = "c";
  layout.physical_type = type;
  layout.repetition = repetition;
  layout.max_definition_level = repetition == Repetition::kOptional ? 1 : 0;
  return layout;
}

PageHeader V1(int32_t num_values, Encoding encoding) {
  PageHeader header;
  header.type = PageType::kDataPage;
  header.data_page_header = DataPageHeader{num_values, encoding, Encoding::kRle, Encoding::kRle};
  return header;
}

PageHeader V2(int32_t num_values, int32_t num_nulls, int32_t num_rows, Encoding encoding,
              int32_t definition_bytes, int32_t repetition_bytes) {
  PageHeader header;
  header.type = PageType::kDataPageV2;
  DataPageHeaderV2 v2;
  v2.num_values = num_values;
  v2.num_nulls = num_nulls;
  v2.num_rows = num_rows;
  v2.encoding = encoding;
  v2.definition_levels_byte_length = definition_bytes;
  v2.repetition_levels_byte_length = repetition_bytes;
  header.data_page_header_v2 = v2;
  return header;
}

PageHeader Dictionary(int32_t num_values) {
  PageHeader header;
  header.type = PageType::kDictionaryPage;
  header.dictionary_page_header = DictionaryPageHeader{num_values, Encoding::kPlain, {}};
  return header;
}

std::vector<uint8_t> Int64Le(std::initializer_list<int64_t> values) {
  std::vector<uint8_t> out;
  for (const int64_t value : values) {
    for (int i = 0; i < 8; ++i)
      out.push_back(static_cast<uint8_t>(static_cast<uint64_t>(value) >> (8 * i)));
  }
  return out;
}

std::vector<uint8_t> DoubleLe(std::initializer_list<double> values) {
  std::vector<uint8_t> out;
  for (const double value : values) {
    const std::vector<uint8_t> bytes = Int64Le({std::bit_cast<int64_t>(value)});
    out.insert(out.end(), bytes.begin(), bytes.end());
  }
  return out;
}

// OPTIONAL BOOLEAN true, null, false, true on a v2 page: definition levels 1 0 1 1 bit-packed
// (0x03, 0x0D); values true false true as RLE booleans: length 2, bit-packed 1 0 1 (0x03, 0x05).
TEST(ColumnDecoderTest, DecodesRleBooleansWithNulls) {
  ColumnDecoder decoder(Flat(PhysicalType::kBoolean, Repetition::kOptional));
  ASSERT_TRUE(decoder.BeginChunk(4, 4).ok());
  const std::vector<uint8_t> page = {0x03, 0x0D, 0x02, 0x00, 0x00, 0x00, 0x03, 0x05};
  absl::Status status = decoder.AddPage(V2(4, 1, 4, Encoding::kRle, 2, 0), page, 0);
  ASSERT_TRUE(status.ok()) << status;
  ASSERT_TRUE(decoder.EndChunk().ok());
  const ParquetColumn column = std::move(decoder).Finish();
  EXPECT_THAT(column.is_null, ElementsAre(false, true, false, false));
  EXPECT_THAT(std::get<std::vector<bool>>(column.values), ElementsAre(true, false, false, true));
  EXPECT_FALSE(column.is_list);
  EXPECT_TRUE(column.list_offsets.empty());
}

TEST(ColumnDecoderTest, RejectsAV2NullCountThatDisagreesWithTheLevels) {
  ColumnDecoder decoder(Flat(PhysicalType::kBoolean, Repetition::kOptional));
  ASSERT_TRUE(decoder.BeginChunk(4, 4).ok());
  const std::vector<uint8_t> page = {0x03, 0x0D, 0x02, 0x00, 0x00, 0x00, 0x03, 0x05};
  absl::Status status = decoder.AddPage(V2(4, 2, 4, Encoding::kRle, 2, 0), page, 0);
  EXPECT_THAT(std::string(status.message()), HasSubstr("num_nulls 2"));
}

// REQUIRED INT64: dictionary 10 20, an RLE_DICTIONARY page of indices 1 0 1 (bit width 1, one
// bit-packed group 0x05), then a PLAIN fallback page 30 -5 in the same chunk.
TEST(ColumnDecoderTest, FallsBackFromDictionaryToPlain) {
  ColumnDecoder decoder(Flat(PhysicalType::kInt64, Repetition::kRequired));
  ASSERT_TRUE(decoder.BeginChunk(5, 5).ok());
  ASSERT_TRUE(decoder.AddPage(Dictionary(2), Int64Le({10, 20}), 0).ok());
  const std::vector<uint8_t> indices = {0x01, 0x03, 0x05};
  absl::Status status = decoder.AddPage(V1(3, Encoding::kRleDictionary), indices, 16);
  ASSERT_TRUE(status.ok()) << status;
  status = decoder.AddPage(V1(2, Encoding::kPlain), Int64Le({30, -5}), 19);
  ASSERT_TRUE(status.ok()) << status;
  ASSERT_TRUE(decoder.EndChunk().ok());
  const ParquetColumn column = std::move(decoder).Finish();
  EXPECT_THAT(std::get<std::vector<int64_t>>(column.values), ElementsAre(20, 10, 20, 30, -5));
  EXPECT_THAT(column.is_null, ElementsAre(false, false, false, false, false));
}

TEST(ColumnDecoderTest, TreatsPlainDictionaryLikeRleDictionary) {
  ColumnDecoder decoder(Flat(PhysicalType::kInt64, Repetition::kRequired));
  ASSERT_TRUE(decoder.BeginChunk(3, 3).ok());
  PageHeader dictionary = Dictionary(2);
  dictionary.dictionary_page_header->encoding = Encoding::kPlainDictionary;
  ASSERT_TRUE(decoder.AddPage(dictionary, Int64Le({10, 20}), 0).ok());
  const std::vector<uint8_t> indices = {0x01, 0x03, 0x05};
  ASSERT_TRUE(decoder.AddPage(V1(3, Encoding::kPlainDictionary), indices, 16).ok());
  EXPECT_THAT(std::get<std::vector<int64_t>>(std::move(decoder).Finish().values),
              ElementsAre(20, 10, 20));
}

TEST(ColumnDecoderTest, RejectsADictionaryIndexOutOfRange) {
  ColumnDecoder decoder(Flat(PhysicalType::kInt64, Repetition::kRequired));
  ASSERT_TRUE(decoder.BeginChunk(3, 3).ok());
  ASSERT_TRUE(decoder.AddPage(Dictionary(1), Int64Le({10}), 0).ok());
  const std::vector<uint8_t> indices = {0x01, 0x03, 0x05};
  absl::Status status = decoder.AddPage(V1(3, Encoding::kRleDictionary), indices, 8);
  EXPECT_THAT(std::string(status.message()), HasSubstr("the dictionary has 1 entries"));
}

TEST(ColumnDecoderTest, RejectsDictionaryIndicesWithoutADictionary) {
  ColumnDecoder decoder(Flat(PhysicalType::kInt64, Repetition::kRequired));
  ASSERT_TRUE(decoder.BeginChunk(3, 3).ok());
  const std::vector<uint8_t> indices = {0x01, 0x03, 0x05};
  absl::Status status = decoder.AddPage(V1(3, Encoding::kRleDictionary), indices, 8);
  EXPECT_THAT(std::string(status.message()), HasSubstr("without a dictionary page"));
}

// An empty dictionary page and a page of three nulls: RLE run of three 0 levels, no values.
TEST(ColumnDecoderTest, DecodesAnAllNullPageAfterAnEmptyDictionary) {
  ColumnDecoder decoder(Flat(PhysicalType::kDouble, Repetition::kOptional));
  ASSERT_TRUE(decoder.BeginChunk(3, 3).ok());
  ASSERT_TRUE(decoder.AddPage(Dictionary(0), {}, 0).ok());
  const std::vector<uint8_t> page = {0x02, 0x00, 0x00, 0x00, 0x06, 0x00};
  absl::Status status = decoder.AddPage(V1(3, Encoding::kRleDictionary), page, 0);
  ASSERT_TRUE(status.ok()) << status;
  ASSERT_TRUE(decoder.EndChunk().ok());
  const ParquetColumn column = std::move(decoder).Finish();
  EXPECT_THAT(column.is_null, ElementsAre(true, true, true));
  EXPECT_THAT(std::get<std::vector<double>>(column.values), ElementsAre(0.0, 0.0, 0.0));
}

TEST(ColumnDecoderTest, RejectsPlainValuesShortOfTheNonNullLevels) {
  ColumnDecoder decoder(Flat(PhysicalType::kInt64, Repetition::kRequired));
  ASSERT_TRUE(decoder.BeginChunk(3, 3).ok());
  EXPECT_FALSE(decoder.AddPage(V1(3, Encoding::kPlain), Int64Le({1, 2}), 0).ok());
}

TEST(ColumnDecoderTest, RejectsAPageWithMoreValuesThanTheRowGroupRows) {
  ColumnDecoder decoder(Flat(PhysicalType::kInt64, Repetition::kRequired));
  ASSERT_TRUE(decoder.BeginChunk(2, 3).ok());
  absl::Status status = decoder.AddPage(V1(3, Encoding::kPlain), Int64Le({1, 2, 3}), 0);
  EXPECT_THAT(std::string(status.message()), HasSubstr("only 2 of the row group's 2 rows"));
}

TEST(ColumnDecoderTest, RejectsAChunkShortOfTheRowGroupRows) {
  ColumnDecoder decoder(Flat(PhysicalType::kInt64, Repetition::kRequired));
  ASSERT_TRUE(decoder.BeginChunk(3, 2).ok());
  ASSERT_TRUE(decoder.AddPage(V1(2, Encoding::kPlain), Int64Le({1, 2}), 0).ok());
  absl::Status status = decoder.EndChunk();
  EXPECT_THAT(std::string(status.message()), HasSubstr("the pages hold 2 rows"));
}

TEST(ColumnDecoderTest, RefusesUnsupportedEncodings) {
  ColumnDecoder decoder(Flat(PhysicalType::kInt64, Repetition::kRequired));
  ASSERT_TRUE(decoder.BeginChunk(1, 1).ok());
  absl::Status status = decoder.AddPage(V1(1, Encoding::kByteStreamSplit), Int64Le({1}), 0);
  EXPECT_EQ(status.code(), absl::StatusCode::kUnimplemented);
  EXPECT_THAT(std::string(status.message()), HasSubstr("unsupported encoding BYTE_STREAM_SPLIT"));
  status = decoder.AddPage(V1(1, Encoding::kRle), Int64Le({1}), 0);
  EXPECT_THAT(std::string(status.message()), HasSubstr("unsupported encoding RLE for INT64"));
}

// Three-level LIST of optional doubles (maximum definition level 3, list level 1), rows
// [1.5, null], null, [], [2.5]: repetition levels 0 1 0 0 0 (bit-packed 0x02), definition levels
// 3 2 0 1 3 in bit width 2 (bytes 0x4B 0x03), values 1.5 2.5.
TEST(ColumnDecoderTest, DecodesAListWithNullAndEmptyLists) {
  ColumnLayout layout = Flat(PhysicalType::kDouble, Repetition::kOptional);
  layout.is_list = true;
  layout.list_definition_level = 1;
  layout.max_definition_level = 3;
  layout.max_repetition_level = 1;
  ColumnDecoder decoder(layout);
  ASSERT_TRUE(decoder.BeginChunk(4, 5).ok());
  std::vector<uint8_t> page = {0x02, 0x00, 0x00, 0x00, 0x03, 0x02, 0x03,
                               0x00, 0x00, 0x00, 0x03, 0x4B, 0x03};
  const std::vector<uint8_t> values = DoubleLe({1.5, 2.5});
  page.insert(page.end(), values.begin(), values.end());
  absl::Status status = decoder.AddPage(V1(5, Encoding::kPlain), page, 0);
  ASSERT_TRUE(status.ok()) << status;
  ASSERT_TRUE(decoder.EndChunk().ok());
  const ParquetColumn column = std::move(decoder).Finish();
  EXPECT_TRUE(column.is_list);
  EXPECT_THAT(column.list_offsets, ElementsAre(0, 2, 2, 2, 3));
  EXPECT_THAT(column.row_is_null, ElementsAre(false, true, false, false));
  EXPECT_THAT(column.is_null, ElementsAre(false, true, false));
  EXPECT_THAT(std::get<std::vector<double>>(column.values), ElementsAre(1.5, 0.0, 2.5));
}

// A repeated INT32 (maximum definition level 1) over two chunks: rows [7, 8], [] on a v2 page
// (repetition 0 1 0 = 0x02, definition 1 1 0 = 0x03), then [9].
TEST(ColumnDecoderTest, DecodesARepeatedPrimitiveAcrossChunks) {
  ColumnLayout layout = Flat(PhysicalType::kInt32, Repetition::kRepeated);
  layout.is_list = true;
  layout.max_definition_level = 1;
  layout.max_repetition_level = 1;
  ColumnDecoder decoder(layout);
  ASSERT_TRUE(decoder.BeginChunk(2, 3).ok());
  const std::vector<uint8_t> page = {0x03, 0x02, 0x03, 0x03, 7, 0, 0, 0, 8, 0, 0, 0};
  absl::Status status = decoder.AddPage(V2(3, 1, 2, Encoding::kPlain, 2, 2), page, 0);
  ASSERT_TRUE(status.ok()) << status;
  ASSERT_TRUE(decoder.EndChunk().ok());
  ASSERT_TRUE(decoder.BeginChunk(1, 1).ok());
  const std::vector<uint8_t> second = {0x02, 0x00, 0x02, 0x01, 9, 0, 0, 0};
  status = decoder.AddPage(V2(1, 0, 1, Encoding::kPlain, 2, 2), second, 0);
  ASSERT_TRUE(status.ok()) << status;
  ASSERT_TRUE(decoder.EndChunk().ok());
  const ParquetColumn column = std::move(decoder).Finish();
  EXPECT_THAT(column.list_offsets, ElementsAre(0, 2, 2, 3));
  EXPECT_THAT(column.row_is_null, ElementsAre(false, false, false));
  EXPECT_THAT(std::get<std::vector<int32_t>>(column.values), ElementsAre(7, 8, 9));
}

TEST(ColumnDecoderTest, RejectsAListChunkStartingInsideARow) {
  ColumnLayout layout = Flat(PhysicalType::kInt32, Repetition::kRepeated);
  layout.is_list = true;
  layout.max_definition_level = 1;
  layout.max_repetition_level = 1;
  ColumnDecoder decoder(layout);
  ASSERT_TRUE(decoder.BeginChunk(1, 1).ok());
  // Repetition level 1 (RLE run 0x02 0x01), definition level 1.
  const std::vector<uint8_t> page = {0x02, 0x01, 0x02, 0x01, 9, 0, 0, 0};
  absl::Status status = decoder.AddPage(V2(1, 0, 0, Encoding::kPlain, 2, 2), page, 0);
  EXPECT_THAT(std::string(status.message()), HasSubstr("before any row"));
}

TEST(ColumnDecoderTest, RejectsAV2RowCountThatDisagreesWithTheRepetitionLevels) {
  ColumnLayout layout = Flat(PhysicalType::kInt32, Repetition::kRepeated);
  layout.is_list = true;
  layout.max_definition_level = 1;
  layout.max_repetition_level = 1;
  ColumnDecoder decoder(layout);
  ASSERT_TRUE(decoder.BeginChunk(2, 3).ok());
  const std::vector<uint8_t> page = {0x03, 0x02, 0x03, 0x03, 7, 0, 0, 0, 8, 0, 0, 0};
  absl::Status status = decoder.AddPage(V2(3, 1, 3, Encoding::kPlain, 2, 2), page, 0);
  EXPECT_THAT(std::string(status.message()), HasSubstr("num_rows 3"));
}

}  // namespace
}  // namespace trajbench::argoverse2
