#include "datasets/waymo/tfrecord_writer.h"

#include <cerrno>
#include <utility>

#include "absl/strings/str_cat.h"
#include "datasets/waymo/crc32c.h"
#include "datasets/waymo/tfrecord_format.h"

namespace trajbench::waymo {

std::string EncodeTfRecord(std::string_view data) {
  std::string record(data.size() + kTfRecordOverheadBytes, '\0');
  auto* bytes = reinterpret_cast<unsigned char*>(record.data());
  StoreLittleEndian<kTfRecordLengthBytes>(data.size(), bytes);
  const std::string_view length_bytes(record.data(), kTfRecordLengthBytes);
  StoreLittleEndian<kTfRecordCrcBytes>(MaskTfRecordCrc(Crc32c(length_bytes)),
                                       bytes + kTfRecordLengthBytes);
  record.replace(kTfRecordHeaderBytes, data.size(), data.data(), data.size());
  StoreLittleEndian<kTfRecordCrcBytes>(MaskTfRecordCrc(Crc32c(data)),
                                       bytes + kTfRecordHeaderBytes + data.size());
  return record;
}

absl::StatusOr<TfRecordWriter> TfRecordWriter::Create(std::string path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (file == nullptr) {
    return absl::ErrnoToStatus(errno, absl::StrCat(path, ": cannot create TFRecord file"));
  }
  return TfRecordWriter(std::move(path), std::move(file));
}

absl::Status TfRecordWriter::Write(std::string_view data) {
  if (file_ == nullptr) {
    return absl::FailedPreconditionError(absl::StrCat(path_, ": write after Close()"));
  }
  const std::string record = EncodeTfRecord(data);
  if (std::fwrite(record.data(), 1, record.size(), file_.get()) != record.size()) {
    return absl::ErrnoToStatus(
        errno, absl::StrCat(path_, ": write of the record at offset ", bytes_written_, " failed"));
  }
  bytes_written_ += record.size();
  return absl::OkStatus();
}

absl::Status TfRecordWriter::Close() {
  if (file_ == nullptr) {
    return absl::FailedPreconditionError(absl::StrCat(path_, ": Close() called twice"));
  }
  const int result = std::fclose(file_.release());
  if (result != 0) {
    return absl::ErrnoToStatus(errno, absl::StrCat(path_, ": closing the file failed"));
  }
  return absl::OkStatus();
}

}  // namespace trajbench::waymo
