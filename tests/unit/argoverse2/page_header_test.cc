#include "datasets/argoverse2/page_header.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace trajbench::argoverse2 {
namespace {

using ::testing::HasSubstr;

// Zigzag varints: 0 -> 0x00, 2 -> 0x04, 3 -> 0x06, 4 -> 0x08, 5 -> 0x0A, 10 -> 0x14, 40 -> 0x50,
// 100 -> 0xC8 0x01.
TEST(ParsePageHeaderTest, ParsesDataPageV1) {
  const std::vector<uint8_t> bytes = {0x15, 0x00,        // type DATA_PAGE
                                      0x15, 0xC8, 0x01,  // uncompressed_page_size 100
                                      0x15, 0x50,        // compressed_page_size 40
                                      0x2C,              // 5: data_page_header
                                      0x15, 0x14, 0x15, 0x00, 0x15, 0x06,
                                      0x15, 0x08, 0x00, 0x00, 0xAA};  // first payload byte
  ByteReader reader(bytes, 500);
  absl::StatusOr<PageHeader> header = ParsePageHeader(reader);
  ASSERT_TRUE(header.ok()) << header.status();
  EXPECT_EQ(header->type, PageType::kDataPage);
  EXPECT_EQ(header->uncompressed_page_size, 100);
  EXPECT_EQ(header->compressed_page_size, 40);
  EXPECT_FALSE(header->crc.has_value());
  ASSERT_TRUE(header->data_page_header.has_value());
  EXPECT_EQ(header->data_page_header->num_values, 10);
  EXPECT_EQ(header->data_page_header->encoding, Encoding::kPlain);
  EXPECT_EQ(header->data_page_header->definition_level_encoding, Encoding::kRle);
  EXPECT_EQ(header->data_page_header->repetition_level_encoding, Encoding::kBitPacked);
  EXPECT_EQ(reader.offset(), 518u);
}

TEST(ParsePageHeaderTest, DataPageV2IsCompressedDefaultsToTrue) {
  const std::vector<uint8_t> bytes = {
      0x15, 0x06, 0x15, 0x50, 0x15, 0x50,  // DATA_PAGE_V2, sizes 40 / 40
      0x5C,                                // 8: data_page_header_v2
      0x15, 0x14, 0x15, 0x04, 0x15, 0x14, 0x15, 0x00, 0x15, 0x06, 0x15, 0x00, 0x00, 0x00};
  ByteReader reader(bytes);
  absl::StatusOr<PageHeader> header = ParsePageHeader(reader);
  ASSERT_TRUE(header.ok()) << header.status();
  EXPECT_EQ(header->type, PageType::kDataPageV2);
  ASSERT_TRUE(header->data_page_header_v2.has_value());
  const DataPageHeaderV2& v2 = *header->data_page_header_v2;
  EXPECT_EQ(v2.num_values, 10);
  EXPECT_EQ(v2.num_nulls, 2);
  EXPECT_EQ(v2.num_rows, 10);
  EXPECT_EQ(v2.encoding, Encoding::kPlain);
  EXPECT_EQ(v2.definition_levels_byte_length, 3);
  EXPECT_EQ(v2.repetition_levels_byte_length, 0);
  EXPECT_TRUE(v2.is_compressed);
}

TEST(ParsePageHeaderTest, DataPageV2HonoursIsCompressedFalse) {
  const std::vector<uint8_t> bytes = {0x15, 0x06, 0x15, 0x50, 0x15, 0x50, 0x5C, 0x15, 0x14, 0x15,
                                      0x04, 0x15, 0x14, 0x15, 0x00, 0x15, 0x06, 0x15, 0x00,
                                      0x12,  // 7: is_compressed false
                                      0x00, 0x00};
  ByteReader reader(bytes);
  absl::StatusOr<PageHeader> header = ParsePageHeader(reader);
  ASSERT_TRUE(header.ok()) << header.status();
  EXPECT_FALSE(header->data_page_header_v2->is_compressed);
}

TEST(ParsePageHeaderTest, ParsesDictionaryPageWithCrc) {
  const std::vector<uint8_t> bytes = {0x15, 0x04, 0x15, 0x10, 0x15, 0x10, 0x15, 0x0A,  // 4: crc 5
                                      0x3C,  // 7: dictionary_page_header
                                      0x15, 0x06, 0x15, 0x00, 0x11, 0x00, 0x00};
  ByteReader reader(bytes);
  absl::StatusOr<PageHeader> header = ParsePageHeader(reader);
  ASSERT_TRUE(header.ok()) << header.status();
  EXPECT_EQ(header->type, PageType::kDictionaryPage);
  EXPECT_EQ(header->crc, 5);
  ASSERT_TRUE(header->dictionary_page_header.has_value());
  EXPECT_EQ(header->dictionary_page_header->num_values, 3);
  EXPECT_EQ(header->dictionary_page_header->encoding, Encoding::kPlain);
  EXPECT_EQ(header->dictionary_page_header->is_sorted, true);
}

TEST(ParsePageHeaderTest, SkipsStatisticsAndUnknownFields) {
  const std::vector<uint8_t> bytes = {
      0x15, 0x00, 0x15, 0x50, 0x15, 0x50, 0x2C, 0x15, 0x14, 0x15,
      0x00, 0x15, 0x06, 0x15, 0x06, 0x1C, 0x18, 0x01, 0x07, 0x00,  // 5: statistics {1: max "\x07"}
      0x00, 0x08, 0x28, 0x01, 'z',  // field 20 (long form), binary "z"
      0x00};
  ByteReader reader(bytes);
  absl::StatusOr<PageHeader> header = ParsePageHeader(reader);
  ASSERT_TRUE(header.ok()) << header.status();
  EXPECT_EQ(header->data_page_header->num_values, 10);
  EXPECT_EQ(reader.remaining(), 0u);
}

TEST(ParsePageHeaderTest, RejectsGarbageWithOffset) {
  const std::vector<uint8_t> bytes(12, 0xFF);
  ByteReader reader(bytes, 9000);
  absl::StatusOr<PageHeader> header = ParsePageHeader(reader);
  ASSERT_FALSE(header.ok());
  EXPECT_THAT(header.status().message(), HasSubstr("offset 9000"));
}

TEST(ParsePageHeaderTest, RejectsDataPageWithoutSubHeader) {
  const std::vector<uint8_t> bytes = {0x15, 0x00, 0x15, 0x50, 0x15, 0x50, 0x00};
  ByteReader reader(bytes);
  absl::StatusOr<PageHeader> header = ParsePageHeader(reader);
  ASSERT_FALSE(header.ok());
  EXPECT_THAT(header.status().message(), HasSubstr("without its sub-header"));
}

TEST(ParsePageHeaderTest, RejectsMissingRequiredField) {
  const std::vector<uint8_t> bytes = {0x15, 0x00, 0x25, 0x50, 0x00};  // no field 2
  ByteReader reader(bytes);
  absl::StatusOr<PageHeader> header = ParsePageHeader(reader);
  ASSERT_FALSE(header.ok());
  EXPECT_THAT(header.status().message(), HasSubstr("lacks required field 2"));
}

TEST(ParsePageHeaderTest, RejectsNegativePageSize) {
  const std::vector<uint8_t> bytes = {0x15, 0x00, 0x15, 0x50, 0x15, 0x01,  // compressed -1
                                      0x2C, 0x15, 0x14, 0x15, 0x00, 0x15,
                                      0x06, 0x15, 0x06, 0x00, 0x00};
  ByteReader reader(bytes);
  absl::StatusOr<PageHeader> header = ParsePageHeader(reader);
  ASSERT_FALSE(header.ok());
  EXPECT_THAT(header.status().message(), HasSubstr("compressed_page_size"));
}

TEST(ParsePageHeaderTest, RejectsV2LevelsLongerThanThePage) {
  const std::vector<uint8_t> bytes = {0x15, 0x06, 0x15, 0x04, 0x15, 0x04,  // sizes 2 / 2
                                      0x5C, 0x15, 0x14, 0x15, 0x04, 0x15, 0x14, 0x15,
                                      0x00, 0x15, 0x06, 0x15, 0x00, 0x00, 0x00};
  ByteReader reader(bytes);
  EXPECT_FALSE(ParsePageHeader(reader).ok());
}

TEST(ParsePageHeaderTest, RejectsTruncatedHeader) {
  const std::vector<uint8_t> bytes = {0x15, 0x00, 0x15, 0x50, 0x15};
  ByteReader reader(bytes);
  EXPECT_FALSE(ParsePageHeader(reader).ok());
}

}  // namespace
}  // namespace trajbench::argoverse2
