#include "datasets/argoverse2/thrift_compact.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace trajbench::argoverse2 {
namespace {

using ::testing::HasSubstr;

// Field headers are (delta << 4) | type; the bytes below are worked out from the compact protocol
// specification by hand.
TEST(CompactDecoderTest, DecodesEveryFieldType) {
  const std::vector<uint8_t> bytes = {
      0x15, 0x0A,             // field 1, i32, zigzag 10 = 5
      0x18, 0x02, 'a',  'b',  // field 2, binary "ab"
      0x11,                   // field 3, bool true
      0x22,                   // field 5, bool false
      0x06, 0x28, 0x05,       // field 20 (long form, zigzag i16 40), i64, zigzag 5 = -3
      0x17, 0,    0,    0,    0,    0, 0, 0xF8, 0x3F,  // field 21, double 1.5
      0x19, 0x35, 0x02, 0x01, 0x04,                    // field 22, list<i32> of 3: 1, -1, 2
      0x1C, 0x13, 0xFF, 0x00,                          // field 23, struct {1: i8 -1}
      0x14, 0x01,                                      // field 24, i16 -1
      0x00};                                           // stop
  ByteReader reader(bytes);
  CompactDecoder decoder(reader);
  ASSERT_TRUE(decoder.BeginStruct().ok());

  FieldHeader field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 1);
  EXPECT_EQ(field.type, CompactType::kI32);
  EXPECT_EQ(*decoder.ReadI32(), 5);

  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 2);
  EXPECT_EQ(field.type, CompactType::kBinary);
  EXPECT_EQ(*decoder.ReadString(), "ab");

  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 3);
  EXPECT_EQ(field.type, CompactType::kBoolTrue);
  EXPECT_TRUE(field.bool_value);

  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 5);
  EXPECT_EQ(field.type, CompactType::kBoolFalse);
  EXPECT_FALSE(field.bool_value);

  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 20);
  EXPECT_EQ(field.type, CompactType::kI64);
  EXPECT_EQ(*decoder.ReadI64(), -3);

  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 21);
  EXPECT_EQ(field.type, CompactType::kDouble);
  EXPECT_EQ(*decoder.ReadDouble(), 1.5);

  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 22);
  ASSERT_EQ(field.type, CompactType::kList);
  ListHeader list = *decoder.ReadListHeader();
  EXPECT_EQ(list.element_type, CompactType::kI32);
  ASSERT_EQ(list.size, 3u);
  EXPECT_EQ(*decoder.ReadI32(), 1);
  EXPECT_EQ(*decoder.ReadI32(), -1);
  EXPECT_EQ(*decoder.ReadI32(), 2);

  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 23);
  ASSERT_EQ(field.type, CompactType::kStruct);
  ASSERT_TRUE(decoder.BeginStruct().ok());
  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 1);  // ids restart inside a nested struct
  EXPECT_EQ(field.type, CompactType::kI8);
  EXPECT_EQ(*decoder.ReadI8(), -1);
  EXPECT_EQ(decoder.ReadFieldHeader()->type, CompactType::kStop);
  ASSERT_TRUE(decoder.EndStruct().ok());

  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 24);  // the delta continues from the outer struct's field 23
  EXPECT_EQ(field.type, CompactType::kI16);
  EXPECT_EQ(*decoder.ReadI16(), -1);

  EXPECT_EQ(decoder.ReadFieldHeader()->type, CompactType::kStop);
  ASSERT_TRUE(decoder.EndStruct().ok());
  EXPECT_EQ(reader.remaining(), 0u);
}

TEST(CompactDecoderTest, SkipsUnknownFieldsOfEveryKind) {
  std::vector<uint8_t> bytes = {0x1B, 0x01, 0x85, 0x01,
                                'k',  0x0E,              // field 1, map<binary, i32> {"k": 7}
                                0x1A, 0x21, 0x01, 0x02,  // field 2, set<bool> {true, false}
                                0x19, 0xF3, 0x10};       // field 3, list<i8> of 16 (long size form)
  for (int i = 0; i < 16; ++i) bytes.push_back(static_cast<uint8_t>(i));
  const std::vector<uint8_t> tail = {
      0x1C, 0x18, 0x01, 'x', 0x1C, 0x11, 0x00, 0x00,     // field 4, struct {1: "x", 2: {1: true}}
      0x17, 0,    0,    0,   0,    0,    0,    0,    0,  // field 5, double
      0x16, 0xFF, 0x01,                                  // field 6, i64 (two-byte varint)
      0x11,                                              // field 7, bool true
      0x1B, 0x00,                                        // field 8, empty map
      0x15, 0x54,                                        // field 9, i32 42
      0x00};
  bytes.insert(bytes.end(), tail.begin(), tail.end());
  ByteReader reader(bytes);
  CompactDecoder decoder(reader);
  ASSERT_TRUE(decoder.BeginStruct().ok());
  for (int16_t id = 1; id <= 8; ++id) {
    absl::StatusOr<FieldHeader> field = decoder.ReadFieldHeader();
    ASSERT_TRUE(field.ok()) << field.status();
    EXPECT_EQ(field->id, id);
    ASSERT_TRUE(decoder.Skip(field->type).ok()) << "field " << id;
  }
  FieldHeader field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 9);
  EXPECT_EQ(*decoder.ReadI32(), 42);
  EXPECT_EQ(decoder.ReadFieldHeader()->type, CompactType::kStop);
  ASSERT_TRUE(decoder.EndStruct().ok());
  EXPECT_EQ(reader.remaining(), 0u);
}

// A struct whose field 1 is a struct whose field 1 is a struct ... `levels` deep.
std::vector<uint8_t> NestedStructs(int levels) {
  std::vector<uint8_t> bytes(levels - 1, 0x1C);
  bytes.insert(bytes.end(), levels, 0x00);
  return bytes;
}

TEST(CompactDecoderTest, SkipsNestingWithinTheDepthLimit) {
  const std::vector<uint8_t> bytes = NestedStructs(64);
  ByteReader reader(bytes);
  CompactDecoder decoder(reader);
  EXPECT_TRUE(decoder.Skip(CompactType::kStruct).ok());
  EXPECT_EQ(reader.remaining(), 0u);
}

TEST(CompactDecoderTest, RejectsNestingBeyondTheDepthLimit) {
  const std::vector<uint8_t> bytes = NestedStructs(65);
  ByteReader reader(bytes);
  CompactDecoder decoder(reader);
  absl::Status status = decoder.Skip(CompactType::kStruct);
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.message(), HasSubstr("nesting deeper than 64"));
}

TEST(CompactDecoderTest, RejectsDeeplyNestedLists) {
  // list<list<list<...>>> of one element each: header 0x19 = size 1, element type list.
  std::vector<uint8_t> bytes(100000, 0x19);
  ByteReader reader(bytes);
  CompactDecoder decoder(reader, 8);
  absl::Status status = decoder.Skip(CompactType::kList);
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(status.message(), HasSubstr("nesting deeper than 8"));
}

TEST(CompactDecoderTest, RejectsInvalidTypeIdWithOffset) {
  const std::vector<uint8_t> bytes = {0x15, 0x02, 0x1F, 0x00};
  ByteReader reader(bytes, 1000);
  CompactDecoder decoder(reader);
  ASSERT_TRUE(decoder.BeginStruct().ok());
  ASSERT_TRUE(decoder.ReadFieldHeader().ok());
  ASSERT_TRUE(decoder.ReadI32().ok());
  absl::StatusOr<FieldHeader> field = decoder.ReadFieldHeader();
  ASSERT_FALSE(field.ok());
  EXPECT_THAT(field.status().message(), HasSubstr("offset 1002"));
  EXPECT_THAT(field.status().message(), HasSubstr("invalid type id 15"));
}

TEST(CompactDecoderTest, RejectsListLargerThanTheRemainingBytes) {
  // list<i32> claiming 2147483647 elements: 0xF5 then ULEB128 0xFF 0xFF 0xFF 0xFF 0x07.
  const std::vector<uint8_t> bytes = {0xF5, 0xFF, 0xFF, 0xFF, 0xFF, 0x07, 0x02, 0x02};
  ByteReader reader(bytes);
  CompactDecoder decoder(reader);
  absl::StatusOr<ListHeader> list = decoder.ReadListHeader();
  ASSERT_FALSE(list.ok());
  EXPECT_THAT(list.status().message(), HasSubstr("2147483647"));
}

TEST(CompactDecoderTest, RejectsMapLargerThanTheRemainingBytes) {
  const std::vector<uint8_t> bytes = {0x03, 0x55, 0x02, 0x02, 0x02, 0x02};
  ByteReader reader(bytes);
  CompactDecoder decoder(reader);
  EXPECT_FALSE(decoder.ReadMapHeader().ok());
}

TEST(CompactDecoderTest, RejectsBinaryLongerThanTheRemainingBytes) {
  const std::vector<uint8_t> bytes = {0x05, 'a', 'b'};
  ByteReader reader(bytes);
  CompactDecoder decoder(reader);
  EXPECT_FALSE(decoder.ReadBinary().ok());
}

TEST(CompactDecoderTest, RejectsOutOfRangeI32AndI16) {
  // zigzag 2^32 = 0x80 0x80 0x80 0x80 0x10 decodes to 2^31, one past INT32_MAX.
  const std::vector<uint8_t> bytes = {0x80, 0x80, 0x80, 0x80, 0x10, 0x80, 0x80, 0x04};
  ByteReader reader(bytes);
  CompactDecoder decoder(reader);
  EXPECT_FALSE(decoder.ReadI32().ok());
  ByteReader reader16(std::span<const uint8_t>(bytes).subspan(5));
  CompactDecoder decoder16(reader16);
  EXPECT_FALSE(decoder16.ReadI16().ok());  // zigzag 65536 -> 32768
}

TEST(CompactDecoderTest, RejectsStructWithoutStop) {
  const std::vector<uint8_t> bytes = {0x15, 0x02, 0x15};
  ByteReader reader(bytes);
  CompactDecoder decoder(reader);
  EXPECT_FALSE(decoder.Skip(CompactType::kStruct).ok());
}

TEST(CompactDecoderTest, RejectsInvalidBooleanElement) {
  const std::vector<uint8_t> bytes = {0x21, 0x01, 0x07};
  ByteReader reader(bytes);
  CompactDecoder decoder(reader);
  EXPECT_FALSE(decoder.Skip(CompactType::kList).ok());
}

TEST(CompactDecoderTest, RejectsFieldHeaderOutsideAStruct) {
  const std::vector<uint8_t> bytes = {0x15, 0x02};
  ByteReader reader(bytes);
  CompactDecoder decoder(reader);
  EXPECT_FALSE(decoder.ReadFieldHeader().ok());
  EXPECT_FALSE(decoder.EndStruct().ok());
}

}  // namespace
}  // namespace trajbench::argoverse2
