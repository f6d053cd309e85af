#include "datasets/waymo/tfrecord_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "datasets/waymo/crc32c.h"

namespace trajbench::waymo {
namespace {

using ::testing::HasSubstr;

std::string ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The 8 length bytes of a record of `n` data bytes, little-endian.
std::string LengthBytes(uint64_t n) {
  std::string bytes;
  for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<char>((n >> (8 * i)) & 0xFF));
  return bytes;
}

// Byte i of the little-endian encoding of `value`.
char Byte(uint32_t value, int i) { return static_cast<char>((value >> (8 * i)) & 0xFF); }

TEST(EncodeTfRecordTest, LaysOutLengthCrcsAndData) {
  const std::string record = EncodeTfRecord("123456789");
  ASSERT_EQ(record.size(), 9u + 16u);
  EXPECT_EQ(record.substr(0, 8), LengthBytes(9));
  const uint32_t length_crc = MaskTfRecordCrc(Crc32c(LengthBytes(9)));
  EXPECT_EQ(record.substr(8, 4), std::string({Byte(length_crc, 0), Byte(length_crc, 1),
                                              Byte(length_crc, 2), Byte(length_crc, 3)}));
  EXPECT_EQ(record.substr(12, 9), "123456789");
  // CRC32C("123456789") = 0xE3069283, masked by hand to 0xC78AB0E5, stored little-endian.
  EXPECT_EQ(record.substr(21, 4), std::string("\xE5\xB0\x8A\xC7", 4));
}

TEST(EncodeTfRecordTest, EmptyDataIsSixteenBytes) {
  const std::string record = EncodeTfRecord("");
  ASSERT_EQ(record.size(), 16u);
  EXPECT_EQ(record.substr(0, 8), std::string(8, '\0'));
  // CRC32C("") = 0, masked to 0xa282ead8.
  EXPECT_EQ(record.substr(12, 4), std::string("\xD8\xEA\x82\xA2", 4));
}

TEST(TfRecordWriterTest, WritesFramedRecordsBackToBack) {
  const std::string path = testing::TempDir() + "/tfrecord_writer_test_back_to_back.tfrecord";
  absl::StatusOr<TfRecordWriter> writer = TfRecordWriter::Create(path);
  ASSERT_TRUE(writer.ok()) << writer.status();
  ASSERT_TRUE(writer->Write("ab").ok());
  EXPECT_EQ(writer->bytes_written(), 18u);
  ASSERT_TRUE(writer->Write("").ok());
  EXPECT_EQ(writer->bytes_written(), 34u);
  ASSERT_TRUE(writer->Close().ok());
  EXPECT_EQ(ReadFileBytes(path), EncodeTfRecord("ab") + EncodeTfRecord(""));
}

TEST(TfRecordWriterTest, WriteOrCloseAfterCloseFails) {
  const std::string path = testing::TempDir() + "/tfrecord_writer_test_closed.tfrecord";
  absl::StatusOr<TfRecordWriter> writer = TfRecordWriter::Create(path);
  ASSERT_TRUE(writer.ok()) << writer.status();
  ASSERT_TRUE(writer->Close().ok());
  const absl::Status write = writer->Write("x");
  EXPECT_EQ(write.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(write.message(), HasSubstr(path));
  EXPECT_EQ(writer->Close().code(), absl::StatusCode::kFailedPrecondition);
}

TEST(TfRecordWriterTest, CreateInMissingDirectoryNamesThePath) {
  const std::string path = testing::TempDir() + "/no_such_directory/out.tfrecord";
  const absl::StatusOr<TfRecordWriter> writer = TfRecordWriter::Create(path);
  ASSERT_FALSE(writer.ok());
  EXPECT_EQ(writer.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(writer.status().message(), HasSubstr(path));
}

}  // namespace
}  // namespace trajbench::waymo
