// The `status` and `submit` commands' renderings of submissions.
//
// SubmissionToText: a header block (status, suite, model, user, trained on, sha256, times, the
// failure reason of a failed one), per split its counts, timing and metrics with 95 % intervals,
// the ID / OoD deltas, and the ID split's per-scene rows when the reply has them.
// SubmissionToJson:
//   {"id", "suite", "user", "kind", "status" ("queued" | "running" | "finished" | "failed"),
//    "name", "version", "trained_on", "parameter_count", "plugin_sha256", "config_json",
//    "metadata_json", "failure_reason", "created_unix_ms", "started_unix_ms",
//    "finished_unix_ms",
//    "results": {"<split>": {"dataset", "scenes", "failed_scenes", "predict_ms_p50",
//                            "predict_ms_p95", "wall_seconds", "metrics": {"<name>": value},
//                            "ci95": {"<name>": [lo, hi]}}},
//    "deltas": {"<name>": {"id", "ood", "delta", "delta_percent"}},
//    "scenes": [{"scene_id", "failed", "failure_reason", "predict_ms", "metrics": {...}}]}
// Values that are not finite are null. The list renderings show one submission a line.
#ifndef TRAJBENCH_CLIENTS_CLI_SUBMISSION_RENDER_H_
#define TRAJBENCH_CLIENTS_CLI_SUBMISSION_RENDER_H_

#include <nlohmann/json.hpp>
#include <string>

#include "trajbench/v1/results.pb.h"
#include "trajbench/v1/service.pb.h"

namespace trajbench::cli {

// "queued", "running", "finished", "failed" or "unspecified".
std::string SubmissionStatusName(v1::SubmissionStatus status);

std::string SubmissionToText(const v1::Submission& submission);
nlohmann::ordered_json SubmissionToJson(const v1::Submission& submission);

// Columns id, suite, kind, status, model, user, trained on, created, finished, failure reason.
std::string SubmissionListToTable(const v1::ListSubmissionsResponse& list);
// {"total", "submissions": [SubmissionToJson(...), ...]}
nlohmann::ordered_json SubmissionListToJson(const v1::ListSubmissionsResponse& list);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_SUBMISSION_RENDER_H_
