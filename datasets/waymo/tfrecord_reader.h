// Reads TFRecord files (layout in tfrecord_format.h), checking both CRCs of every record.
//
// A TfRecordReader owns one open file and yields its records in order. Next() returns true and
// fills `*record` with the data of the next record, false at a clean end of file (the end falls
// exactly between two records), or an error. After an error the reader is stuck: every later
// Next() returns the same error. record_offset() is the byte offset of the header of the record
// last returned (or, after an error, of the record that failed). Errors are DataLoss for malformed
// content (truncated header, length CRC mismatch, a length beyond the end of the file, truncated
// data or data CRC, data CRC mismatch) and carry the errno-derived code for I/O failures; each
// message names the file, the offset of the record and the offset of the offending field. A length
// is checked against the bytes left in the file before any buffer is allocated, so a corrupt length
// never causes a huge allocation. The file size is taken at Open(): bytes appended later are not
// read. Not thread-safe; movable, not copyable.
#ifndef TRAJBENCH_DATASETS_WAYMO_TFRECORD_READER_H_
#define TRAJBENCH_DATASETS_WAYMO_TFRECORD_READER_H_

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace trajbench::waymo {

class TfRecordReader {
 public:
  // Opens a regular file for reading.
  static absl::StatusOr<TfRecordReader> Open(std::string path);

  // Reads the next record into `*record` (true), or reports a clean end of file (false).
  absl::StatusOr<bool> Next(std::string* record);

  // Moves to `offset`, which should be the header of a record (a record_offset() of an earlier
  // read): the next Next() reads the record there and checks it as usual. Clears an earlier
  // error. OutOfRange when `offset` is beyond the end of the file.
  absl::Status Seek(uint64_t offset);

  const std::string& path() const { return path_; }
  uint64_t file_size() const { return file_size_; }
  // Offset of the header of the record last read or attempted by Next() (0 before the first).
  uint64_t record_offset() const { return record_offset_; }

 private:
  struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };

  TfRecordReader(std::string path, std::unique_ptr<std::FILE, FileCloser> file, uint64_t size)
      : path_(std::move(path)), file_(std::move(file)), file_size_(size) {}

  // Reads exactly `size` bytes at the current position (the caller has checked they exist).
  absl::Status ReadExactly(char* destination, uint64_t size, uint64_t offset);
  absl::StatusOr<bool> ReadRecord(std::string* record);

  std::string path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  uint64_t file_size_ = 0;
  uint64_t position_ = 0;
  uint64_t record_offset_ = 0;
  absl::Status error_;
};

// Every record of the file at `path`, in order; the first error of TfRecordReader otherwise.
absl::StatusOr<std::vector<std::string>> ReadAllRecords(std::string path);

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_DATASETS_WAYMO_TFRECORD_READER_H_
