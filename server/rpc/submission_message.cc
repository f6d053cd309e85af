#include "server/rpc/submission_message.h"

#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/rpc/proto_enums.h"

namespace trajbench::rpc {
namespace {

void FillMetricValue(const store::MetricRow& row, const std::string& name,
                     trajbench::v1::MetricValue& out) {
  out.set_name(name);
  out.set_value(row.value);
  if (row.ci_low.has_value() && row.ci_high.has_value()) {
    out.set_has_interval(true);
    out.set_ci_low(*row.ci_low);
    out.set_ci_high(*row.ci_high);
  }
}

// "r20p.minADE6" -> ("r20p", "minADE6"); "minADE6" -> ("all", "minADE6"). Only the known subset
// names count as a prefix, so metric names holding a '.' stay whole.
std::pair<std::string, std::string> SplitSubsetPrefix(const std::string& metric) {
  for (const char* subset : {"r20p", "c500"}) {
    const std::string prefix = absl::StrCat(subset, ".");
    if (metric.rfind(prefix, 0) == 0) return {subset, metric.substr(prefix.size())};
  }
  return {"all", metric};
}

std::string SplitName(const std::string& scope, const std::string& subset) {
  return subset == "all" ? scope : absl::StrCat(scope, ".", subset);
}

void FillHeader(const store::Submission& submission, trajbench::v1::Submission& out) {
  out.set_id(submission.id);
  out.set_suite(submission.suite);
  out.set_user(submission.user);
  out.set_kind(ToProtoKind(submission.kind));
  out.set_status(ToProtoStatus(submission.status));
  out.set_name(submission.name);
  out.set_version(submission.version);
  out.set_trained_on(submission.trained_on);
  out.set_parameter_count(submission.parameter_count);
  out.set_plugin_sha256(submission.plugin_sha256);
  out.set_config_json(submission.config_json);
  out.set_metadata_json(submission.metadata_json);
  out.set_failure_reason(submission.failure_reason);
  out.set_created_unix_ms(submission.created_unix_ms);
  out.set_started_unix_ms(submission.started_unix_ms);
  out.set_finished_unix_ms(submission.finished_unix_ms);
}

void FillSplits(const std::vector<store::SplitSummary>& splits,
                const std::vector<store::MetricRow>& metrics, trajbench::v1::Submission& out) {
  std::map<std::string, trajbench::v1::SplitResult*> by_split;
  for (const store::SplitSummary& split : splits) {
    trajbench::v1::SplitResult* result = out.add_results();
    result->set_split(SplitName(split.scope, split.subset));
    result->set_dataset(split.dataset);
    result->set_scenes(split.scenes);
    result->set_failed_scenes(split.failed_scenes);
    result->set_predict_ms_p50(split.predict_ms_p50);
    result->set_predict_ms_p95(split.predict_ms_p95);
    result->set_wall_seconds(split.wall_seconds);
    by_split[result->split()] = result;
  }
  for (const store::MetricRow& row : metrics) {
    if (row.scope != "id" && row.scope != "ood") continue;
    const auto [subset, name] = SplitSubsetPrefix(row.metric);
    const auto it = by_split.find(SplitName(row.scope, subset));
    if (it == by_split.end()) continue;
    FillMetricValue(row, name, *it->second->add_metrics());
  }
}

void FillDeltas(const std::vector<store::MetricRow>& metrics, trajbench::v1::Submission& out) {
  std::map<std::string, const store::MetricRow*> id;
  std::map<std::string, const store::MetricRow*> ood;
  std::map<std::string, const store::MetricRow*> percent;
  for (const store::MetricRow& row : metrics) {
    if (row.scope == "id") id[row.metric] = &row;
    if (row.scope == "ood") ood[row.metric] = &row;
    if (row.scope == "delta_percent") percent[row.metric] = &row;
  }
  for (const store::MetricRow& row : metrics) {
    if (row.scope != "delta") continue;
    trajbench::v1::MetricDelta* delta = out.add_deltas();
    delta->set_name(row.metric);
    delta->set_delta(row.value);
    if (const auto it = id.find(row.metric); it != id.end()) delta->set_id(it->second->value);
    if (const auto it = ood.find(row.metric); it != ood.end()) delta->set_ood(it->second->value);
    const auto it = percent.find(row.metric);
    delta->set_delta_percent(it != percent.end() ? it->second->value
                                                 : std::numeric_limits<double>::quiet_NaN());
  }
}

absl::Status FillScenes(const std::vector<store::SceneRow>& rows, trajbench::v1::Submission& out) {
  for (const store::SceneRow& row : rows) {
    trajbench::v1::SceneResult* scene = out.add_scenes();
    scene->set_scene_id(row.scene_id);
    scene->set_failed(row.failed);
    scene->set_failure_reason(row.failure_reason);
    scene->set_predict_ms(row.predict_ms);
    if (row.metrics_json.empty()) continue;
    const nlohmann::json values = nlohmann::json::parse(row.metrics_json, nullptr, false);
    if (!values.is_object()) {
      return absl::InternalError(absl::StrCat("submission ", out.id(), " scene ", row.scene_id,
                                              ": stored metrics are not a JSON object"));
    }
    for (const auto& [name, value] : values.items()) {
      if (!value.is_number()) continue;
      trajbench::v1::MetricValue* metric = scene->add_metrics();
      metric->set_name(name);
      metric->set_value(value.get<double>());
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status FillSubmission(store::Store& store, int64_t id, const SceneRowsWindow& scenes,
                            trajbench::v1::Submission& out) {
  out.Clear();
  TRAJBENCH_ASSIGN_OR_RETURN(const store::Submission submission, store.GetSubmission(id));
  FillHeader(submission, out);
  if (submission.status != store::SubmissionStatus::kFinished) return absl::OkStatus();
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<store::SplitSummary> splits, store.GetSplits(id));
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<store::MetricRow> metrics, store.GetMetrics(id));
  FillSplits(splits, metrics, out);
  FillDeltas(metrics, out);
  if (!scenes.per_scene) return absl::OkStatus();
  TRAJBENCH_ASSIGN_OR_RETURN(
      const std::vector<store::SceneRow> rows,
      store.GetScenes(id, scenes.limit == 0 ? std::numeric_limits<int>::max() : scenes.limit,
                      scenes.offset));
  return FillScenes(rows, out);
}

}  // namespace trajbench::rpc
