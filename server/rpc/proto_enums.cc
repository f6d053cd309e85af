#include "server/rpc/proto_enums.h"

namespace trajbench::rpc {

trajbench::v1::SubmissionStatus ToProtoStatus(store::SubmissionStatus status) {
  switch (status) {
    case store::SubmissionStatus::kQueued:
      return trajbench::v1::SUBMISSION_STATUS_QUEUED;
    case store::SubmissionStatus::kRunning:
      return trajbench::v1::SUBMISSION_STATUS_RUNNING;
    case store::SubmissionStatus::kFinished:
      return trajbench::v1::SUBMISSION_STATUS_FINISHED;
    case store::SubmissionStatus::kFailed:
      return trajbench::v1::SUBMISSION_STATUS_FAILED;
  }
  return trajbench::v1::SUBMISSION_STATUS_UNSPECIFIED;
}

std::optional<store::SubmissionStatus> FromProtoStatus(int status) {
  switch (status) {
    case trajbench::v1::SUBMISSION_STATUS_QUEUED:
      return store::SubmissionStatus::kQueued;
    case trajbench::v1::SUBMISSION_STATUS_RUNNING:
      return store::SubmissionStatus::kRunning;
    case trajbench::v1::SUBMISSION_STATUS_FINISHED:
      return store::SubmissionStatus::kFinished;
    case trajbench::v1::SUBMISSION_STATUS_FAILED:
      return store::SubmissionStatus::kFailed;
    default:
      return std::nullopt;
  }
}

trajbench::v1::SubmissionKind ToProtoKind(store::SubmissionKind kind) {
  switch (kind) {
    case store::SubmissionKind::kPlugin:
      return trajbench::v1::SUBMISSION_KIND_PLUGIN;
    case store::SubmissionKind::kRemote:
      return trajbench::v1::SUBMISSION_KIND_REMOTE;
  }
  return trajbench::v1::SUBMISSION_KIND_UNSPECIFIED;
}

}  // namespace trajbench::rpc
