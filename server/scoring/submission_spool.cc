#include "server/scoring/submission_spool.h"

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/sha256.h"

namespace trajbench::scoring {
namespace {

namespace fs = std::filesystem;

}  // namespace

absl::Status CheckSubmissionFileName(std::string_view name) {
  const std::string shown(name.substr(0, 64));
  if (name.empty()) return absl::InvalidArgumentError("file.name: empty");
  if (name.size() > kMaxSpoolFileNameBytes) {
    return absl::InvalidArgumentError(absl::StrCat("file.name: '", shown, "...' is ", name.size(),
                                                   " bytes long (at most ", kMaxSpoolFileNameBytes,
                                                   ")"));
  }
  if (name.find('/') != std::string_view::npos || name.find("..") != std::string_view::npos ||
      name.find('\0') != std::string_view::npos) {
    return absl::InvalidArgumentError(absl::StrCat(
        "file.name: '", shown, "' is not a plain file name (no '/', no '..', no NUL byte)"));
  }
  return absl::OkStatus();
}

SubmissionSpool::SubmissionSpool(std::string directory, int64_t max_total_bytes)
    : directory_(std::move(directory)), max_total_bytes_(max_total_bytes) {}

absl::StatusOr<std::unique_ptr<SubmissionSpool>> SubmissionSpool::Create(int64_t max_total_bytes) {
  std::error_code error;
  const fs::path parent = fs::temp_directory_path(error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("no temporary directory for the submission: ", error.message()));
  }
  std::string pattern = (parent / "trajbench_score_XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    return absl::InternalError(
        absl::StrCat("cannot create a directory in ", parent.string(), ": ", std::strerror(errno)));
  }
  return std::unique_ptr<SubmissionSpool>(new SubmissionSpool(pattern, max_total_bytes));
}

SubmissionSpool::~SubmissionSpool() {
  if (out_.is_open()) out_.close();
  std::error_code error;
  fs::remove_all(directory_, error);
}

absl::Status SubmissionSpool::BeginFile(std::string_view name, int64_t size_bytes,
                                        std::string_view sha256) {
  if (receiving_) {
    if (absl::Status ended = EndFile(); !ended.ok()) return ended;
  }
  if (absl::Status valid = CheckSubmissionFileName(name); !valid.ok()) return valid;
  const std::string file_name(name);
  if (names_.count(file_name) > 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("file.name: '", file_name, "' is announced twice"));
  }
  if (names_.size() >= kMaxSpoolFiles) {
    return absl::InvalidArgumentError(
        absl::StrCat("file: more than ", kMaxSpoolFiles, " files in one submission"));
  }
  if (size_bytes < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("file.size_bytes: ", size_bytes, " for '", file_name, "' is negative"));
  }
  if (size_bytes > max_total_bytes_ - announced_total_bytes_) {
    return absl::InvalidArgumentError(absl::StrCat(
        "file.size_bytes: '", file_name, "' (", size_bytes, " bytes) brings the submission above ",
        "the server's limit of ", max_total_bytes_, " bytes"));
  }
  announced_total_bytes_ += size_bytes;
  const std::string path = (fs::path(directory_) / file_name).string();
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) return absl::InternalError(absl::StrCat("cannot create the spooled file ", path));
  names_.insert(file_name);
  paths_.push_back(path);
  receiving_ = true;
  name_ = file_name;
  expected_bytes_ = size_bytes;
  received_bytes_ = 0;
  expected_sha256_ = absl::AsciiStrToLower(std::string(sha256));
  hasher_ = argoverse2::Sha256Hasher();
  return absl::OkStatus();
}

absl::Status SubmissionSpool::Append(std::string_view chunk) {
  if (!receiving_) return absl::InvalidArgumentError("chunk: bytes before any file message");
  if (static_cast<int64_t>(chunk.size()) > expected_bytes_ - received_bytes_) {
    return absl::InvalidArgumentError(absl::StrCat("file.size_bytes: '", name_,
                                                   "' receives more than its announced ",
                                                   expected_bytes_, " bytes"));
  }
  out_.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
  if (!out_)
    return absl::InternalError(absl::StrCat("cannot write the spooled file '", name_, "'"));
  received_bytes_ += static_cast<int64_t>(chunk.size());
  hasher_.Update(chunk);
  return absl::OkStatus();
}

absl::Status SubmissionSpool::Finish() {
  if (receiving_) return EndFile();
  if (paths_.empty()) return absl::InvalidArgumentError("file: the submission has no file");
  return absl::OkStatus();
}

absl::Status SubmissionSpool::EndFile() {
  receiving_ = false;
  out_.close();
  if (!out_)
    return absl::InternalError(absl::StrCat("cannot write the spooled file '", name_, "'"));
  if (received_bytes_ != expected_bytes_) {
    return absl::InvalidArgumentError(absl::StrCat("file.size_bytes: '", name_, "' announced ",
                                                   expected_bytes_, " bytes but ", received_bytes_,
                                                   " arrived"));
  }
  const std::string actual = hasher_.FinishHex();
  if (actual != expected_sha256_) {
    return absl::InvalidArgumentError(absl::StrCat("file.sha256: '", name_, "' hashes to ", actual,
                                                   ", not the announced '", expected_sha256_, "'"));
  }
  return absl::OkStatus();
}

}  // namespace trajbench::scoring
