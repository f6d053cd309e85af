#include "datasets/waymo/tfrecord_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "datasets/waymo/crc32c.h"
#include "datasets/waymo/tfrecord_writer.h"

namespace trajbench::waymo {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string TempPath(const std::string& name) { return testing::TempDir() + "/" + name; }

void WriteFileBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

std::string ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// 1 MiB of a non-repeating-looking pattern.
std::string OneMebibyte() {
  std::string data(1 << 20, '\0');
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<char>((i * 131 + i / 7) & 0xFF);
  return data;
}

TEST(TfRecordReaderTest, RoundTripsRecordsWithTheirOffsets) {
  const std::string path = TempPath("tfrecord_reader_test_round_trip.tfrecord");
  const std::vector<std::string> records = {"", "x", OneMebibyte(), "hello", ""};
  {
    absl::StatusOr<TfRecordWriter> writer = TfRecordWriter::Create(path);
    ASSERT_TRUE(writer.ok()) << writer.status();
    for (const std::string& record : records) ASSERT_TRUE(writer->Write(record).ok());
    ASSERT_TRUE(writer->Close().ok());
  }
  // Each record takes its size + 16 bytes: 16, 17, 1048592, 21, 16.
  const std::vector<uint64_t> offsets = {0, 16, 33, 1048625, 1048646};

  absl::StatusOr<TfRecordReader> reader = TfRecordReader::Open(path);
  ASSERT_TRUE(reader.ok()) << reader.status();
  EXPECT_EQ(reader->file_size(), 1048662u);
  std::string record;
  for (size_t i = 0; i < records.size(); ++i) {
    const absl::StatusOr<bool> more = reader->Next(&record);
    ASSERT_TRUE(more.ok()) << more.status();
    ASSERT_TRUE(*more) << "record " << i;
    EXPECT_EQ(reader->record_offset(), offsets[i]) << "record " << i;
    EXPECT_EQ(record, records[i]) << "record " << i;
  }
  const absl::StatusOr<bool> end = reader->Next(&record);
  ASSERT_TRUE(end.ok()) << end.status();
  EXPECT_FALSE(*end);

  const absl::StatusOr<std::vector<std::string>> all = ReadAllRecords(path);
  ASSERT_TRUE(all.ok()) << all.status();
  EXPECT_EQ(*all, records);
}

TEST(TfRecordReaderTest, SeekReadsTheRecordAtAnOffsetAndClearsAnError) {
  const std::string path = TempPath("tfrecord_reader_test_seek.tfrecord");
  {
    absl::StatusOr<TfRecordWriter> writer = TfRecordWriter::Create(path);
    ASSERT_TRUE(writer.ok()) << writer.status();
    for (const char* record : {"first", "second", "third"}) ASSERT_TRUE(writer->Write(record).ok());
    ASSERT_TRUE(writer->Close().ok());
  }
  // Records of 5, 6 and 5 bytes take 21, 22 and 21 bytes: "third" starts at 43, the file is 64.
  absl::StatusOr<TfRecordReader> reader = TfRecordReader::Open(path);
  ASSERT_TRUE(reader.ok()) << reader.status();
  std::string record;
  ASSERT_TRUE(reader->Seek(43).ok());
  ASSERT_TRUE(*reader->Next(&record));
  EXPECT_EQ(record, "third");
  EXPECT_EQ(reader->record_offset(), 43u);
  // Inside a record the framing check fails; a seek back to a header recovers.
  ASSERT_TRUE(reader->Seek(3).ok());
  EXPECT_EQ(reader->Next(&record).status().code(), absl::StatusCode::kDataLoss);
  ASSERT_TRUE(reader->Seek(21).ok());
  ASSERT_TRUE(*reader->Next(&record));
  EXPECT_EQ(record, "second");
  // At the end: a clean end of file; beyond it: OutOfRange naming the offset.
  ASSERT_TRUE(reader->Seek(64).ok());
  EXPECT_FALSE(*reader->Next(&record));
  const absl::Status beyond = reader->Seek(65);
  EXPECT_EQ(beyond.code(), absl::StatusCode::kOutOfRange);
  EXPECT_THAT(std::string(beyond.message()), HasSubstr("offset 65"));
}

TEST(TfRecordReaderTest, EmptyFileHasNoRecords) {
  const std::string path = TempPath("tfrecord_reader_test_empty.tfrecord");
  WriteFileBytes(path, "");
  const absl::StatusOr<std::vector<std::string>> all = ReadAllRecords(path);
  ASSERT_TRUE(all.ok()) << all.status();
  EXPECT_TRUE(all->empty());
}

TEST(TfRecordReaderTest, MissingFileIsNotFoundAndNamesThePath) {
  const std::string path = TempPath("tfrecord_reader_test_does_not_exist.tfrecord");
  const absl::StatusOr<TfRecordReader> reader = TfRecordReader::Open(path);
  ASSERT_FALSE(reader.ok());
  EXPECT_EQ(reader.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(reader.status().message(), HasSubstr(path));
}

TEST(TfRecordReaderTest, DirectoryIsRejected) {
  const absl::StatusOr<TfRecordReader> reader = TfRecordReader::Open(testing::TempDir());
  ASSERT_FALSE(reader.ok());
  EXPECT_EQ(reader.status().code(), absl::StatusCode::kInvalidArgument);
}

// Two records: "first" occupies bytes 0..20; "second record" (13 bytes) starts at 21 with its
// length at 21..28, length CRC at 29..32, data at 33..45 and data CRC at 46..49; 50 bytes total.
class CorruptTfRecordTest : public testing::Test {
 protected:
  static constexpr uint64_t kSecondRecord = 21;

  CorruptTfRecordTest()
      : path_(TempPath(std::string("tfrecord_reader_test_") +
                       testing::UnitTest::GetInstance()->current_test_info()->name() +
                       ".tfrecord")),
        bytes_(EncodeTfRecord("first") + EncodeTfRecord("second record")) {}

  // Writes `bytes` to the file, reads "first" successfully, and returns the error of the second
  // Next() (checking that a third Next() repeats it).
  absl::Status SecondRecordError(const std::string& bytes) {
    WriteFileBytes(path_, bytes);
    absl::StatusOr<TfRecordReader> reader = TfRecordReader::Open(path_);
    if (!reader.ok()) return reader.status();
    std::string record;
    const absl::StatusOr<bool> first = reader->Next(&record);
    EXPECT_TRUE(first.ok() && *first && record == "first") << first.status();
    const absl::StatusOr<bool> second = reader->Next(&record);
    EXPECT_FALSE(second.ok()) << "second record read without error";
    EXPECT_EQ(reader->record_offset(), kSecondRecord);
    const absl::StatusOr<bool> again = reader->Next(&record);
    EXPECT_EQ(again.status(), second.status());
    EXPECT_EQ(second.status().code(), absl::StatusCode::kDataLoss);
    EXPECT_THAT(second.status().message(), HasSubstr(path_));
    EXPECT_THAT(second.status().message(), HasSubstr("record at offset 21: "));
    return second.status();
  }

  std::string FlipBit(size_t byte, int bit) const {
    std::string corrupt = bytes_;
    corrupt[byte] = static_cast<char>(corrupt[byte] ^ (1 << bit));
    return corrupt;
  }

  const std::string path_;
  const std::string bytes_;
};

TEST_F(CorruptTfRecordTest, IntactFileReadsBothRecords) {
  ASSERT_EQ(bytes_.size(), 50u);
  WriteFileBytes(path_, bytes_);
  const absl::StatusOr<std::vector<std::string>> all = ReadAllRecords(path_);
  ASSERT_TRUE(all.ok()) << all.status();
  EXPECT_THAT(*all, ElementsAre("first", "second record"));
}

TEST_F(CorruptTfRecordTest, FlippedLengthBitIsALengthCrcMismatch) {
  EXPECT_THAT(SecondRecordError(FlipBit(21, 0)).message(),
              HasSubstr("length CRC mismatch at offset 29"));
}

TEST_F(CorruptTfRecordTest, FlippedHighLengthBitIsALengthCrcMismatch) {
  EXPECT_THAT(SecondRecordError(FlipBit(28, 7)).message(),
              HasSubstr("length CRC mismatch at offset 29"));
}

TEST_F(CorruptTfRecordTest, FlippedLengthCrcBitIsALengthCrcMismatch) {
  EXPECT_THAT(SecondRecordError(FlipBit(31, 3)).message(),
              HasSubstr("length CRC mismatch at offset 29"));
}

TEST_F(CorruptTfRecordTest, FlippedDataBitIsADataCrcMismatch) {
  EXPECT_THAT(SecondRecordError(FlipBit(40, 5)).message(),
              HasSubstr("data CRC mismatch at offset 46"));
}

TEST_F(CorruptTfRecordTest, FlippedDataCrcBitIsADataCrcMismatch) {
  EXPECT_THAT(SecondRecordError(FlipBit(48, 1)).message(),
              HasSubstr("data CRC mismatch at offset 46"));
}

TEST_F(CorruptTfRecordTest, TruncationInsideTheHeader) {
  EXPECT_THAT(SecondRecordError(bytes_.substr(0, 26)).message(),
              HasSubstr("truncated header: only 5 of 12 header bytes present"));
}

TEST_F(CorruptTfRecordTest, TruncationInsideTheData) {
  EXPECT_THAT(SecondRecordError(bytes_.substr(0, 40)).message(),
              HasSubstr("truncated data: length 13 but the file ends at offset 40, only 7 data "
                        "bytes present"));
}

TEST_F(CorruptTfRecordTest, TruncationInsideTheDataCrc) {
  EXPECT_THAT(SecondRecordError(bytes_.substr(0, 48)).message(),
              HasSubstr("truncated data CRC at offset 46: only 2 of 4 bytes present"));
}

// A header with a correct length CRC but a length of 2^40: the reader must refuse it from the file
// size alone (file: 21 + 12 + 4 = 37 bytes).
TEST_F(CorruptTfRecordTest, LengthBeyondTheFileIsRejectedBeforeReading) {
  std::string length(8, '\0');
  length[5] = '\x01';
  const uint32_t crc = MaskTfRecordCrc(Crc32c(length));
  std::string header = length;
  for (int i = 0; i < 4; ++i) header.push_back(static_cast<char>((crc >> (8 * i)) & 0xFF));
  const std::string bytes = bytes_.substr(0, 21) + header + "data";
  EXPECT_THAT(SecondRecordError(bytes).message(),
              HasSubstr("absurd length 1099511627776 at offset 21: larger than the whole file "
                        "(37 bytes)"));
}

// The real Waymo sample files. /work/shared/data/wo/SOURCES.md states that each holds exactly one
// record and gives the file sizes (952963 and 1182920 bytes), so the one record's data is the file
// size minus the 16 framing bytes; it also gives the scenario id each record carries.
struct RealFile {
  const char* path;
  uint64_t file_bytes;
  const char* scenario_id;
};

class RealTfRecordTest : public testing::TestWithParam<RealFile> {};

TEST_P(RealTfRecordTest, ReadsOneRecordWithValidCrcs) {
  const RealFile& file = GetParam();
  if (!std::filesystem::exists(file.path)) {
    GTEST_SKIP() << "sample file " << file.path << " is missing (run from the repository root)";
  }
  ASSERT_EQ(std::filesystem::file_size(file.path), file.file_bytes);

  // Independent check of the framing: the first 8 bytes, little-endian, are the data length.
  const std::string raw = ReadFileBytes(file.path);
  uint64_t length = 0;
  for (int i = 7; i >= 0; --i) length = (length << 8) | static_cast<unsigned char>(raw[i]);
  EXPECT_EQ(length, file.file_bytes - 16);

  const absl::StatusOr<std::vector<std::string>> records = ReadAllRecords(file.path);
  ASSERT_TRUE(records.ok()) << records.status();
  ASSERT_EQ(records->size(), 1u);
  EXPECT_EQ((*records)[0].size(), file.file_bytes - 16);
  EXPECT_THAT((*records)[0], HasSubstr(file.scenario_id));
}

INSTANTIATE_TEST_SUITE_P(
    WaymoSamples, RealTfRecordTest,
    testing::Values(RealFile{"../shared/data/wo/motion_data_one_scenario.tfrecord", 952963,
                             "637f20cafde22ff8"},
                    RealFile{"../shared/data/wo/motion_data_one_example.tfrecord", 1182920,
                             "a3bb37c25ce56418"}),
    [](const testing::TestParamInfo<RealFile>& info) {
      return info.index == 0 ? std::string("OneScenario") : std::string("OneExample");
    });

}  // namespace
}  // namespace trajbench::waymo
