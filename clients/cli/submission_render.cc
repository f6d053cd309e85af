#include "clients/cli/submission_render.h"

#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "clients/cli/leaderboard_render.h"
#include "clients/cli/result_format.h"

namespace trajbench::cli {
namespace {

std::string ModelName(const v1::Submission& submission) {
  if (submission.name().empty()) return "-";
  return submission.version().empty() ? submission.name()
                                      : absl::StrCat(submission.name(), " ", submission.version());
}

// "  key         value\n" lines of the header block.
void AppendField(std::string& text, const std::string& key, const std::string& value) {
  absl::StrAppendFormat(&text, "%-12s %s\n", key, value);
}

std::string SplitText(const v1::SplitResult& split) {
  std::string text = absl::StrFormat(
      "split %s (%s): %d scenes, %d failed, predict ms p50 %.3f / p95 %.3f, %.1f s\n",
      split.split(), split.dataset(), split.scenes(), split.failed_scenes(), split.predict_ms_p50(),
      split.predict_ms_p95(), split.wall_seconds());
  TextTable table({"metric", "value", "95 % interval"});
  table.AlignRight(1);
  for (const v1::MetricValue& metric : split.metrics()) {
    table.AddRow({metric.name(), FormatValue(metric.value()), FormatInterval(metric)});
  }
  return absl::StrCat(text, table.Render());
}

std::string DeltasText(const v1::Submission& submission) {
  TextTable table({"metric", "ID", "OoD", "Delta", "Delta %"});
  for (size_t column = 1; column < 5; ++column) table.AlignRight(column);
  for (const v1::MetricDelta& delta : submission.deltas()) {
    table.AddRow({delta.name(), FormatValue(delta.id()), FormatValue(delta.ood()),
                  FormatDelta(delta.delta()), FormatPercent(delta.delta_percent())});
  }
  return absl::StrCat("deltas (OoD - ID)\n", table.Render());
}

// The per-scene table; its metric columns are the first row's metric names.
std::string ScenesText(const v1::Submission& submission) {
  std::vector<std::string> header = {"scene", "failed", "predict ms"};
  const v1::SceneResult& first = submission.scenes(0);
  for (const v1::MetricValue& metric : first.metrics()) header.push_back(metric.name());
  header.push_back("failure reason");
  TextTable table(header);
  for (size_t column = 2; column + 1 < header.size(); ++column) table.AlignRight(column);
  for (const v1::SceneResult& scene : submission.scenes()) {
    std::vector<std::string> row = {scene.scene_id(), scene.failed() ? "yes" : "no",
                                    absl::StrFormat("%.3f", scene.predict_ms())};
    for (size_t index = 0; index < static_cast<size_t>(first.metrics_size()); ++index) {
      const bool present = static_cast<int>(index) < scene.metrics_size();
      row.push_back(present ? FormatValue(scene.metrics(static_cast<int>(index)).value()) : "-");
    }
    row.push_back(scene.failure_reason());
    table.AddRow(std::move(row));
  }
  return absl::StrCat("per-scene results of the ID split\n", table.Render());
}

nlohmann::ordered_json MetricsJson(
    const google::protobuf::RepeatedPtrField<v1::MetricValue>& metrics) {
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  for (const v1::MetricValue& metric : metrics) values[metric.name()] = JsonNumber(metric.value());
  return values;
}

}  // namespace

std::string SubmissionStatusName(v1::SubmissionStatus status) {
  switch (status) {
    case v1::SUBMISSION_STATUS_QUEUED:
      return "queued";
    case v1::SUBMISSION_STATUS_RUNNING:
      return "running";
    case v1::SUBMISSION_STATUS_FINISHED:
      return "finished";
    case v1::SUBMISSION_STATUS_FAILED:
      return "failed";
    default:
      return "unspecified";
  }
}

std::string SubmissionToText(const v1::Submission& submission) {
  std::string text = absl::StrCat("submission ", submission.id(), "  ",
                                  SubmissionStatusName(submission.status()), "\n");
  AppendField(text, "suite", submission.suite());
  AppendField(text, "model",
              absl::StrCat(ModelName(submission), " (", SubmissionKindName(submission.kind()), ", ",
                           submission.parameter_count(), " parameters)"));
  AppendField(text, "user", submission.user());
  AppendField(text, "trained on", submission.trained_on());
  if (!submission.plugin_sha256().empty()) AppendField(text, "sha256", submission.plugin_sha256());
  if (!submission.config_json().empty()) AppendField(text, "config", submission.config_json());
  if (!submission.metadata_json().empty()) {
    AppendField(text, "metadata", submission.metadata_json());
  }
  AppendField(text, "created", FormatUnixMillis(submission.created_unix_ms()));
  AppendField(text, "started", FormatUnixMillis(submission.started_unix_ms()));
  AppendField(text, "finished", FormatUnixMillis(submission.finished_unix_ms()));
  if (!submission.failure_reason().empty()) {
    AppendField(text, "failure", submission.failure_reason());
  }
  for (const v1::SplitResult& split : submission.results()) {
    absl::StrAppend(&text, "\n", SplitText(split));
  }
  if (submission.deltas_size() > 0) absl::StrAppend(&text, "\n", DeltasText(submission));
  if (submission.scenes_size() > 0) absl::StrAppend(&text, "\n", ScenesText(submission));
  return text;
}

nlohmann::ordered_json SubmissionToJson(const v1::Submission& submission) {
  nlohmann::ordered_json results = nlohmann::ordered_json::object();
  for (const v1::SplitResult& split : submission.results()) {
    nlohmann::ordered_json intervals = nlohmann::ordered_json::object();
    for (const v1::MetricValue& metric : split.metrics()) {
      if (!metric.has_interval()) continue;
      intervals[metric.name()] = {JsonNumber(metric.ci_low()), JsonNumber(metric.ci_high())};
    }
    results[split.split()] = {{"dataset", split.dataset()},
                              {"scenes", split.scenes()},
                              {"failed_scenes", split.failed_scenes()},
                              {"predict_ms_p50", JsonNumber(split.predict_ms_p50())},
                              {"predict_ms_p95", JsonNumber(split.predict_ms_p95())},
                              {"wall_seconds", JsonNumber(split.wall_seconds())},
                              {"metrics", MetricsJson(split.metrics())},
                              {"ci95", std::move(intervals)}};
  }
  nlohmann::ordered_json deltas = nlohmann::ordered_json::object();
  for (const v1::MetricDelta& delta : submission.deltas()) {
    deltas[delta.name()] = {{"id", JsonNumber(delta.id())},
                            {"ood", JsonNumber(delta.ood())},
                            {"delta", JsonNumber(delta.delta())},
                            {"delta_percent", JsonNumber(delta.delta_percent())}};
  }
  nlohmann::ordered_json scenes = nlohmann::ordered_json::array();
  for (const v1::SceneResult& scene : submission.scenes()) {
    scenes.push_back({{"scene_id", scene.scene_id()},
                      {"failed", scene.failed()},
                      {"failure_reason", scene.failure_reason()},
                      {"predict_ms", JsonNumber(scene.predict_ms())},
                      {"metrics", MetricsJson(scene.metrics())}});
  }
  return {{"id", submission.id()},
          {"suite", submission.suite()},
          {"user", submission.user()},
          {"kind", SubmissionKindName(submission.kind())},
          {"status", SubmissionStatusName(submission.status())},
          {"name", submission.name()},
          {"version", submission.version()},
          {"trained_on", submission.trained_on()},
          {"parameter_count", submission.parameter_count()},
          {"plugin_sha256", submission.plugin_sha256()},
          {"config_json", submission.config_json()},
          {"metadata_json", submission.metadata_json()},
          {"failure_reason", submission.failure_reason()},
          {"created_unix_ms", submission.created_unix_ms()},
          {"started_unix_ms", submission.started_unix_ms()},
          {"finished_unix_ms", submission.finished_unix_ms()},
          {"results", std::move(results)},
          {"deltas", std::move(deltas)},
          {"scenes", std::move(scenes)}};
}

std::string SubmissionListToTable(const v1::ListSubmissionsResponse& list) {
  TextTable table({"id", "suite", "kind", "status", "model", "user", "trained on", "created",
                   "finished", "failure reason"});
  table.AlignRight(0);
  for (const v1::Submission& submission : list.submissions()) {
    table.AddRow({absl::StrCat(submission.id()), submission.suite(),
                  SubmissionKindName(submission.kind()), SubmissionStatusName(submission.status()),
                  ModelName(submission), submission.user(), submission.trained_on(),
                  FormatUnixMillis(submission.created_unix_ms()),
                  FormatUnixMillis(submission.finished_unix_ms()), submission.failure_reason()});
  }
  return absl::StrCat(list.submissions_size(), " of ", list.total(), " submissions\n",
                      table.Render());
}

nlohmann::ordered_json SubmissionListToJson(const v1::ListSubmissionsResponse& list) {
  nlohmann::ordered_json submissions = nlohmann::ordered_json::array();
  for (const v1::Submission& submission : list.submissions()) {
    submissions.push_back(SubmissionToJson(submission));
  }
  return {{"total", list.total()}, {"submissions", std::move(submissions)}};
}

}  // namespace trajbench::cli
