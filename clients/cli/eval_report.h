// The reports of `trajbench eval` (eval_command.h): JSON, markdown and JUnit renderings of an
// EvalResult (one cache) or an EvalComparison (ID and OoD caches), the per-scene JSON lines, the
// --fail-if thresholds, and writing a report atomically.
//
// JSON, one cache: {"plugin": {...}, "data": {...}, "task", "horizon_steps", "subset", "seed",
// "failure_policy", "max_failures" (null: unlimited), "sandbox": {"isolation", "deadline_ms",
// "memory_limit_mb", "max_restarts"} (null when the plugin host is not known), "postprocess",
// "realism_config", "scenes", "failed_scenes", "failures": [{"scene_id", "code" (the status code
// name, e.g. "ABORTED"), "reason"}], "metrics": {name: value}, "ci95": {name: [lo, hi]},
// "timing": {"predict_ms_p50", "predict_ms_p95", "wall_seconds"}}. Two caches: {"plugin", "task",
// "horizon_steps", "id": <the one-cache document without "plugin">, "ood": <same>,
// "delta": {name: {"id", "ood", "absolute", "relative_percent" (null when id == 0)}}}.
// "plugin" = {"name", "version", "parameter_count", "tasks": [...], "num_modes", "thread_safe",
// "isolation", "library", "config"} ("config" is the plugin config as JSON, or the string as given
// when it is not JSON). Keys keep the order above; non-finite numbers are written as null. Text
// is the plugin's own and may not be UTF-8: DumpJson replaces invalid sequences with U+FFFD.
//
// --fail-if EXPR: `[id.|ood.|delta.]METRIC(>|>=|<|<=)NUMBER`, e.g. "minFDE6>1.2" or
// "delta.minADE6>=0.5". The check fails (is "crossed") when the value compares true against the
// number. Unprefixed: checked on every result (the one result, or the ID and the OoD results);
// "id." the ID result (the one result with one cache); "ood." the OoD result; "delta." the
// absolute delta ood - id. A metric that is absent fails the check with "metric X not computed";
// an "ood." or "delta." check with one cache fails with "needs an OoD cache".
#ifndef TRAJBENCH_CLIENTS_CLI_EVAL_REPORT_H_
#define TRAJBENCH_CLIENTS_CLI_EVAL_REPORT_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "server/eval/eval_result.h"

namespace trajbench::cli {

// The limits the plugin host ran the plugin under.
struct SandboxLimits {
  std::string isolation;  // "process" | "inprocess"
  int64_t deadline_ms = 0;
  int64_t memory_limit_mb = 0;
  int64_t max_restarts = 0;
};

// How the plugin was opened (what PredictorInfo does not say).
struct PluginSource {
  std::string library;
  std::string config_json = "{}";
  std::optional<SandboxLimits> sandbox = std::nullopt;  // none: not known (JSON null)
};

// `json` serialised (indent < 0: one line) with invalid UTF-8 replaced by U+FFFD, never throwing.
std::string DumpJson(const nlohmann::ordered_json& json, int indent = -1);

nlohmann::ordered_json PluginToJson(const predictor::PredictorInfo& info,
                                    const PluginSource& source);
// The one-cache document without "plugin".
nlohmann::ordered_json EvalResultToJson(const eval::EvalResult& result,
                                        const std::optional<SandboxLimits>& sandbox);
nlohmann::ordered_json EvalReportToJson(const eval::EvalResult& result, const PluginSource& source);
nlohmann::ordered_json EvalComparisonToJson(const eval::EvalComparison& comparison,
                                            const PluginSource& source);

// A heading and a table `| metric | value | 95 % CI |` per result; with two caches also the table
// `| metric | ID | OoD | Δ | Δ% |` of the deltas.
std::string EvalReportToMarkdown(const eval::EvalResult& result);
std::string EvalComparisonToMarkdown(const eval::EvalComparison& comparison);

enum class FailIfScope { kEvery, kId, kOod, kDelta };
enum class FailIfOperator { kGreater, kGreaterOrEqual, kLess, kLessOrEqual };

struct FailIf {
  std::string expression;  // as given
  FailIfScope scope = FailIfScope::kEvery;
  std::string metric;
  FailIfOperator op = FailIfOperator::kGreater;
  double threshold = 0.0;
};

// InvalidArgument naming the expression when it does not have the form above (no operator, empty
// metric, a number that is not a finite double).
absl::StatusOr<FailIf> ParseFailIf(std::string_view expression);

struct FailIfOutcome {
  std::string name;  // the checked target and expression, e.g. "ood: minFDE6>1.2"
  bool crossed = false;
  std::string message;  // why it failed, or the value when it passed
};

std::vector<FailIfOutcome> CheckFailIf(const std::vector<FailIf>& checks,
                                       const eval::EvalResult& result);
std::vector<FailIfOutcome> CheckFailIf(const std::vector<FailIf>& checks,
                                       const eval::EvalComparison& comparison);

// A JUnit document: testsuite "trajbench eval" with one testcase per outcome (a <failure> when
// crossed), one per failed scene of each labelled result (a <failure> with the reason), or one
// passing "failed scenes" testcase per result without any. Text is XML-escaped: the five special
// characters as entities, control characters XML 1.0 cannot hold dropped, invalid UTF-8 replaced
// by U+FFFD.
struct LabelledResult {
  std::string label;  // "" (one cache), "id", "ood"
  const eval::EvalResult* result;
};
std::string RenderJunit(const std::vector<FailIfOutcome>& outcomes,
                        const std::vector<LabelledResult>& results);

// The JUnit document of a run that stopped with `message`: one testcase "evaluation" with an
// <error> carrying the message (escaped as above).
std::string RenderJunitError(const std::string& message);

// One JSON object per line for every predicted scene, in scene-id order: {"scene_id", ["data":
// label when not empty], "metrics": {name: {"value", "sum", "weight"}} (sum and weight let pooled
// rates be re-aggregated), "predict_ms" (null when Predict was not called), "failed", "code" and
// "reason" (null unless failed)}.
std::string PerSceneJsonLines(const std::vector<LabelledResult>& results);

// Writes `contents` to `path` + ".tmp" and renames it to `path`; the error names the file.
absl::Status WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_EVAL_REPORT_H_
