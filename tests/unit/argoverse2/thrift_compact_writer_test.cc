#include "datasets/argoverse2/thrift_compact_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "datasets/argoverse2/byte_reader.h"
#include "datasets/argoverse2/thrift_compact.h"

namespace trajbench::argoverse2 {
namespace {

using ::testing::ElementsAre;
using ::testing::ElementsAreArray;
using ::testing::HasSubstr;

std::vector<uint8_t> Bytes(CompactEncoder& encoder) {
  absl::StatusOr<std::vector<uint8_t>> bytes = encoder.Finish();
  EXPECT_TRUE(bytes.ok()) << bytes.status();
  return bytes.ok() ? *bytes : std::vector<uint8_t>{};
}

// Every expected byte below is worked out by hand from the compact protocol specification: a
// short field header is (delta << 4) | type, i32 is zigzag ULEB128, a binary is length + bytes.
TEST(CompactEncoderTest, EncodesAStructOfI32AndString) {
  CompactEncoder encoder;
  encoder.BeginStruct();
  encoder.WriteI32Field(1, 1);
  encoder.WriteStringField(2, "ab");
  encoder.EndStruct();
  EXPECT_THAT(Bytes(encoder), ElementsAre(0x15, 0x02, 0x18, 0x02, 'a', 'b', 0x00));
}

TEST(CompactEncoderTest, UsesTheLongFormForLargeOrNonIncreasingDeltas) {
  CompactEncoder encoder;
  encoder.BeginStruct();
  encoder.WriteI8Field(1, 7);    // 0x13 0x07
  encoder.WriteI8Field(16, -1);  // delta 15: 0xF3 0xFF
  encoder.WriteI8Field(32, 0);   // delta 16: type 0x03, zigzag(32) = 64 = 0x40
  encoder.WriteI8Field(5, 1);    // delta -27: type 0x03, zigzag(5) = 10 = 0x0A
  encoder.WriteI8Field(300, 2);  // zigzag(300) = 600 = 0xD8 0x04
  encoder.EndStruct();
  EXPECT_THAT(Bytes(encoder), ElementsAre(0x13, 0x07, 0xF3, 0xFF, 0x03, 0x40, 0x00, 0x03, 0x0A,
                                          0x01, 0x03, 0xD8, 0x04, 0x02, 0x00));
}

TEST(CompactEncoderTest, CarriesBooleanFieldsInTheHeader) {
  CompactEncoder encoder;
  encoder.BeginStruct();
  encoder.WriteBoolField(1, true);    // 0x11
  encoder.WriteBoolField(2, false);   // 0x12
  encoder.WriteBoolField(40, true);   // long form: 0x01, zigzag(40) = 80 = 0x50
  encoder.WriteBoolField(41, false);  // 0x12
  encoder.EndStruct();
  EXPECT_THAT(Bytes(encoder), ElementsAre(0x11, 0x12, 0x01, 0x50, 0x12, 0x00));
}

TEST(CompactEncoderTest, EncodesIntegersAsZigZagVarints) {
  CompactEncoder encoder;
  encoder.WriteI16(-1);                                   // 1
  encoder.WriteI16(64);                                   // 128 = 0x80 0x01
  encoder.WriteI32(-64);                                  // 127 = 0x7F
  encoder.WriteI32(std::numeric_limits<int32_t>::max());  // 0xFFFFFFFE = FE FF FF FF 0F
  encoder.WriteI64(std::numeric_limits<int64_t>::min());  // 2^64 - 1: nine 0xFF then 0x01
  encoder.WriteI64(0);
  EXPECT_THAT(Bytes(encoder),
              ElementsAre(0x01, 0x80, 0x01, 0x7F, 0xFE, 0xFF, 0xFF, 0xFF, 0x0F, 0xFF, 0xFF, 0xFF,
                          0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x01, 0x00));
}

TEST(CompactEncoderTest, ZigZagMapsSmallMagnitudesToSmallCodes) {
  EXPECT_EQ(ZigZagEncode(0), 0u);
  EXPECT_EQ(ZigZagEncode(-1), 1u);
  EXPECT_EQ(ZigZagEncode(1), 2u);
  EXPECT_EQ(ZigZagEncode(-2), 3u);
  EXPECT_EQ(ZigZagEncode(std::numeric_limits<int64_t>::max()), 0xFFFFFFFFFFFFFFFEu);
}

TEST(CompactEncoderTest, EncodesDoublesLittleEndian) {
  CompactEncoder encoder;
  encoder.WriteDouble(1.0);   // 0x3FF0000000000000
  encoder.WriteDouble(-2.5);  // 0xC004000000000000
  EXPECT_THAT(Bytes(encoder),
              ElementsAre(0, 0, 0, 0, 0, 0, 0xF0, 0x3F, 0, 0, 0, 0, 0, 0, 0x04, 0xC0));
}

TEST(CompactEncoderTest, EncodesShortAndLongListHeaders) {
  CompactEncoder encoder;
  encoder.BeginStruct();
  encoder.BeginListField(1, CompactType::kI32, 3);  // 0x19, 0x35
  encoder.WriteI32(1);
  encoder.WriteI32(-1);
  encoder.WriteI32(2);
  encoder.BeginListField(2, CompactType::kBinary, 20);  // 0x19, 0xF8, 20 = 0x14
  for (int i = 0; i < 20; ++i) encoder.WriteString(i % 2 == 0 ? "" : "x");
  encoder.EndStruct();
  std::vector<uint8_t> expected = {0x19, 0x35, 0x02, 0x01, 0x04, 0x19, 0xF8, 0x14};
  for (int i = 0; i < 20; ++i) {
    if (i % 2 == 0) {
      expected.push_back(0x00);
    } else {
      expected.push_back(0x01);
      expected.push_back('x');
    }
  }
  expected.push_back(0x00);
  EXPECT_THAT(Bytes(encoder), ElementsAreArray(expected));
}

TEST(CompactEncoderTest, WritesBooleanListElementsAsOneByte) {
  CompactEncoder encoder;
  encoder.WriteListHeader(CompactType::kBoolTrue, 2);  // 0x21
  encoder.WriteBoolElement(true);
  encoder.WriteBoolElement(false);
  const std::vector<uint8_t> bytes = Bytes(encoder);
  EXPECT_THAT(bytes, ElementsAre(0x21, 0x01, 0x00));

  ByteReader reader(bytes);
  CompactDecoder decoder(reader);
  const ListHeader list = *decoder.ReadListHeader();
  EXPECT_EQ(list.size, 2u);
  EXPECT_TRUE(*decoder.ReadBoolElement());
  EXPECT_FALSE(*decoder.ReadBoolElement());
}

// A nested struct restarts the deltas at 0; after it the outer struct continues from its own id.
TEST(CompactEncoderTest, NestsStructsWithTheirOwnFieldIds) {
  CompactEncoder encoder;
  encoder.BeginStruct();
  encoder.BeginStructField(3);  // 0x3C
  encoder.WriteI32Field(1, 0);  // 0x15 0x00
  encoder.EndStruct();          // 0x00
  encoder.WriteI8Field(4, 9);   // 0x13 0x09
  encoder.EndStruct();          // 0x00
  EXPECT_THAT(Bytes(encoder), ElementsAre(0x3C, 0x15, 0x00, 0x00, 0x13, 0x09, 0x00));
}

TEST(CompactEncoderTest, EncodesBinaryWithAVarintLength) {
  CompactEncoder encoder;
  const std::vector<uint8_t> value(200, 0xAB);  // length 200 = 0xC8 0x01
  encoder.WriteBinary(value);
  const std::vector<uint8_t> bytes = Bytes(encoder);
  ASSERT_EQ(bytes.size(), 202u);
  EXPECT_EQ(bytes[0], 0xC8);
  EXPECT_EQ(bytes[1], 0x01);
  EXPECT_EQ(bytes[2], 0xAB);
  EXPECT_EQ(bytes[201], 0xAB);
}

// The existing decoder, written independently from the specification, reads back what the encoder
// wrote.
TEST(CompactEncoderTest, IsReadBackByTheDecoder) {
  CompactEncoder encoder;
  encoder.BeginStruct();
  encoder.WriteI64Field(2, -1234567890123);
  encoder.WriteBoolField(3, true);
  encoder.BeginStructField(30);
  encoder.WriteStringField(1, "caf\xC3\xA9");
  encoder.EndStruct();
  encoder.BeginListField(31, CompactType::kI32, 16);
  for (int32_t i = 0; i < 16; ++i) encoder.WriteI32(i * 1000 - 7000);
  encoder.WriteFieldHeader(CompactType::kDouble, 32);
  encoder.WriteDouble(0.1);
  encoder.EndStruct();
  const std::vector<uint8_t> bytes = Bytes(encoder);

  ByteReader reader(bytes);
  CompactDecoder decoder(reader);
  ASSERT_TRUE(decoder.BeginStruct().ok());
  FieldHeader field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 2);
  EXPECT_EQ(*decoder.ReadI64(), -1234567890123);
  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 3);
  EXPECT_TRUE(field.bool_value);
  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 30);
  EXPECT_EQ(field.type, CompactType::kStruct);
  ASSERT_TRUE(decoder.BeginStruct().ok());
  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 1);
  EXPECT_EQ(*decoder.ReadString(), "caf\xC3\xA9");
  EXPECT_EQ(decoder.ReadFieldHeader()->type, CompactType::kStop);
  ASSERT_TRUE(decoder.EndStruct().ok());
  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 31);
  const ListHeader list = *decoder.ReadListHeader();
  EXPECT_EQ(list.element_type, CompactType::kI32);
  ASSERT_EQ(list.size, 16u);
  for (int32_t i = 0; i < 16; ++i) EXPECT_EQ(*decoder.ReadI32(), i * 1000 - 7000);
  field = *decoder.ReadFieldHeader();
  EXPECT_EQ(field.id, 32);
  EXPECT_EQ(*decoder.ReadDouble(), 0.1);
  EXPECT_EQ(decoder.ReadFieldHeader()->type, CompactType::kStop);
  ASSERT_TRUE(decoder.EndStruct().ok());
  EXPECT_EQ(reader.remaining(), 0u);
}

TEST(CompactEncoderTest, ReportsAFieldOutsideAStruct) {
  CompactEncoder encoder;
  encoder.WriteI32Field(1, 5);
  absl::StatusOr<std::vector<uint8_t>> bytes = encoder.Finish();
  ASSERT_FALSE(bytes.ok());
  EXPECT_THAT(bytes.status().message(), HasSubstr("field 1 outside a struct"));
}

TEST(CompactEncoderTest, ReportsEndStructWithoutAnOpenStruct) {
  CompactEncoder encoder;
  encoder.BeginStruct();
  encoder.EndStruct();
  encoder.EndStruct();
  absl::StatusOr<std::vector<uint8_t>> bytes = encoder.Finish();
  ASSERT_FALSE(bytes.ok());
  EXPECT_THAT(bytes.status().message(), HasSubstr("offset 1: EndStruct without an open struct"));
}

TEST(CompactEncoderTest, ReportsAStructLeftOpen) {
  CompactEncoder encoder;
  encoder.BeginStruct();
  encoder.BeginStructField(1);
  absl::StatusOr<std::vector<uint8_t>> bytes = encoder.Finish();
  ASSERT_FALSE(bytes.ok());
  EXPECT_THAT(bytes.status().message(), HasSubstr("2 struct(s) still open"));
}

TEST(CompactEncoderTest, ReportsABooleanOrStopTypeInWriteFieldHeader) {
  CompactEncoder encoder;
  encoder.BeginStruct();
  encoder.WriteFieldHeader(CompactType::kBoolTrue, 4);
  encoder.EndStruct();
  absl::StatusOr<std::vector<uint8_t>> bytes = encoder.Finish();
  ASSERT_FALSE(bytes.ok());
  EXPECT_THAT(bytes.status().message(), HasSubstr("field 4: WriteFieldHeader with type 1"));

  CompactEncoder stop;
  stop.BeginStruct();
  stop.WriteFieldHeader(CompactType::kStop, 2);
  stop.EndStruct();
  EXPECT_FALSE(stop.Finish().ok());
}

}  // namespace
}  // namespace trajbench::argoverse2
