#include "datasets/waymo/tfrecord_reader.h"

#include <sys/stat.h>

#include <cerrno>
#include <string_view>

#include "absl/strings/str_cat.h"
#include "datasets/waymo/crc32c.h"
#include "datasets/waymo/tfrecord_format.h"

namespace trajbench::waymo {
namespace {

std::string Hex(uint32_t value) { return absl::StrCat("0x", absl::Hex(value, absl::kZeroPad8)); }

}  // namespace

absl::StatusOr<TfRecordReader> TfRecordReader::Open(std::string path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (file == nullptr) {
    return absl::ErrnoToStatus(errno, absl::StrCat(path, ": cannot open TFRecord file"));
  }
  struct stat info;
  if (fstat(fileno(file.get()), &info) != 0) {
    return absl::ErrnoToStatus(errno, absl::StrCat(path, ": cannot stat TFRecord file"));
  }
  if (!S_ISREG(info.st_mode)) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": not a regular file"));
  }
  return TfRecordReader(std::move(path), std::move(file), static_cast<uint64_t>(info.st_size));
}

absl::StatusOr<bool> TfRecordReader::Next(std::string* record) {
  if (!error_.ok()) return error_;
  absl::StatusOr<bool> result = ReadRecord(record);
  if (!result.ok()) error_ = result.status();
  return result;
}

absl::Status TfRecordReader::Seek(uint64_t offset) {
  if (offset > file_size_) {
    return absl::OutOfRangeError(absl::StrCat(
        path_, ": offset ", offset, " is beyond the end of the file (", file_size_, " bytes)"));
  }
  if (fseeko(file_.get(), static_cast<off_t>(offset), SEEK_SET) != 0) {
    return absl::ErrnoToStatus(errno, absl::StrCat(path_, ": cannot seek to offset ", offset));
  }
  position_ = offset;
  error_ = absl::OkStatus();
  return absl::OkStatus();
}

absl::Status TfRecordReader::ReadExactly(char* destination, uint64_t size, uint64_t offset) {
  if (std::fread(destination, 1, size, file_.get()) != size) {
    const int error = std::ferror(file_.get()) ? errno : 0;
    const std::string message =
        absl::StrCat(path_, ": reading ", size, " bytes at offset ", offset, " failed");
    return error != 0 ? absl::ErrnoToStatus(error, message)
                      : absl::DataLossError(absl::StrCat(message, " (file shrank while open)"));
  }
  return absl::OkStatus();
}

absl::StatusOr<bool> TfRecordReader::ReadRecord(std::string* record) {
  const uint64_t start = position_;
  if (start == file_size_) return false;
  record_offset_ = start;
  const std::string where = absl::StrCat(path_, ": record at offset ", start, ": ");
  const uint64_t remaining = file_size_ - start;
  if (remaining < kTfRecordHeaderBytes) {
    return absl::DataLossError(absl::StrCat(where, "truncated header: only ", remaining, " of ",
                                            kTfRecordHeaderBytes, " header bytes present"));
  }

  unsigned char header[kTfRecordHeaderBytes];
  if (absl::Status status =
          ReadExactly(reinterpret_cast<char*>(header), kTfRecordHeaderBytes, start);
      !status.ok()) {
    return status;
  }
  const std::string_view length_bytes(reinterpret_cast<const char*>(header), kTfRecordLengthBytes);
  const uint32_t stored_length_crc =
      static_cast<uint32_t>(LoadLittleEndian<kTfRecordCrcBytes>(header + kTfRecordLengthBytes));
  const uint32_t length_crc = MaskTfRecordCrc(Crc32c(length_bytes));
  if (stored_length_crc != length_crc) {
    return absl::DataLossError(absl::StrCat(
        where, "length CRC mismatch at offset ", start + kTfRecordLengthBytes, ": stored ",
        Hex(stored_length_crc), ", computed ", Hex(length_crc), " over the length bytes"));
  }

  const uint64_t length = LoadLittleEndian<kTfRecordLengthBytes>(header);
  const uint64_t data_offset = start + kTfRecordHeaderBytes;
  const uint64_t after_header = remaining - kTfRecordHeaderBytes;
  if (length > after_header) {
    if (length > file_size_) {
      return absl::DataLossError(absl::StrCat(where, "absurd length ", length, " at offset ", start,
                                              ": larger than the whole file (", file_size_,
                                              " bytes)"));
    }
    return absl::DataLossError(absl::StrCat(where, "truncated data: length ", length,
                                            " but the file ends at offset ", file_size_, ", only ",
                                            after_header, " data bytes present"));
  }
  if (after_header - length < kTfRecordCrcBytes) {
    return absl::DataLossError(absl::StrCat(where, "truncated data CRC at offset ",
                                            data_offset + length, ": only ", after_header - length,
                                            " of ", kTfRecordCrcBytes, " bytes present"));
  }

  record->resize(length);
  if (absl::Status status = ReadExactly(record->data(), length, data_offset); !status.ok()) {
    return status;
  }
  unsigned char footer[kTfRecordCrcBytes];
  const uint64_t crc_offset = data_offset + length;
  if (absl::Status status =
          ReadExactly(reinterpret_cast<char*>(footer), kTfRecordCrcBytes, crc_offset);
      !status.ok()) {
    return status;
  }
  const uint32_t stored_data_crc =
      static_cast<uint32_t>(LoadLittleEndian<kTfRecordCrcBytes>(footer));
  const uint32_t data_crc = MaskTfRecordCrc(Crc32c(*record));
  if (stored_data_crc != data_crc) {
    return absl::DataLossError(absl::StrCat(where, "data CRC mismatch at offset ", crc_offset,
                                            ": stored ", Hex(stored_data_crc), ", computed ",
                                            Hex(data_crc), " over ", length, " data bytes"));
  }
  position_ = crc_offset + kTfRecordCrcBytes;
  return true;
}

absl::StatusOr<std::vector<std::string>> ReadAllRecords(std::string path) {
  absl::StatusOr<TfRecordReader> reader = TfRecordReader::Open(std::move(path));
  if (!reader.ok()) return reader.status();
  std::vector<std::string> records;
  std::string record;
  while (true) {
    absl::StatusOr<bool> more = reader->Next(&record);
    if (!more.ok()) return more.status();
    if (!*more) return records;
    records.push_back(std::move(record));
  }
}

}  // namespace trajbench::waymo
