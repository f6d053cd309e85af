#include "server/rpc/score_submission.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_replace.h"
#include "server/metrics/realism/realism_config.h"
#include "server/rpc/auth.h"
#include "server/rpc/grpc_status.h"
#include "server/scoring/score_pipeline.h"
#include "server/scoring/submission_spool.h"

namespace trajbench::rpc {
namespace {

using trajbench::v1::ScoreSubmissionHeader;
using trajbench::v1::ScoreSubmissionRequest;

grpc::Status InvalidArgument(const std::string& message) {
  return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, message);
}

// The truth set's dataset that a format is scored against.
std::string DatasetOfFormat(scoring::ScoreFormat format) {
  return format == scoring::ScoreFormat::kArgoverse2 ? "a2" : "wo";
}

// The pipeline's options from a header: every field checked against what the server knows.
grpc::Status OptionsFromHeader(const ServerState& state, const ScoreSubmissionHeader& header,
                               scoring::ScoreOptions& options) {
  absl::StatusOr<scoring::ScoreFormat> format = scoring::ParseScoreFormat(header.format());
  if (!format.ok()) {
    return InvalidArgument(absl::StrCat("header.format: ", std::string(format.status().message())));
  }
  options.format = *format;
  const suites::TruthSet* truth = state.config->FindTruth(header.truth());
  if (truth == nullptr) {
    std::vector<std::string> known;
    for (const suites::TruthSet& set : state.config->truth_sets) known.push_back(set.name);
    return InvalidArgument(absl::StrCat("header.truth: unknown truth set '", header.truth(),
                                        "' (known: ", absl::StrJoin(known, ", "), ")"));
  }
  if (truth->dataset != DatasetOfFormat(options.format)) {
    return InvalidArgument(absl::StrCat(
        "header.truth: truth set '", truth->name, "' holds ", truth->dataset, " data, not ",
        DatasetOfFormat(options.format), " data for format ", header.format()));
  }
  options.truth_paths = truth->paths;
  const std::string subset_name = header.subset().empty() ? "all" : header.subset();
  absl::StatusOr<scoring::ScoreSubset> subset = scoring::ParseScoreSubset(subset_name);
  if (!subset.ok()) {
    return InvalidArgument(absl::StrCat("header.subset: ", std::string(subset.status().message())));
  }
  options.subset = *subset;
  if (!header.config().empty()) options.config = header.config();
  if (absl::StatusOr<metrics::RealismConfig> config = metrics::RealismConfigByName(options.config);
      !config.ok()) {
    return InvalidArgument(absl::StrCat("header.config: ", std::string(config.status().message())));
  }
  options.subset_seed = header.subset_seed();
  options.allow_missing = header.allow_missing();
  options.threads = state.options->score_threads;
  return grpc::Status::OK;
}

grpc::Status Cancelled(const std::string& when) {
  return grpc::Status(grpc::StatusCode::CANCELLED,
                      absl::StrCat("the client cancelled the call ", when));
}

// Receives the files that follow the header into `spool`, stopping at the first bad message or
// when the client cancels.
grpc::Status ReceiveFiles(grpc::ServerContext& context,
                          grpc::ServerReader<ScoreSubmissionRequest>& reader,
                          scoring::SubmissionSpool& spool) {
  ScoreSubmissionRequest request;
  while (reader.Read(&request)) {
    if (context.IsCancelled()) return Cancelled("during the upload");
    absl::Status status;
    switch (request.part_case()) {
      case ScoreSubmissionRequest::kFile:
        status = spool.BeginFile(request.file().name(), request.file().size_bytes(),
                                 request.file().sha256());
        break;
      case ScoreSubmissionRequest::kChunk:
        status = spool.Append(request.chunk());
        break;
      case ScoreSubmissionRequest::kHeader:
        return InvalidArgument("header: sent twice (only the first message is a header)");
      case ScoreSubmissionRequest::PART_NOT_SET:
        return InvalidArgument("part: a message with neither header, file nor chunk");
    }
    if (!status.ok()) return ToGrpcStatus(status);
  }
  if (context.IsCancelled()) return Cancelled("during the upload");
  return ToGrpcStatus(spool.Finish());
}

// A pipeline error with the spool directory taken out of the file names it mentions, so that
// the caller reads its own file names.
absl::Status WithoutSpoolDirectory(const absl::Status& status, const std::string& directory) {
  return absl::Status(status.code(),
                      absl::StrReplaceAll(std::string(status.message()), {{directory + "/", ""}}));
}

void FillResponse(const scoring::ScoreResult& result, const std::string& truth,
                  trajbench::v1::ScoreSubmissionResponse& response) {
  response.set_format(scoring::ScoreFormatName(result.format));
  response.set_truth(truth);
  response.set_config(result.config);
  response.set_subset(scoring::ScoreSubsetName(result.subset));
  response.set_truth_scenarios(result.truth_scenarios);
  response.set_subset_scenarios(result.subset_scenarios);
  response.set_scenarios(result.scenarios);
  response.set_missing_scenarios(result.missing_scenarios);
  response.set_skipped_scenarios(result.skipped_scenarios);
  response.set_dropped_scenarios(result.dropped_scenarios);
  for (const auto& [name, value] : result.metrics) {
    trajbench::v1::MetricValue& metric = *response.add_metrics();
    metric.set_name(name);
    metric.set_value(value);
    if (auto it = result.intervals.find(name); it != result.intervals.end()) {
      metric.set_has_interval(true);
      metric.set_ci_low(it->second.first);
      metric.set_ci_high(it->second.second);
    }
  }
}

}  // namespace

grpc::Status HandleScoreSubmission(const ServerState& state, ConcurrencyLimit& limit,
                                   grpc::ServerContext& context,
                                   grpc::ServerReader<ScoreSubmissionRequest>& reader,
                                   trajbench::v1::ScoreSubmissionResponse& response) {
  if (state.stopping != nullptr && state.stopping->load()) {
    return grpc::Status(grpc::StatusCode::UNAVAILABLE, "the server is shutting down");
  }
  store::TokenInfo token;
  if (grpc::Status auth = AuthenticateCall(context, *state.store, token); !auth.ok()) return auth;
  std::optional<ConcurrencyLimit::Slot> slot = limit.TryAcquire();
  if (!slot.has_value()) {
    return grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED,
                        absl::StrCat("ScoreSubmission: ", limit.capacity(),
                                     " scores are already running on this server (the limit); "
                                     "retry later"));
  }
  ScoreSubmissionRequest first;
  if (!reader.Read(&first) || first.part_case() != ScoreSubmissionRequest::kHeader) {
    return InvalidArgument("header: the first message must be the header");
  }
  scoring::ScoreOptions options;
  if (grpc::Status valid = OptionsFromHeader(state, first.header(), options); !valid.ok()) {
    return valid;
  }
  absl::StatusOr<std::unique_ptr<scoring::SubmissionSpool>> spool =
      scoring::SubmissionSpool::Create(state.options->max_score_upload_bytes);
  if (!spool.ok()) return ToGrpcStatus(spool.status());
  if (grpc::Status received = ReceiveFiles(context, reader, **spool); !received.ok()) {
    return received;
  }
  options.submission_paths = (*spool)->paths();
  absl::StatusOr<scoring::ScoreResult> result = scoring::RunScore(options);
  if (context.IsCancelled()) return Cancelled("while its submission was scored");
  if (!result.ok()) {
    return ToGrpcStatus(WithoutSpoolDirectory(result.status(), (*spool)->directory()));
  }
  FillResponse(*result, first.header().truth(), response);
  return grpc::Status::OK;
}

}  // namespace trajbench::rpc
