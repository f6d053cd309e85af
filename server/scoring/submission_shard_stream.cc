#include "server/scoring/submission_shard_stream.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "datasets/waymo/bounded_file.h"
#include "datasets/waymo/sim_agents_submission.h"
#include "datasets/waymo/submission_archive.h"

namespace trajbench::scoring {
namespace {

namespace fs = std::filesystem;

absl::Status StreamArchive(const std::string& path, const SubmissionShardVisitor& visit) {
  TRAJBENCH_ASSIGN_OR_RETURN(waymo::SubmissionArchiveReader reader,
                             waymo::SubmissionArchiveReader::Open(path));
  waymo::SubmissionArchiveEntry entry;
  bool any = false;
  while (true) {
    TRAJBENCH_ASSIGN_OR_RETURN(const bool more, reader.Next(&entry));
    if (!more) break;
    any = true;
    TRAJBENCH_RETURN_IF_ERROR(visit(entry.bytes, absl::StrCat(path, ":", entry.name)));
  }
  if (!any) {
    return absl::NotFoundError(absl::StrCat(
        path, ": the archive holds no submission shard (*.binproto or *.binproto-N-of-M)"));
  }
  return absl::OkStatus();
}

absl::Status StreamFile(const std::string& path, const SubmissionShardVisitor& visit) {
  if (waymo::IsSubmissionArchiveName(path)) return StreamArchive(path, visit);
  TRAJBENCH_ASSIGN_OR_RETURN(std::string bytes,
                             waymo::ReadBoundedFile(path, waymo::kMaxSubmissionFileBytes));
  return visit(bytes, path);
}

}  // namespace

absl::Status StreamSubmissionShards(const std::vector<std::string>& paths,
                                    const SubmissionShardVisitor& visit) {
  for (const std::string& path : paths) {
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (error || !fs::exists(status)) {
      return absl::NotFoundError(absl::StrCat(path, ": no such submission file or directory"));
    }
    if (fs::is_regular_file(status)) {
      if (!waymo::IsSubmissionShardName(path) && !waymo::IsSubmissionArchiveName(path)) {
        return absl::InvalidArgumentError(
            absl::StrCat(path,
                         ": not a submission shard (*.binproto, *.binproto-N-of-M) or an "
                         "archive (*.tar.gz, *.tgz, *.tar)"));
      }
      TRAJBENCH_RETURN_IF_ERROR(StreamFile(path, visit));
      continue;
    }
    std::vector<std::string> files;
    for (fs::recursive_directory_iterator it(path, error), end; !error && it != end;
         it.increment(error)) {
      const std::string entry = it->path().string();
      if (it->is_regular_file(error) &&
          (waymo::IsSubmissionShardName(entry) || waymo::IsSubmissionArchiveName(entry))) {
        files.push_back(entry);
      }
    }
    if (error) {
      return absl::UnavailableError(
          absl::StrCat(path, ": cannot list the directory: ", error.message()));
    }
    if (files.empty()) {
      return absl::NotFoundError(
          absl::StrCat(path, ": the directory holds no submission shard or archive"));
    }
    std::sort(files.begin(), files.end());
    for (const std::string& file : files) TRAJBENCH_RETURN_IF_ERROR(StreamFile(file, visit));
  }
  return absl::OkStatus();
}

}  // namespace trajbench::scoring
