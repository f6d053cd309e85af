// The files of one uploaded submission (the server's ScoreSubmission), received in chunks and kept
// in a private temporary directory until they are scored.
//
// Create makes the directory with mkdtemp (mode 0700) under the system's temporary directory
// (TMPDIR, else /tmp); the destructor removes it with everything in it, whatever happened before.
// A file is announced with BeginFile (its name, size and sha256) and its bytes follow with Append;
// Finish ends the upload. Every check is an InvalidArgument naming the request field:
// - "file.name": empty, longer than 255 bytes, holding '/', "..", or a NUL byte, or a name
//   announced twice;
// - "file.size_bytes": negative, the announced sizes together above `max_total_bytes` (checked
//   when the file is announced, before its bytes are read), a file receiving more bytes than it
//   announced (refused at the chunk that overflows), or fewer (at the next BeginFile or Finish);
// - "file.sha256": the received bytes (hashed as they arrive) hash to another value (lower or
//   upper case hex accepted);
// - "chunk": bytes before any file; "file": no file at all (Finish), more than kMaxSpoolFiles.
// A file that cannot be written is Internal naming it. paths() lists the files in upload order.
#ifndef TRAJBENCH_SERVER_SCORING_SUBMISSION_SPOOL_H_
#define TRAJBENCH_SERVER_SCORING_SUBMISSION_SPOOL_H_

#include <cstdint>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/argoverse2/sha256.h"

namespace trajbench::scoring {

inline constexpr size_t kMaxSpoolFileNameBytes = 255;
inline constexpr size_t kMaxSpoolFiles = 4096;

// OK for a plain file name (the rules of "file.name" above), InvalidArgument naming the field.
absl::Status CheckSubmissionFileName(std::string_view name);

class SubmissionSpool {
 public:
  static absl::StatusOr<std::unique_ptr<SubmissionSpool>> Create(int64_t max_total_bytes);
  ~SubmissionSpool();
  SubmissionSpool(const SubmissionSpool&) = delete;
  SubmissionSpool& operator=(const SubmissionSpool&) = delete;

  absl::Status BeginFile(std::string_view name, int64_t size_bytes, std::string_view sha256);
  absl::Status Append(std::string_view chunk);
  absl::Status Finish();

  const std::string& directory() const { return directory_; }
  const std::vector<std::string>& paths() const { return paths_; }

 private:
  SubmissionSpool(std::string directory, int64_t max_total_bytes);
  // Checks the size and the hash of the file being received and closes it.
  absl::Status EndFile();

  std::string directory_;
  int64_t max_total_bytes_;
  int64_t announced_total_bytes_ = 0;
  std::vector<std::string> paths_;
  std::set<std::string> names_;
  // The file being received.
  bool receiving_ = false;
  std::string name_;
  int64_t expected_bytes_ = 0;
  int64_t received_bytes_ = 0;
  std::string expected_sha256_;
  argoverse2::Sha256Hasher hasher_;  // of the bytes received so far
  std::ofstream out_;
};

}  // namespace trajbench::scoring

#endif  // TRAJBENCH_SERVER_SCORING_SUBMISSION_SPOOL_H_
