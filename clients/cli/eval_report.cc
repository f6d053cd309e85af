#include "clients/cli/eval_report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "datasets/homogenize/task.h"

namespace trajbench::cli {
namespace {

// A number, or null when it is not finite (JSON has no NaN / inf).
nlohmann::ordered_json Number(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

// `text` without leading and trailing spaces and tabs.
std::string Trim(std::string_view text) {
  const size_t begin = text.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return "";
  const size_t end = text.find_last_not_of(" \t");
  return std::string(text.substr(begin, end - begin + 1));
}

std::string Format(double value) { return absl::StrFormat("%.6g", value); }

std::string ScopeName(FailIfScope scope) {
  switch (scope) {
    case FailIfScope::kEvery:
      return "";
    case FailIfScope::kId:
      return "id";
    case FailIfScope::kOod:
      return "ood";
    case FailIfScope::kDelta:
      return "delta";
  }
  return "";
}

bool Compare(double value, FailIfOperator op, double threshold) {
  switch (op) {
    case FailIfOperator::kGreater:
      return value > threshold;
    case FailIfOperator::kGreaterOrEqual:
      return value >= threshold;
    case FailIfOperator::kLess:
      return value < threshold;
    case FailIfOperator::kLessOrEqual:
      return value <= threshold;
  }
  return false;
}

// The outcome of `check` on the value of its metric in `values` under the target name `target`.
FailIfOutcome CheckValue(const FailIf& check, const std::string& target,
                         const std::map<std::string, double>& values) {
  FailIfOutcome outcome;
  outcome.name = target.empty() ? check.expression : absl::StrCat(target, ": ", check.expression);
  const auto it = values.find(check.metric);
  if (it == values.end()) {
    outcome.crossed = true;
    outcome.message = absl::StrCat("metric ", check.metric, " not computed");
    return outcome;
  }
  outcome.crossed = Compare(it->second, check.op, check.threshold);
  outcome.message = absl::StrCat(check.metric, " = ", Format(it->second),
                                 outcome.crossed ? " crosses the threshold" : "");
  return outcome;
}

// The length of the well-formed UTF-8 sequence at the start of `text`, 0 when it is not one
// (a stray continuation byte, a truncated, overlong or surrogate sequence, or beyond U+10FFFF).
size_t Utf8SequenceLength(std::string_view text) {
  const auto byte = [&](size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(0);
  if (lead < 0x80) return 1;
  size_t length = 0;
  unsigned char low = 0x80;  // bounds of the second byte
  unsigned char high = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // overlong
    if (lead == 0xED) high = 0x9F;  // surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;   // overlong
    if (lead == 0xF4) high = 0x8F;  // beyond U+10FFFF
  } else {
    return 0;
  }
  if (text.size() < length || byte(1) < low || byte(1) > high) return 0;
  for (size_t i = 2; i < length; ++i) {
    if (byte(i) < 0x80 || byte(i) > 0xBF) return 0;
  }
  return length;
}

// `text` for an XML 1.0 attribute or element: the five special characters as entities, control
// characters other than tab, newline and carriage return dropped (XML cannot hold them), U+FFFE /
// U+FFFF dropped, and every byte that does not start a well-formed UTF-8 sequence replaced by
// U+FFFD.
std::string XmlEscape(std::string_view text) {
  std::string escaped;
  for (size_t at = 0; at < text.size();) {
    const size_t length = Utf8SequenceLength(text.substr(at));
    if (length == 0) {
      escaped += "\xEF\xBF\xBD";
      ++at;
      continue;
    }
    const std::string_view sequence = text.substr(at, length);
    at += length;
    if (sequence == "\xEF\xBF\xBE" || sequence == "\xEF\xBF\xBF") continue;
    const char c = sequence[0];
    switch (c) {
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '&':
        escaped += "&amp;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&apos;";
        break;
      default:
        if (length == 1 && static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' &&
            c != '\r') {
          break;
        }
        escaped += sequence;
    }
  }
  return escaped;
}

std::string MarkdownTable(const eval::EvalResult& result) {
  std::string table = "| metric | value | 95 % CI |\n|---|---|---|\n";
  for (const auto& [key, value] : result.metrics) {
    std::string interval;
    if (const auto it = result.ci95.find(key); it != result.ci95.end()) {
      interval = absl::StrCat("[", Format(it->second.first), ", ", Format(it->second.second), "]");
    }
    absl::StrAppend(&table, "| ", key, " | ", Format(value), " | ", interval, " |\n");
  }
  return table;
}

std::string MarkdownSection(const std::string& title, const eval::EvalResult& result) {
  return absl::StrCat(
      "## ", title, "\n\n", result.data_path, ": ", homogenize::TaskName(result.task), ", ",
      result.horizon_steps, " steps, subset ", eval::SubsetKindName(result.subset), ", ",
      result.scenes, " scenes, ", result.failed_scenes, " failed\n\n", MarkdownTable(result), "\n");
}

nlohmann::ordered_json FailureToJson(const eval::SceneFailure& failure) {
  return {{"scene_id", failure.scene_id},
          {"code", absl::StatusCodeToString(failure.code)},
          {"reason", failure.reason}};
}

nlohmann::ordered_json SandboxToJson(const std::optional<SandboxLimits>& sandbox) {
  if (!sandbox) return nullptr;
  return {{"isolation", sandbox->isolation},
          {"deadline_ms", sandbox->deadline_ms},
          {"memory_limit_mb", sandbox->memory_limit_mb},
          {"max_restarts", sandbox->max_restarts}};
}

}  // namespace

std::string DumpJson(const nlohmann::ordered_json& json, int indent) {
  return json.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

nlohmann::ordered_json PluginToJson(const predictor::PredictorInfo& info,
                                    const PluginSource& source) {
  nlohmann::ordered_json tasks = nlohmann::ordered_json::array();
  for (const homogenize::Task task :
       {homogenize::Task::kMarginal, homogenize::Task::kJoint, homogenize::Task::kSimAgents}) {
    if (info.Supports(task)) tasks.push_back(homogenize::TaskName(task));
  }
  nlohmann::ordered_json config = nlohmann::ordered_json::parse(source.config_json, nullptr, false);
  if (config.is_discarded()) config = source.config_json;
  return nlohmann::ordered_json{{"name", info.name},
                                {"version", info.version},
                                {"parameter_count", info.parameter_count},
                                {"tasks", tasks},
                                {"num_modes", info.num_modes},
                                {"thread_safe", info.thread_safe},
                                {"isolation", info.isolation},
                                {"library", source.library},
                                {"config", config}};
}

nlohmann::ordered_json EvalResultToJson(const eval::EvalResult& result,
                                        const std::optional<SandboxLimits>& sandbox) {
  nlohmann::ordered_json dropped = nlohmann::ordered_json::object();
  for (const auto& [reason, count] : result.data.dropped) dropped[reason] = count;
  nlohmann::ordered_json failures = nlohmann::ordered_json::array();
  for (const eval::SceneFailure& failure : result.failures) {
    failures.push_back(FailureToJson(failure));
  }
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (const auto& [key, value] : result.metrics) metrics[key] = Number(value);
  nlohmann::ordered_json ci95 = nlohmann::ordered_json::object();
  for (const auto& [key, interval] : result.ci95) {
    ci95[key] = {Number(interval.first), Number(interval.second)};
  }
  return nlohmann::ordered_json{
      {"data",
       {{"path", result.data_path},
        {"protocol", result.data.protocol},
        {"task", result.data.task},
        {"source", std::string(scene::DatasetIdName(result.data.source))},
        {"split", result.data.split},
        {"num_history_steps", result.data.num_history_steps},
        {"horizon_steps", result.data.horizon_steps},
        {"num_scenes", result.data.num_scenes},
        {"dropped", dropped}}},
      {"task", homogenize::TaskName(result.task)},
      {"horizon_steps", result.horizon_steps},
      {"subset", eval::SubsetKindName(result.subset)},
      {"seed", result.seed},
      {"failure_policy", eval::FailurePolicyName(result.policy)},
      {"max_failures", result.max_failures ? nlohmann::ordered_json(*result.max_failures)
                                           : nlohmann::ordered_json(nullptr)},
      {"sandbox", SandboxToJson(sandbox)},
      {"postprocess", result.stationary_postprocess},
      {"realism_config", result.realism_config},
      {"scenes", result.scenes},
      {"failed_scenes", result.failed_scenes},
      {"failures", failures},
      {"metrics", metrics},
      {"ci95", ci95},
      {"timing",
       {{"predict_ms_p50", Number(result.predict_ms_p50)},
        {"predict_ms_p95", Number(result.predict_ms_p95)},
        {"wall_seconds", Number(result.wall_seconds)}}},
  };
}

nlohmann::ordered_json EvalReportToJson(const eval::EvalResult& result,
                                        const PluginSource& source) {
  nlohmann::ordered_json report = {{"plugin", PluginToJson(result.predictor, source)}};
  report.update(EvalResultToJson(result, source.sandbox));
  return report;
}

nlohmann::ordered_json EvalComparisonToJson(const eval::EvalComparison& comparison,
                                            const PluginSource& source) {
  nlohmann::ordered_json delta = nlohmann::ordered_json::object();
  for (const auto& [key, change] : comparison.delta) {
    delta[key] = {{"id", Number(change.id_value)},
                  {"ood", Number(change.ood_value)},
                  {"absolute", Number(change.absolute)},
                  {"relative_percent", change.relative_percent ? Number(*change.relative_percent)
                                                               : nlohmann::ordered_json(nullptr)}};
  }
  return nlohmann::ordered_json{{"plugin", PluginToJson(comparison.id.predictor, source)},
                                {"task", homogenize::TaskName(comparison.id.task)},
                                {"horizon_steps", comparison.id.horizon_steps},
                                {"id", EvalResultToJson(comparison.id, source.sandbox)},
                                {"ood", EvalResultToJson(comparison.ood, source.sandbox)},
                                {"delta", delta}};
}

std::string EvalReportToMarkdown(const eval::EvalResult& result) {
  return absl::StrCat("# trajbench eval: ", result.predictor.name, " ", result.predictor.version,
                      "\n\n", MarkdownSection("Result", result));
}

std::string EvalComparisonToMarkdown(const eval::EvalComparison& comparison) {
  std::string text = absl::StrCat(
      "# trajbench eval: ", comparison.id.predictor.name, " ", comparison.id.predictor.version,
      "\n\n", MarkdownSection("ID", comparison.id), MarkdownSection("OoD", comparison.ood),
      "## ID -> OoD\n\n| metric | ID | OoD | Δ | Δ% |\n|---|---|---|---|---|\n");
  for (const auto& [key, change] : comparison.delta) {
    absl::StrAppend(&text, "| ", key, " | ", Format(change.id_value), " | ",
                    Format(change.ood_value), " | ", Format(change.absolute), " | ",
                    change.relative_percent ? Format(*change.relative_percent) : std::string(),
                    " |\n");
  }
  return text;
}

absl::StatusOr<FailIf> ParseFailIf(std::string_view expression) {
  FailIf check;
  check.expression = Trim(expression);
  const auto invalid = [&](const std::string& why) {
    return absl::InvalidArgumentError(
        absl::StrCat("--fail-if '", std::string(expression), "': ", why,
                     " (expected [id.|ood.|delta.]METRIC(>|>=|<|<=)NUMBER)"));
  };
  const std::string& text = check.expression;
  const size_t at = text.find_first_of("<>");
  if (at == std::string::npos) return invalid("no comparison operator");
  const bool or_equal = at + 1 < text.size() && text[at + 1] == '=';
  check.op = text[at] == '>'
                 ? (or_equal ? FailIfOperator::kGreaterOrEqual : FailIfOperator::kGreater)
                 : (or_equal ? FailIfOperator::kLessOrEqual : FailIfOperator::kLess);
  std::string metric = Trim(text.substr(0, at));
  const std::string number = Trim(text.substr(at + (or_equal ? 2 : 1)));
  for (const auto& [prefix, scope] : {std::pair<std::string, FailIfScope>{"id.", FailIfScope::kId},
                                      {"ood.", FailIfScope::kOod},
                                      {"delta.", FailIfScope::kDelta}}) {
    if (metric.rfind(prefix, 0) == 0) {
      check.scope = scope;
      metric = metric.substr(prefix.size());
      break;
    }
  }
  if (metric.empty()) return invalid("no metric name");
  if (metric.find_first_of("<>= \t") != std::string::npos) return invalid("malformed metric name");
  check.metric = metric;
  if (!absl::SimpleAtod(number, &check.threshold) || !std::isfinite(check.threshold)) {
    return invalid(absl::StrCat("'", number, "' is not a finite number"));
  }
  return check;
}

std::vector<FailIfOutcome> CheckFailIf(const std::vector<FailIf>& checks,
                                       const eval::EvalResult& result) {
  std::vector<FailIfOutcome> outcomes;
  for (const FailIf& check : checks) {
    if (check.scope == FailIfScope::kOod || check.scope == FailIfScope::kDelta) {
      outcomes.push_back(
          FailIfOutcome{check.expression, true,
                        absl::StrCat(ScopeName(check.scope), " thresholds need an OoD cache")});
      continue;
    }
    outcomes.push_back(CheckValue(check, "", result.metrics));
  }
  return outcomes;
}

std::vector<FailIfOutcome> CheckFailIf(const std::vector<FailIf>& checks,
                                       const eval::EvalComparison& comparison) {
  std::map<std::string, double> delta;
  for (const auto& [key, change] : comparison.delta) delta[key] = change.absolute;
  std::vector<FailIfOutcome> outcomes;
  for (const FailIf& check : checks) {
    switch (check.scope) {
      case FailIfScope::kEvery:
        outcomes.push_back(CheckValue(check, "id", comparison.id.metrics));
        outcomes.push_back(CheckValue(check, "ood", comparison.ood.metrics));
        break;
      case FailIfScope::kId:
        outcomes.push_back(CheckValue(check, "id", comparison.id.metrics));
        break;
      case FailIfScope::kOod:
        outcomes.push_back(CheckValue(check, "ood", comparison.ood.metrics));
        break;
      case FailIfScope::kDelta:
        outcomes.push_back(CheckValue(check, "delta", delta));
        break;
    }
  }
  return outcomes;
}

std::string RenderJunit(const std::vector<FailIfOutcome>& outcomes,
                        const std::vector<LabelledResult>& results) {
  std::string cases;
  int tests = 0;
  int failures = 0;
  const auto add_case = [&](const std::string& classname, const std::string& name,
                            const std::optional<std::string>& failure) {
    ++tests;
    absl::StrAppend(&cases, "  <testcase classname=\"", XmlEscape(classname), "\" name=\"",
                    XmlEscape(name), "\"");
    if (failure) {
      ++failures;
      absl::StrAppend(&cases, ">\n    <failure message=\"", XmlEscape(*failure), "\">",
                      XmlEscape(*failure), "</failure>\n  </testcase>\n");
    } else {
      absl::StrAppend(&cases, "/>\n");
    }
  };
  for (const FailIfOutcome& outcome : outcomes) {
    add_case("trajbench eval.thresholds", outcome.name,
             outcome.crossed ? std::optional<std::string>(outcome.message) : std::nullopt);
  }
  for (const LabelledResult& labelled : results) {
    const std::string classname = labelled.label.empty()
                                      ? "trajbench eval.scenes"
                                      : absl::StrCat("trajbench eval.scenes.", labelled.label);
    if (labelled.result->failures.empty()) add_case(classname, "failed scenes", std::nullopt);
    for (const eval::SceneFailure& failure : labelled.result->failures) {
      add_case(classname, failure.scene_id, failure.reason);
    }
  }
  return absl::StrCat(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n<testsuite name=\"trajbench "
      "eval\" tests=\"",
      tests, "\" failures=\"", failures, "\" errors=\"0\">\n", cases,
      "</testsuite>\n</testsuites>\n");
}

std::string RenderJunitError(const std::string& message) {
  const std::string escaped = XmlEscape(message);
  return absl::StrCat(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n<testsuite name=\"trajbench "
      "eval\" tests=\"1\" failures=\"0\" errors=\"1\">\n  <testcase classname=\"trajbench "
      "eval.run\" name=\"evaluation\">\n    <error message=\"",
      escaped, "\">", escaped, "</error>\n  </testcase>\n</testsuite>\n</testsuites>\n");
}

std::string PerSceneJsonLines(const std::vector<LabelledResult>& results) {
  std::string lines;
  for (const LabelledResult& labelled : results) {
    const eval::EvalResult& result = *labelled.result;
    std::map<std::string, const eval::SceneFailure*> failed;
    for (const eval::SceneFailure& failure : result.failures) failed[failure.scene_id] = &failure;
    std::set<std::string> ids;
    for (const auto& [id, row] : result.per_scene.rows()) ids.insert(id);
    for (const auto& [id, failure] : failed) ids.insert(id);
    for (const std::string& id : ids) {
      nlohmann::ordered_json line = {{"scene_id", id}};
      if (!labelled.label.empty()) line["data"] = labelled.label;
      nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
      if (const auto row = result.per_scene.rows().find(id); row != result.per_scene.rows().end()) {
        for (const auto& [key, value] : row->second.values) {
          metrics[key] = {{"value", Number(value.value())},
                          {"sum", Number(value.sum)},
                          {"weight", Number(value.weight)}};
        }
      }
      line["metrics"] = metrics;
      const auto ms = result.predict_ms.find(id);
      line["predict_ms"] = ms != result.predict_ms.end() ? Number(ms->second) : nullptr;
      const auto failure = failed.find(id);
      const bool is_failed = failure != failed.end();
      line["failed"] = is_failed;
      line["code"] = is_failed
                         ? nlohmann::ordered_json(absl::StatusCodeToString(failure->second->code))
                         : nullptr;
      line["reason"] = is_failed ? nlohmann::ordered_json(failure->second->reason) : nullptr;
      absl::StrAppend(&lines, DumpJson(line), "\n");
    }
  }
  return lines;
}

absl::Status WriteFileAtomically(const std::string& path, const std::string& contents) {
  const std::string tmp = absl::StrCat(path, ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << contents;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      return absl::UnavailableError(absl::StrCat("cannot write ", tmp));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return absl::UnavailableError(absl::StrCat("cannot rename ", tmp, " to ", path));
  }
  return absl::OkStatus();
}

}  // namespace trajbench::cli
