// Writes TFRecord files (layout in tfrecord_format.h) with correct masked CRC-32C values. Used by
// the tests and by the synthetic data generator; the output is readable by TensorFlow.
//
// EncodeTfRecord(data) is the framed record as bytes. A TfRecordWriter owns one open file:
// Create() truncates or creates it, Write() appends one record, Close() flushes and reports any
// write error; a writer destroyed without Close() still closes the file but its errors are lost.
// Every error names the file. Not thread-safe; movable, not copyable.
#ifndef TRAJBENCH_DATASETS_WAYMO_TFRECORD_WRITER_H_
#define TRAJBENCH_DATASETS_WAYMO_TFRECORD_WRITER_H_

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace trajbench::waymo {

// `data` framed as one TFRecord record (data.size() + 16 bytes).
std::string EncodeTfRecord(std::string_view data);

class TfRecordWriter {
 public:
  // Opens `path` for writing, truncating an existing file.
  static absl::StatusOr<TfRecordWriter> Create(std::string path);

  // Appends one record. FailedPrecondition after Close().
  absl::Status Write(std::string_view data);

  // Flushes and closes the file. FailedPrecondition if already closed.
  absl::Status Close();

  const std::string& path() const { return path_; }
  // Bytes written so far (the offset at which the next record starts).
  uint64_t bytes_written() const { return bytes_written_; }

 private:
  struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };

  TfRecordWriter(std::string path, std::unique_ptr<std::FILE, FileCloser> file)
      : path_(std::move(path)), file_(std::move(file)) {}

  std::string path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  uint64_t bytes_written_ = 0;
};

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_DATASETS_WAYMO_TFRECORD_WRITER_H_
