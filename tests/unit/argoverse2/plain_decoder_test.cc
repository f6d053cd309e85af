#include "datasets/argoverse2/plain_decoder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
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

TEST(PlainDecoderTest, ReadsBitPackedBooleansAcrossCalls) {
  // 0b10001101 = 0x8D: 1,0,1,1,0,0,0,1; then 0x01: 1.
  const std::vector<uint8_t> data = {0x8D, 0x01};
  PlainDecoder decoder(data);
  std::vector<bool> out;
  ASSERT_TRUE(decoder.ReadBooleans(3, out).ok());
  ASSERT_TRUE(decoder.ReadBooleans(6, out).ok());
  EXPECT_THAT(out, ElementsAre(true, false, true, true, false, false, false, true, true));
  EXPECT_FALSE(decoder.ReadBooleans(8, out).ok());
  EXPECT_EQ(out.size(), 9u);
}

TEST(PlainDecoderTest, ReadsLittleEndianNumbers) {
  const std::vector<uint8_t> data = {0xFE, 0xFF, 0xFF, 0xFF,                     // -2
                                     0x01, 0,    0,    0,    0, 0, 0,    0x80,   // INT64_MIN+1
                                     0x00, 0x00, 0xC0, 0x3F,                     // 1.5f
                                     0,    0,    0,    0,    0, 0, 0x04, 0xC0};  // -2.5
  PlainDecoder decoder(data, 10);
  std::vector<int32_t> i32;
  std::vector<int64_t> i64;
  std::vector<float> f32;
  std::vector<double> f64;
  ASSERT_TRUE(decoder.ReadInt32(1, i32).ok());
  ASSERT_TRUE(decoder.ReadInt64(1, i64).ok());
  ASSERT_TRUE(decoder.ReadFloat(1, f32).ok());
  ASSERT_TRUE(decoder.ReadDouble(1, f64).ok());
  EXPECT_THAT(i32, ElementsAre(-2));
  EXPECT_THAT(i64, ElementsAre(INT64_MIN + 1));
  EXPECT_THAT(f32, ElementsAre(1.5f));
  EXPECT_THAT(f64, ElementsAre(-2.5));
  absl::Status status = decoder.ReadDouble(1, f64);
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.message(), HasSubstr("offset 34"));
}

TEST(PlainDecoderTest, ReadsByteArrays) {
  const std::vector<uint8_t> data = {2, 0, 0, 0, 'a', 'b', 0, 0, 0, 0, 3, 0, 0, 0, 'x', 'y'};
  PlainDecoder decoder(data);
  std::vector<std::string> out;
  ASSERT_TRUE(decoder.ReadByteArrays(2, out).ok());
  EXPECT_THAT(out, ElementsAre("ab", ""));
  absl::Status status = decoder.ReadByteArrays(1, out);  // length 3, only 2 bytes left
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.message(), HasSubstr("offset 10"));
  EXPECT_EQ(out.size(), 2u);
}

TEST(PlainDecoderTest, RejectsHugeLengthsAndCounts) {
  const std::vector<uint8_t> data = {0xFF, 0xFF, 0xFF, 0xFF, 'a'};
  PlainDecoder decoder(data);
  std::vector<std::string> strings;
  EXPECT_FALSE(decoder.ReadByteArrays(1, strings).ok());
  std::vector<int64_t> numbers;
  EXPECT_FALSE(PlainDecoder(data).ReadInt64(SIZE_MAX / 4, numbers).ok());
  EXPECT_TRUE(numbers.empty());
}

TEST(PlainDecoderTest, ReadsFixedLenByteArrays) {
  const std::vector<uint8_t> data = {'a', 'b', 'c', 'd', 'e'};
  PlainDecoder decoder(data);
  std::vector<std::string> out;
  ASSERT_TRUE(decoder.ReadFixedLenByteArrays(2, 2, out).ok());
  EXPECT_THAT(out, ElementsAre("ab", "cd"));
  EXPECT_FALSE(decoder.ReadFixedLenByteArrays(1, 2, out).ok());
  EXPECT_FALSE(decoder.ReadFixedLenByteArrays(1, 0, out).ok());
}

// One column of a PLAIN, v1-page file decoded end to end (pages, levels, values), summarized the
// way expected.json does: value count, first/last 3 values as JSON, and the sum.
struct ColumnSummary {
  size_t values = 0;
  nlohmann::json first = nlohmann::json::array();
  nlohmann::json last = nlohmann::json::array();
  nlohmann::json all = nlohmann::json::array();
  double double_sum = 0.0;
  int64_t integer_sum = 0;
};

void DecodePage(std::span<const uint8_t> page, const SchemaElement& leaf, int32_t num_values,
                ColumnSummary& summary) {
  size_t present = static_cast<size_t>(num_values);
  std::span<const uint8_t> values = page;
  if (leaf.repetition_type == Repetition::kOptional) {
    ByteReader prefix(page);
    absl::StatusOr<uint32_t> length = prefix.ReadFixed32();
    ASSERT_TRUE(length.ok());
    ASSERT_LE(*length, page.size() - 4);
    RleHybridDecoder levels(page.subspan(4, *length), 1);
    std::vector<uint32_t> definition(static_cast<size_t>(num_values));
    ASSERT_TRUE(levels.Decode(definition).ok());
    present = static_cast<size_t>(std::count(definition.begin(), definition.end(), 1u));
    values = page.subspan(4 + *length);
  }
  PlainDecoder decoder(values);
  switch (*leaf.type) {
    case PhysicalType::kBoolean: {
      std::vector<bool> out;
      ASSERT_TRUE(decoder.ReadBooleans(present, out).ok());
      for (bool v : out) {
        summary.all.push_back(v);
        summary.integer_sum += v ? 1 : 0;
      }
      break;
    }
    case PhysicalType::kInt64: {
      std::vector<int64_t> out;
      ASSERT_TRUE(decoder.ReadInt64(present, out).ok());
      for (int64_t v : out) {
        summary.all.push_back(v);
        summary.integer_sum += v;
      }
      break;
    }
    case PhysicalType::kDouble: {
      std::vector<double> out;
      ASSERT_TRUE(decoder.ReadDouble(present, out).ok());
      for (double v : out) {
        summary.all.push_back(v);
        summary.double_sum += v;
      }
      break;
    }
    case PhysicalType::kByteArray: {
      std::vector<std::string> out;
      ASSERT_TRUE(decoder.ReadByteArrays(present, out).ok());
      for (const std::string& v : out) {
        summary.all.push_back(v);
        summary.integer_sum += static_cast<int64_t>(v.size());
      }
      break;
    }
    default:
      FAIL() << "unexpected type";
  }
  summary.values += present;
}

TEST(PlainDecoderCorpusTest, DecodesThePlainV1FilesToTheExpectedValues) {
  const fs::path corpus = "../shared/data/parquet";
  if (!fs::exists(corpus)) GTEST_SKIP() << corpus << " is absent";
  for (const char* name : {"a2_pw_uncompressed_plain_v1", "a2_pw_lz4raw_plain_v1_required"}) {
    SCOPED_TRACE(name);
    const std::string path = (corpus / (std::string(name) + ".parquet")).string();
    std::ifstream json_in(corpus / (std::string(name) + ".expected.json"));
    ASSERT_TRUE(json_in);
    const nlohmann::json expected = nlohmann::json::parse(json_in);
    absl::StatusOr<std::vector<uint8_t>> bytes = ReadFileBytes(path);
    ASSERT_TRUE(bytes.ok()) << bytes.status();
    absl::StatusOr<FileMetaData> meta = ParseParquetFooter(*bytes, path);
    ASSERT_TRUE(meta.ok()) << meta.status();
    ASSERT_EQ(meta->row_groups.size(), 1u);
    for (size_t c = 0; c + 1 < meta->schema.size(); ++c) {
      const SchemaElement& leaf = meta->schema[c + 1];
      SCOPED_TRACE(leaf.name);
      const ColumnMetaData& column = *meta->row_groups[0].columns[c].meta_data;
      absl::StatusOr<std::vector<PageLocation>> pages = ListColumnChunkPages(*bytes, column);
      ASSERT_TRUE(pages.ok()) << pages.status();
      ColumnSummary summary;
      for (const PageLocation& page : *pages) {
        ASSERT_EQ(page.header.type, PageType::kDataPage);
        ASSERT_EQ(page.header.data_page_header->encoding, Encoding::kPlain);
        absl::StatusOr<std::vector<uint8_t>> data =
            ReadUncompressedPage(*bytes, column.codec, page);
        ASSERT_TRUE(data.ok()) << data.status();
        DecodePage(*data, leaf, page.header.data_page_header->num_values, summary);
      }
      const nlohmann::json& want = expected["columns"][leaf.name];
      ASSERT_EQ(summary.values, 2434u);
      EXPECT_EQ(want["nulls"].get<int>(), 0);
      const nlohmann::json first(summary.all.begin(), summary.all.begin() + 3);
      const nlohmann::json last(summary.all.end() - 3, summary.all.end());
      EXPECT_EQ(first, want["first"]);
      EXPECT_EQ(last, want["last"]);
      if (*leaf.type == PhysicalType::kDouble) {
        const double sum = want["sum"].get<double>();
        EXPECT_NEAR(summary.double_sum, sum, 1e-12 * std::abs(sum));
      } else {
        EXPECT_EQ(summary.integer_sum, want["sum"].get<int64_t>());
      }
    }
  }
}

}  // namespace
}  // namespace trajbench::argoverse2
